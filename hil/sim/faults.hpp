// hil/sim/faults.hpp — faults the world injects into what the robot's devices report: declared
// in a scenario's `faults:` list or added through World::addFault (and the Python module).
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>
#include <string>

namespace hil::sim {

/// What goes wrong. Each acts on a sensor output or the radio path that the SIL hands to the
/// firmware's device fakes (MPU-6050 registers, encoder edges, the battery ADC, the CC1200 RX
/// FIFO), so the firmware's real drivers see it.
enum class FaultKind {
  ImuStuck,         ///< the IMU repeats the sample it gave when the fault began
  ImuBias,          ///< `value` deg/s added to the gyro's `axis` (0 x, 1 y, 2 z)
  EncoderStuck,     ///< `wheel`'s count stays where it was when the fault began
  EncoderReversed,  ///< `wheel`'s count runs backwards from where it was when the fault began
  BatterySag,       ///< the battery's terminal voltage drops by `value` V (motors and ADC)
  RadioLoss,        ///< each packet received by the robot is lost with probability `value`
  RadioCorruption,  ///< each bit of a packet received by the robot flips with probability `value`
};

const char* toString(FaultKind kind);
/// The kind named `name` (as toString), or nullopt.
std::optional<FaultKind> faultKindNamed(const std::string& name);

/// One fault: from atS (or from when the robot first reaches atRouteM) for durationS (or to the
/// end of the run).
struct FaultSpec {
  FaultKind kind = FaultKind::ImuStuck;
  std::optional<double> atS;
  std::optional<double> atRouteM;
  std::optional<double> durationS;
  int wheel = 0;     ///< encoder faults: 0..2
  int axis = 0;      ///< ImuBias: 0 x, 1 y, 2 z
  double value = 0;  ///< ImuBias deg/s; BatterySag V; RadioLoss, RadioCorruption probability
  int line = 0;      ///< line in the scenario file, 0 if added by API
};

}  // namespace hil::sim
