// hil/sim/scenario.hpp — a scenario file (hil/scenarios/*.yaml): the pipe network with its relay
// nodes, the route, the robot's start, the seed, an optional schedule of motion commands with its
// metric windows; loaded with file/line/field errors.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hil/sim/config_error.hpp"
#include "hil/sim/faults.hpp"
#include "hil/sim/pipe_network.hpp"
#include "hil/sim/robot_params.hpp"

namespace hil::sim {

/// Initial state of the robot.
struct RobotStart {
  double routeOffsetM = 0.0;  ///< CoM distance from the route start
  double speedMps = 0.0;
  double rollRad = 0.0;  ///< wheel 1's angle about the travel axis from left toward up
  double psiRad = 0.0;   ///< initial tilt about y (Table III style starts)
  double phiRad = 0.0;
  bool rangefinderFitted = false;
};

/// What a scheduled motion command asks for. The values are those of the firmware's
/// robot::MotionPhase and of the ControlCommand frame's `phase` field (the SIL checks it).
enum class ControlPhase : uint8_t { Idle = 0, TrackSpeed = 1, HoldStill = 2, Turn = 3 };

/// "idle", "trackSpeed", "holdStill", "turn" (the scenario file's spelling).
const char* toString(ControlPhase phase);

/// One entry of the scenario's `control.commands`: sent to the firmware at `atS`.
struct ScheduledCommand {
  double atS = 0.0;  ///< simulated time the rig sends it, >= 0, ascending among timed commands
  /// Instead of atS (turn commands only): sent when the robot's route distance reaches it, m.
  std::optional<double> atRouteM;
  ControlPhase phase = ControlPhase::Idle;
  double speedMps = 0.0;  ///< TrackSpeed set-point, -1.5..1.5 m/s; a turn's own speed, 0.05..0.3
                          ///< m/s (either sign) or 0 for the firmware's default; sent in whole mm/s
  int turnAngleDeg = 0;   ///< Turn: the fitting's angle, 0..180
  int turnAzimuthDeg = 0;       ///< Turn: about the pipe axis from up towards the right, -180..180
  double pipeDiameterIn = 0.0;  ///< Turn: the pipe's inner diameter at the fitting, 9..22 in
  double turnRadiusDiameters = 0.0;  ///< Turn: the fitting's centreline radius, 0.5..7.875 D
  int line = 0;                      ///< where it is in the file
};

/// The scenario's `control` section: the commands and how the SIL judges the response
/// (docs/sil.md, "Control metrics").
struct ControlSpec {
  std::vector<ScheduledCommand> commands;  ///< ascending atS, at least one
  std::optional<double> durationS;         ///< the SIL's run length when --seconds is not given
  /// Index into `commands` of the command whose response is measured: a TrackSpeed or
  /// HoldStill one (-1: none, the speed and attitude metrics are null).
  int evaluatedCommand = -1;
  std::optional<double> steadyStateFromS;  ///< steady-state window start, simulated s
  std::optional<double> steadyStateToS;    ///< steady-state window end, simulated s
  double speedBandFraction = 0.10;         ///< speed settle band: this share of |set-point| ...
  double speedBandMps = 0.02;              ///< ... or this, whichever is larger
  double attitudeBandDeg = 2.0;            ///< attitude settle band on |phi| and |psi|
};

struct Scenario {
  std::string name;
  std::string file;
  std::string paramsFile;
  uint64_t seed = 1;
  RobotParams robot;
  PipeNetwork network;  ///< laid out, with the route built
  RobotStart start;
  std::optional<ControlSpec> control;  ///< absent: no commands, the SIL reports null metrics
  std::vector<FaultSpec> faults;       ///< `faults:`, in file order (hil/sim/faults.hpp)
};

/// Reads a scenario, the robot parameter file it names (default hil/sim/params/robot.yaml),
/// lays the network out and derives the route and mission map. Never throws: errors carry the
/// file, the 1-based line and the field, e.g. "network.segments[1].diameterIn".
LoadResult<Scenario> loadScenario(const std::string& path);

/// Same, from YAML text (for tests and generated scenarios); `name` stands in for the file
/// name in errors, relative paths resolve against `baseDirectory`.
LoadResult<Scenario> loadScenarioText(const std::string& text, const std::string& name,
                                      const std::string& baseDirectory);

}  // namespace hil::sim
