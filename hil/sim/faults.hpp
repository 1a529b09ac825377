// hil/sim/faults.hpp — faults the world injects into what the robot's devices report and into the
// radio path between the robot and the relay nodes: declared in a scenario's `faults:` list or
// added through World::addFault (and the Python module).
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace hil::sim {

/// What goes wrong. Each acts on a sensor output, the water or the radio path that the SIL hands
/// to the firmware's device fakes (MPU-6050 registers, encoder edges, the battery ADC, the CC1200
/// RX FIFOs of the robot and of the relay nodes), so the firmware's real drivers see it.
enum class FaultKind {
  ImuStuck,          ///< the IMU repeats the sample it gave when the fault began
  ImuBias,           ///< `value` deg/s added to the gyro's `axis` (0 x, 1 y, 2 z)
  EncoderStuck,      ///< `wheel`'s count stays where it was when the fault began
  EncoderReversed,   ///< `wheel`'s count runs backwards from where it was when the fault began
  BatterySag,        ///< the battery's terminal voltage drops by `value` V (motors and ADC)
  RadioLoss,         ///< each packet received (`direction`, `rna`) is lost with probability `value`
  RadioCorruption,   ///< each bit of a packet received (`direction`, `rna`) flips with `value`
  RelayDown,         ///< relay node `rna`'s radios neither send nor receive
  WrongRna,          ///< relay node `rna` advertises RNA `claimedRna` instead of its own
  RogueReplay,       ///< a rogue sends each motion command it overheard again, `delayS` later
  RogueForge,        ///< a rogue sends a forged motion command (`forgery`) `delayS` after each
                     ///< Done-Transmission it overheard
  FlowSurge,         ///< the water speed in every filled pipe multiplied by `value`
  MotorStalled,      ///< `wheel` is held (a seized gearbox): it does not turn, its motor stalls
  MotorWeak,         ///< `wheel`'s gearbox passes only `value` (0..1) of its motor's torque
  WaterSensorOpen,   ///< water-quality channel `channel`'s ADC input at 0 V (an open sensor line)
  WaterSensorShort,  ///< water-quality channel `channel`'s ADC input at the reference (a short)
  ImuNoisy,  ///< extra white noise on every IMU axis: `value` deg/s (gyro), `accelNoiseMps2`
  RadioDuplication,  ///< each packet received (`direction`, `rna`) comes twice with probability
                     ///< `value`
  RadioDelay,  ///< each packet received (`direction`, `rna`) comes `delayS` late with probability
               ///< `value`
};

/// Which receivers a radio fault acts on.
enum class RadioDirection : uint8_t {
  ToRobot,  ///< packets the robot receives (the relay nodes' AAT and DET transmissions)
  ToRelay,  ///< packets the relay nodes' AAT and DET receive (the robot's transmissions)
  Both,
};

/// What a rogueForge transmits.
enum class Forgery : uint8_t {
  Mac,     ///< a turn command answering the overheard challenge, with a made-up tag
  Fields,  ///< the latest genuine command overheard with its azimuth changed, its tag kept
};

const char* toString(FaultKind kind);
const char* toString(RadioDirection direction);
const char* toString(Forgery forgery);
/// The kind named `name` (as toString), or nullopt.
std::optional<FaultKind> faultKindNamed(const std::string& name);
/// Every kind's name, "a, b, ... or z" (for error messages).
std::string faultKindNames();

/// One fault: from atS (or from when the robot first reaches atRouteM) for durationS (or to the
/// end of the run).
struct FaultSpec {
  FaultKind kind = FaultKind::ImuStuck;
  std::optional<double> atS;
  std::optional<double> atRouteM;
  std::optional<double> durationS;
  int wheel = 0;     ///< encoder and motor faults: 0..2
  int axis = 0;      ///< ImuBias: 0 x, 1 y, 2 z
  int channel = 0;   ///< water sensor faults: 0..4 (the scenario's waterQualityV order)
  double value = 0;  ///< ImuBias deg/s; BatterySag V; RadioLoss, RadioCorruption probability;
                     ///< FlowSurge factor; MotorWeak torque factor
  /// Radio faults: which receivers; RelayDown, WrongRna: the node; radio faults: only the
  /// packets from (to the robot) or to (to a relay node) this node, 0 = every node.
  RadioDirection direction = RadioDirection::ToRobot;
  uint16_t rna = 0;
  uint16_t claimedRna = 0;      ///< WrongRna: the RNA advertised
  double accelNoiseMps2 = 0.0;  ///< ImuNoisy: the accelerometer's extra sigma, m/s^2
  double delayS = 0.0;  ///< RadioDelay: how late; RogueReplay, RogueForge: from overheard to sent
                        ///< ///< RogueReplay, RogueForge: from what was overheard to the send
  double rssiDbm = -60.0;  ///< RogueReplay, RogueForge: the rogue's power at the robot
  Forgery forgery = Forgery::Mac;
  int line = 0;  ///< line in the scenario file, 0 if added by API
};

}  // namespace hil::sim
