// hil/sim/scenario.cpp — scenario YAML loader.
// SPDX-License-Identifier: Apache-2.0
#include "hil/sim/scenario.hpp"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

#include "hil/sim/plant.hpp"
#include "hil/sim/yaml_fields.hpp"

namespace hil::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMetresPerInch = 0.0254;
constexpr double kMaxSightM = 100.0;
/// Longest schedule a scenario may describe: a day of simulated time.
constexpr double kMaxScheduleS = 86400.0;
/// Longest route distance a position-placed command may name.
constexpr double kMaxRouteM = 100000.0;
/// The ControlCommand frame's set-point ranges (drivers/link/include/link/frames.hpp).
constexpr double kMaxCommandSpeedMps = 1.5;
// A turn's own speed: robot::kMinTurnSpeedMmps .. kMaxTurnSpeedMmps (apps/robot).
constexpr double kMinTurnSpeedMps = 0.05;
constexpr double kMaxTurnSpeedMps = 0.3;
constexpr long long kMaxTurnAngleDeg = 180;
constexpr long long kMaxTurnAzimuthDeg = 180;
/// The frame carries the diameter in 10 bits of mm (up to 40 in) and the centreline radius in
/// 6 bits of eighths of a diameter.
/// The scenario takes the diameters its segments may have.
constexpr double kMinPipeDiameterIn = 9.0;
constexpr double kMaxPipeDiameterIn = 22.0;
constexpr double kTurnRadiusStepDiameters = 0.125;
/// The robot image refuses a centreline tighter than this (apps/robot/motion_command_frame.hpp).
constexpr double kMinTurnRadiusDiameters = 0.5;
constexpr double kMaxTurnRadiusDiameters = 63 * kTurnRadiusStepDiameters;

// Refuses keys other than `allowed` in a mapping at once (before the reads that would fail on
// a missing field), with a did-you-mean: a misspelt optional field would otherwise be ignored
// silently and change what a run measures. Mappings without such a list get the same check
// after the load (YamlFields::requireAllKeysRead).
void requireKnownKeys(const YamlFields& f, const YAML::Node& map, const std::string& path,
                      std::initializer_list<const char*> allowed) {
  const std::set<std::string> names(allowed.begin(), allowed.end());
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (names.count(key) != 0) {
      continue;
    }
    std::string list;
    for (const char* name : allowed) {
      list += (list.empty() ? "" : ", ") + std::string(name);
    }
    const std::string near = YamlFields::closest(key, names);
    f.fail(it->first, map, YamlFields::join(path, key),
           "unknown field" + (near.empty() ? std::string() : "; did you mean '" + near + "'?") +
               " (expected " + list + ")");
  }
}

ControlPhase readPhase(const YamlFields& f, const YAML::Node& map, const std::string& path) {
  const std::string name = f.text(map, path, "phase");
  for (ControlPhase phase : {ControlPhase::Idle, ControlPhase::TrackSpeed, ControlPhase::HoldStill,
                             ControlPhase::Turn}) {
    if (name == toString(phase)) {
      return phase;
    }
  }
  f.fail(map["phase"], map, YamlFields::join(path, "phase"),
         "expected idle, trackSpeed, holdStill or turn, not '" + name + "'");
}

ScheduledCommand readCommand(const YamlFields& f, const YAML::Node& node, const std::string& path) {
  f.requireMap(node, path);
  requireKnownKeys(f, node, path,
                   {"atS", "atRouteM", "phase", "speedMps", "turnAngleDeg", "turnAzimuthDeg",
                    "pipeDiameterIn", "turnRadiusDiameters"});
  ScheduledCommand c;
  c.line = node.Mark().line + 1;
  c.phase = readPhase(f, node, path);
  if (f.has(node, "atRouteM")) {
    // A fitting is a place: the rig stands in for the navigator and sends the turn when the
    // robot gets there. The other phases are timed.
    if (f.has(node, "atS")) {
      f.fail(node["atRouteM"], node, YamlFields::join(path, "atRouteM"),
             "give atS or atRouteM, not both");
    }
    if (c.phase != ControlPhase::Turn) {
      f.fail(node["atRouteM"], node, YamlFields::join(path, "atRouteM"),
             "only a turn command is placed by position; time the others with atS");
    }
    c.atRouteM = f.number(node, path, "atRouteM", 0.0, kMaxRouteM);
  } else {
    c.atS = f.number(node, path, "atS", 0.0, kMaxScheduleS);
  }
  // Each phase takes exactly its own set-points; a stray one is a mistake in the file.
  const bool isTrack = c.phase == ControlPhase::TrackSpeed;
  const bool isTurn = c.phase == ControlPhase::Turn;
  for (const char* key :
       {"speedMps", "turnAngleDeg", "turnAzimuthDeg", "pipeDiameterIn", "turnRadiusDiameters"}) {
    const bool belongs = std::string(key) == "speedMps" ? isTrack || isTurn : isTurn;
    if (!belongs && f.has(node, key)) {
      f.fail(node[key], node, YamlFields::join(path, key),
             std::string("not a set-point of phase ") + toString(c.phase));
    }
  }
  if (isTrack) {
    c.speedMps = f.number(node, path, "speedMps", -kMaxCommandSpeedMps, kMaxCommandSpeedMps);
  }
  if (isTurn) {
    c.turnAngleDeg = static_cast<int>(f.integer(node, path, "turnAngleDeg", 0, kMaxTurnAngleDeg));
    c.turnAzimuthDeg = static_cast<int>(
        f.integer(node, path, "turnAzimuthDeg", -kMaxTurnAzimuthDeg, kMaxTurnAzimuthDeg));
    // Required: a turn on the geometry of the previous fitting would be a silent mistake.
    c.pipeDiameterIn =
        f.number(node, path, "pipeDiameterIn", kMinPipeDiameterIn, kMaxPipeDiameterIn);
    c.turnRadiusDiameters = f.number(node, path, "turnRadiusDiameters", kMinTurnRadiusDiameters,
                                     kMaxTurnRadiusDiameters);
    // Optional: the firmware's default turn speed without it (0 in the frame).
    if (f.has(node, "speedMps")) {
      c.speedMps = f.number(node, path, "speedMps", -kMaxTurnSpeedMps, kMaxTurnSpeedMps);
      if (std::fabs(c.speedMps) < kMinTurnSpeedMps) {
        f.fail(node["speedMps"], node, YamlFields::join(path, "speedMps"),
               "a turn's speed must be at least 0.05 m/s (leave it out for the default)");
      }
    }
    const double steps = c.turnRadiusDiameters / kTurnRadiusStepDiameters;
    if (std::fabs(steps - std::round(steps)) > 1e-9) {
      f.fail(node["turnRadiusDiameters"], node, YamlFields::join(path, "turnRadiusDiameters"),
             "must be a multiple of 0.125 (the ControlCommand frame's resolution)");
    }
  }
  return c;
}

ControlSpec readControl(const YamlFields& f, const YAML::Node& root) {
  const YAML::Node node = root["control"];
  f.requireMap(node, "control");
  requireKnownKeys(f, node, "control", {"durationS", "commands", "metrics"});
  ControlSpec spec;
  if (f.has(node, "durationS")) {
    spec.durationS = f.number(node, "control", "durationS", 0.001, kMaxScheduleS);
  }
  const YAML::Node commands = f.required(node, "control", "commands");
  f.requireSequence(commands, "control.commands");
  if (commands.size() == 0) {
    f.fail(commands, node, "control.commands", "needs at least one command");
  }
  std::optional<double> lastTimedAtS;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const std::string path = YamlFields::index("control.commands", i);
    const ScheduledCommand c = readCommand(f, commands[i], path);
    if (c.atRouteM) {
      spec.commands.push_back(c);
      continue;
    }
    // Commands go in list order: a timed one after one placed by position would wait for the
    // place and then go in the same moment, whatever its time said.
    if (!spec.commands.empty() && spec.commands.back().atRouteM) {
      f.fail(commands[i]["atS"], commands[i], YamlFields::join(path, "atS"),
             "a timed command after one placed by position (atRouteM): place it by position "
             "too");
    }
    if (lastTimedAtS && c.atS <= *lastTimedAtS) {
      f.fail(commands[i]["atS"], commands[i], YamlFields::join(path, "atS"),
             "commands must be in strictly ascending atS order");
    }
    if (spec.durationS && c.atS >= *spec.durationS) {
      f.fail(commands[i]["atS"], commands[i], YamlFields::join(path, "atS"),
             "at or after control.durationS: it would never be sent");
    }
    lastTimedAtS = c.atS;
    spec.commands.push_back(c);
  }
  auto isEvaluable = [](const ScheduledCommand& c) {
    return c.phase == ControlPhase::TrackSpeed || c.phase == ControlPhase::HoldStill;
  };
  for (std::size_t i = 0; i < spec.commands.size() && spec.evaluatedCommand < 0; ++i) {
    if (isEvaluable(spec.commands[i])) {
      spec.evaluatedCommand = static_cast<int>(i);
    }
  }
  // The default steady-state window is the second half of the evaluated command's interval,
  // whose end is unknown before the run when the next command waits for a position.
  auto endsAtAPosition = [&spec]() {
    const std::size_t next = static_cast<std::size_t>(spec.evaluatedCommand) + 1;
    return spec.evaluatedCommand >= 0 && next < spec.commands.size() &&
           spec.commands[next].atRouteM.has_value();
  };
  if (!f.has(node, "metrics")) {
    if (endsAtAPosition()) {
      f.fail(node, "control",
             "needs metrics.steadyStateToS: the command after the evaluated one "
             "is placed by position (atRouteM)");
    }
    return spec;
  }
  const YAML::Node metrics = node["metrics"];
  const std::string path = "control.metrics";
  f.requireMap(metrics, path);
  requireKnownKeys(f, metrics, path,
                   {"command", "steadyStateFromS", "steadyStateToS", "speedBandFraction",
                    "speedBandMps", "attitudeBandDeg"});
  if (f.has(metrics, "command")) {
    const long long index =
        f.integer(metrics, path, "command", 0, static_cast<long long>(spec.commands.size()) - 1);
    if (!isEvaluable(spec.commands[static_cast<std::size_t>(index)])) {
      f.fail(metrics["command"], metrics, YamlFields::join(path, "command"),
             "the evaluated command must be a trackSpeed or holdStill one");
    }
    spec.evaluatedCommand = static_cast<int>(index);
  }
  if (spec.evaluatedCommand < 0) {
    f.fail(metrics, path, "no trackSpeed or holdStill command to evaluate");
  }
  const double evaluatedAtS = spec.commands[static_cast<std::size_t>(spec.evaluatedCommand)].atS;
  if (f.has(metrics, "steadyStateFromS")) {
    spec.steadyStateFromS = f.number(metrics, path, "steadyStateFromS", evaluatedAtS,
                                     spec.durationS.value_or(kMaxScheduleS));
  }
  if (f.has(metrics, "steadyStateToS")) {
    spec.steadyStateToS =
        f.number(metrics, path, "steadyStateToS", spec.steadyStateFromS.value_or(evaluatedAtS),
                 spec.durationS.value_or(kMaxScheduleS));
    if (*spec.steadyStateToS <= spec.steadyStateFromS.value_or(evaluatedAtS)) {
      f.fail(metrics["steadyStateToS"], metrics, YamlFields::join(path, "steadyStateToS"),
             "the steady-state window must not be empty");
    }
  } else if (endsAtAPosition()) {
    f.fail(metrics, path,
           "needs steadyStateToS: the command after the evaluated one is placed "
           "by position (atRouteM)");
  }
  spec.speedBandFraction = f.numberOr(metrics, path, "speedBandFraction", 0.10, 0.0, 1.0);
  spec.speedBandMps = f.numberOr(metrics, path, "speedBandMps", 0.02, 0.0, kMaxCommandSpeedMps);
  spec.attitudeBandDeg = f.numberOr(metrics, path, "attitudeBandDeg", 2.0, 0.01, 29.0);
  if (spec.speedBandFraction <= 0.0 && spec.speedBandMps <= 0.0) {
    f.fail(metrics, path, "speedBandFraction and speedBandMps cannot both be 0");
  }
  return spec;
}

double readDirection(const YamlFields& f, const YAML::Node& map, const std::string& path,
                     const char* key) {
  const std::string name = f.text(map, path, key);
  if (name == "left") {
    return 0.0;
  }
  if (name == "up") {
    return kPi / 2.0;
  }
  if (name == "right") {
    return kPi;
  }
  if (name == "down") {
    return 1.5 * kPi;
  }
  f.fail(map[key], map, YamlFields::join(path, key),
         "expected left, right, up or down, not '" + name + "'");
}

Fitting readFitting(const YamlFields& f, const YAML::Node& node, const std::string& path) {
  f.requireMap(node, path);
  Fitting fit;
  fit.id = f.text(node, path, "id");
  fit.line = node.Mark().line + 1;
  const std::string type = f.text(node, path, "type");
  if (type == "end") {
    fit.type = FittingType::End;
    fit.closed = !f.flagOr(node, path, "open", false);
  } else if (type == "bend") {
    fit.type = FittingType::Bend;
    const double angleDeg = f.number(node, path, "angleDeg", 0.0, 180.0);
    if (angleDeg != 45.0 && angleDeg != 90.0 && angleDeg != 135.0) {
      f.fail(node["angleDeg"], node, YamlFields::join(path, "angleDeg"),
             "a bend is 45, 90 or 135 degrees");
    }
    fit.angleRad = angleDeg * kPi / 180.0;
    fit.directionRad = readDirection(f, node, path, "direction");
    fit.radiusDiameters = f.numberOr(node, path, "radiusDiameters", 1.5, 0.5, 10.0);
  } else if (type == "tee" || type == "wye") {
    fit.type = type == "tee" ? FittingType::Tee : FittingType::Wye;
    fit.angleRad = type == "tee" ? kPi / 2.0 : kPi / 4.0;
    fit.directionRad = readDirection(f, node, path, "branchDirection");
  } else {
    f.fail(node["type"], node, YamlFields::join(path, "type"),
           "expected end, bend, tee or wye, not '" + type + "'");
  }
  if (f.has(node, "relay")) {
    const std::string relayPath = YamlFields::join(path, "relay");
    const YAML::Node relay = node["relay"];
    f.requireMap(relay, relayPath);
    RelayNodeSpec spec;
    spec.rna = static_cast<uint16_t>(f.integer(relay, relayPath, "rna", 1, 65535));
    spec.burialDepthM = f.number(relay, relayPath, "burialDepthM", 0.0, 10.0);
    fit.relay = spec;
  }
  return fit;
}

SegmentEnd readEnd(const YamlFields& f, const PipeNetwork& network, const YAML::Node& node,
                   const std::string& path, const char* key) {
  const std::string text = f.text(node, path, key);
  const std::string field = YamlFields::join(path, key);
  const std::size_t dot = text.rfind('.');
  const std::string fittingId = dot == std::string::npos ? text : text.substr(0, dot);
  SegmentEnd end;
  end.fitting = network.findFitting(fittingId);
  if (end.fitting < 0) {
    f.fail(node[key], node, field, "no fitting '" + fittingId + "'");
  }
  const Fitting& fit = network.fittings()[static_cast<std::size_t>(end.fitting)];
  if (dot != std::string::npos) {
    const std::string port = text.substr(dot + 1);
    if (port == "a") {
      end.port = Port::A;
    } else if (port == "b") {
      end.port = Port::B;
    } else if (port == "branch") {
      end.port = Port::Branch;
    } else {
      f.fail(node[key], node, field, "no port '" + port + "' (a, b or branch)");
    }
    if (fit.type == FittingType::End && *end.port != Port::A) {
      f.fail(node[key], node, field, "an end has only port a");
    }
    if (fit.type == FittingType::Bend && *end.port == Port::Branch) {
      f.fail(node[key], node, field, "a bend has ports a and b");
    }
  } else if (fit.type == FittingType::Tee || fit.type == FittingType::Wye) {
    f.fail(node[key], node, field,
           "name the port of " + std::string(toString(fit.type)) + " '" + fittingId + "': '" +
               fittingId + ".a', '.b' or '.branch'");
  }
  return end;
}

std::array<double, kWaterChannels> readWater(const YamlFields& f, const YAML::Node& map,
                                             const std::string& path, const char* key,
                                             const std::array<double, kWaterChannels>& fallback) {
  if (!f.has(map, key)) {
    return fallback;
  }
  const YAML::Node list = map[key];
  const std::string field = YamlFields::join(path, key);
  if (!list.IsSequence() || list.size() != static_cast<std::size_t>(kWaterChannels)) {
    f.fail(list, map, field, "expected a list of 5 sensor voltages");
  }
  std::array<double, kWaterChannels> out{};
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = f.scalarNumber(list[i], list, YamlFields::index(field, i), 0.0, 5.0);
  }
  return out;
}

std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

// A relay node's RNA (1..65534); `isOnNetwork`: it must be one of the network's nodes.
uint16_t readRna(const YamlFields& f, const YAML::Node& node, const std::string& path,
                 const char* key, const std::set<uint16_t>& rnas, bool isOnNetwork) {
  const auto rna = static_cast<uint16_t>(f.integer(node, path, key, 1, 65534));
  if (isOnNetwork && rnas.count(rna) == 0) {
    f.fail(node[key], node, YamlFields::join(path, key),
           "no relay node has RNA " + std::to_string(rna));
  }
  return rna;
}

// A radio fault's receivers: `direction` (default toRobot) and `rna` (default every node).
void readRadioScope(const YamlFields& f, const YAML::Node& node, const std::string& path,
                    const std::set<uint16_t>& rnas, FaultSpec& fault) {
  const std::string direction = f.textOr(node, path, "direction", "toRobot");
  if (direction == "toRobot") {
    fault.direction = RadioDirection::ToRobot;
  } else if (direction == "toRelay") {
    fault.direction = RadioDirection::ToRelay;
  } else if (direction == "both") {
    fault.direction = RadioDirection::Both;
  } else {
    f.fail(node["direction"], node, YamlFields::join(path, "direction"),
           "expected toRobot, toRelay or both, not '" + direction + "'");
  }
  if (f.has(node, "rna")) {
    fault.rna = readRna(f, node, path, "rna", rnas, true);
  }
}

FaultSpec readFault(const YamlFields& f, const YAML::Node& node, const std::string& path,
                    double routeLengthM, const std::set<uint16_t>& rnas) {
  f.requireMap(node, path);
  FaultSpec fault;
  fault.line = node.Mark().line + 1;
  const std::string name = f.text(node, path, "kind");
  const std::optional<FaultKind> kind = faultKindNamed(name);
  if (!kind) {
    f.fail(node["kind"], node, YamlFields::join(path, "kind"),
           "expected " + faultKindNames() + ", not '" + name + "'");
  }
  fault.kind = *kind;
  if (f.has(node, "atRouteM")) {
    if (f.has(node, "atS")) {
      f.fail(node["atRouteM"], node, YamlFields::join(path, "atRouteM"),
             "give atS or atRouteM, not both");
    }
    fault.atRouteM = f.number(node, path, "atRouteM", 0.0, routeLengthM);
  } else {
    fault.atS = f.number(node, path, "atS", 0.0, kMaxScheduleS);
  }
  if (f.has(node, "durationS")) {
    fault.durationS = f.number(node, path, "durationS", 0.001, kMaxScheduleS);
  }
  switch (fault.kind) {
    case FaultKind::ImuStuck:
      break;
    case FaultKind::ImuBias: {
      fault.value = f.number(node, path, "gyroBiasDegps", -250.0, 250.0);
      const std::string axis = f.text(node, path, "axis");
      fault.axis = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
      if (fault.axis < 0) {
        f.fail(node["axis"], node, YamlFields::join(path, "axis"),
               "expected x, y or z, not '" + axis + "'");
      }
      break;
    }
    case FaultKind::EncoderStuck:
    case FaultKind::EncoderReversed:
      fault.wheel = static_cast<int>(f.integer(node, path, "wheel", 0, kWheels - 1));
      break;
    case FaultKind::BatterySag:
      fault.value = f.number(node, path, "sagV", 0.0, 60.0);
      break;
    case FaultKind::RadioLoss:
      fault.value = f.number(node, path, "lossRate", 0.0, 1.0);
      readRadioScope(f, node, path, rnas, fault);
      break;
    case FaultKind::RadioCorruption:
      fault.value = f.number(node, path, "bitErrorRate", 0.0, 1.0);
      readRadioScope(f, node, path, rnas, fault);
      break;
    case FaultKind::RelayDown:
      fault.rna = readRna(f, node, path, "rna", rnas, true);
      break;
    case FaultKind::WrongRna:
      fault.rna = readRna(f, node, path, "rna", rnas, true);
      fault.claimedRna = readRna(f, node, path, "claimsRna", rnas, false);
      if (fault.claimedRna == fault.rna) {
        f.fail(node["claimsRna"], node, YamlFields::join(path, "claimsRna"),
               "a node claiming its own RNA is no fault");
      }
      break;
    case FaultKind::RogueReplay:
    case FaultKind::RogueForge:
      fault.delayS = f.number(node, path, "delayS", 0.0, kMaxScheduleS);
      fault.rssiDbm = f.numberOr(node, path, "rssiDbm", -60.0, -120.0, 0.0);
      if (fault.kind == FaultKind::RogueForge) {
        const std::string forgery = f.textOr(node, path, "forgery", "mac");
        if (forgery != "mac" && forgery != "fields") {
          f.fail(node["forgery"], node, YamlFields::join(path, "forgery"),
                 "expected mac or fields, not '" + forgery + "'");
        }
        fault.forgery = forgery == "mac" ? Forgery::Mac : Forgery::Fields;
      }
      break;
    case FaultKind::FlowSurge:
      fault.value = f.number(node, path, "flowFactor", 0.0, 10.0);
      break;
    case FaultKind::MotorStalled:
      fault.wheel = static_cast<int>(f.integer(node, path, "wheel", 0, kWheels - 1));
      break;
    case FaultKind::MotorWeak:
      fault.wheel = static_cast<int>(f.integer(node, path, "wheel", 0, kWheels - 1));
      fault.value = f.number(node, path, "torqueFactor", 0.0, 1.0);
      break;
    case FaultKind::WaterSensorOpen:
    case FaultKind::WaterSensorShort:
      fault.channel = static_cast<int>(f.integer(node, path, "channel", 0, kWaterChannels - 1));
      break;
    case FaultKind::RadioDuplication:
      fault.value = f.number(node, path, "duplicateRate", 0.0, 1.0);
      readRadioScope(f, node, path, rnas, fault);
      break;
    case FaultKind::RadioDelay:
      fault.delayS = f.number(node, path, "delayS", 0.001, 60.0);
      fault.value = f.numberOr(node, path, "delayRate", 1.0, 0.0, 1.0);
      readRadioScope(f, node, path, rnas, fault);
      break;
    case FaultKind::ImuNoisy:
      // Sigmas; the ranges the MPU-6050 measures at all (+-250 deg/s, +-2 g) bound them.
      fault.value = f.numberOr(node, path, "gyroNoiseDegps", 0.0, 0.0, 250.0);
      fault.accelNoiseMps2 = f.numberOr(node, path, "accelNoiseMps2", 0.0, 0.0, 20.0);
      if (fault.value == 0.0 && fault.accelNoiseMps2 == 0.0) {
        f.fail(node, path, "an imuNoisy fault needs gyroNoiseDegps or accelNoiseMps2 above 0");
      }
      break;
  }
  return fault;
}

Scenario readScenario(const YamlFields& f, const YAML::Node& root, const std::string& baseDir) {
  f.requireMap(root, "");
  Scenario sc;
  sc.file = f.file();
  sc.name = f.text(root, "", "name");
  sc.seed = static_cast<uint64_t>(f.integerOr(root, "", "seed", 1, 0, 0x7FFFFFFFFFFFFFFFLL));

  sc.paramsFile = defaultRobotParamsPath();
  if (f.has(root, "params")) {
    const std::string given = f.text(root, "", "params");
    sc.paramsFile = !given.empty() && given[0] == '/' ? given : baseDir + "/" + given;
  }
  LoadResult<RobotParams> params = loadRobotParams(sc.paramsFile);
  if (!params) {
    throw params.error();
  }
  sc.robot = params.value();

  const std::array<double, kWaterChannels> defaultWater =
      readWater(f, root, "", "waterQualityV", std::array<double, kWaterChannels>{});

  // Network.
  const YAML::Node network = f.required(root, "", "network");
  const YAML::Node fittings = f.required(network, "network", "fittings");
  f.requireSequence(fittings, "network.fittings");
  std::set<uint16_t> rnas;
  for (std::size_t i = 0; i < fittings.size(); ++i) {
    const std::string path = YamlFields::index("network.fittings", i);
    Fitting fit = readFitting(f, fittings[i], path);
    if (sc.network.findFitting(fit.id) >= 0) {
      f.fail(fittings[i]["id"], fittings[i], YamlFields::join(path, "id"),
             "duplicate fitting id '" + fit.id + "'");
    }
    if (fit.relay && !rnas.insert(fit.relay->rna).second) {
      f.fail(fittings[i]["relay"], fittings[i], YamlFields::join(path, "relay.rna"),
             "RNA " + std::to_string(fit.relay->rna) + " is used twice");
    }
    sc.network.fittings().push_back(fit);
  }
  const YAML::Node segments = f.required(network, "network", "segments");
  f.requireSequence(segments, "network.segments");
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string path = YamlFields::index("network.segments", i);
    const YAML::Node node = segments[i];
    f.requireMap(node, path);
    Segment s;
    s.id = f.text(node, path, "id");
    if (sc.network.findSegment(s.id) >= 0) {
      f.fail(node["id"], node, YamlFields::join(path, "id"), "duplicate segment id '" + s.id + "'");
    }
    s.line = node.Mark().line + 1;
    s.from = readEnd(f, sc.network, node, path, "from");
    s.to = readEnd(f, sc.network, node, path, "to");
    if (s.from.fitting == s.to.fitting) {
      f.fail(node, path, "a segment must join two different fittings");
    }
    s.lengthM = f.number(node, path, "lengthM", 0.01, 10000.0);
    s.diameterM = f.number(node, path, "diameterIn", 9.0, 22.0) * kMetresPerInch;
    s.flowMps = f.numberOr(node, path, "flowMps", 0.0, -5.0, 5.0);
    s.filled = f.flagOr(node, path, "filled", true);
    s.waterQualityV = readWater(f, node, path, "waterQualityV", defaultWater);
    sc.network.segments().push_back(s);
  }

  // Route.
  const YAML::Node route = f.required(root, "", "route");
  const std::string startId = f.text(route, "route", "start");
  const int startFitting = sc.network.findFitting(startId);
  if (startFitting < 0) {
    f.fail(route["start"], route, "route.start", "no fitting '" + startId + "'");
  }
  auto toError = [&](const PipeNetwork::Problem& p) {
    return ConfigError(f.file(), p.line, p.line > 0 ? 1 : 0, p.field, p.message);
  };
  if (auto problem = sc.network.layOut(startFitting, sc.robot.turn.teeBranchRadiusDiameters,
                                       sc.robot.turn.wyeBranchRadiusDiameters)) {
    throw toError(*problem);
  }
  const YAML::Node routeSegments = f.required(route, "route", "segments");
  f.requireSequence(routeSegments, "route.segments");
  std::vector<int> ids;
  std::vector<int> lines;
  for (std::size_t i = 0; i < routeSegments.size(); ++i) {
    const std::string field = YamlFields::index("route.segments", i);
    const YAML::Node item = routeSegments[i];
    if (!item.IsScalar()) {
      f.fail(item, routeSegments, field, "expected a segment id");
    }
    const int index = sc.network.findSegment(item.Scalar());
    if (index < 0) {
      f.fail(item, routeSegments, field, "no segment '" + item.Scalar() + "'");
    }
    ids.push_back(index);
    lines.push_back(item.Mark().line + 1);
  }
  if (auto problem = sc.network.buildRoute(startFitting, ids, lines, kMaxSightM)) {
    if (problem->line == 0) {
      f.fail(routeSegments, route, problem->field, problem->message);
    }
    throw toError(*problem);
  }

  // Robot start.
  if (f.has(root, "robot")) {
    const YAML::Node robot = root["robot"];
    f.requireMap(robot, "robot");
    sc.start.routeOffsetM =
        f.numberOr(robot, "robot", "startOffsetM", 0.0, 0.0, sc.network.routeLengthM());
    sc.start.speedMps = f.numberOr(robot, "robot", "startSpeedMps", 0.0, -2.0, 2.0);
    sc.start.rollRad = f.numberOr(robot, "robot", "rollDeg", 90.0, -360.0, 360.0) * kPi / 180.0;
    sc.start.psiRad = f.numberOr(robot, "robot", "psiDeg", 0.0, -29.0, 29.0) * kPi / 180.0;
    sc.start.phiRad = f.numberOr(robot, "robot", "phiDeg", 0.0, -29.0, 29.0) * kPi / 180.0;
    sc.start.rangefinderFitted = f.flagOr(robot, "robot", "rangefinder", false);
  } else {
    sc.start.rollRad = kPi / 2.0;
  }

  // Motion commands and how their response is measured.
  if (f.has(root, "control")) {
    sc.control = readControl(f, root);
  }

  // Faults the world injects (hil/sim/faults.hpp).
  if (f.has(root, "faults")) {
    const YAML::Node faults = root["faults"];
    f.requireSequence(faults, "faults");
    for (std::size_t i = 0; i < faults.size(); ++i) {
      sc.faults.push_back(
          readFault(f, faults[i], YamlFields::index("faults", i), sc.network.routeLengthM(), rnas));
    }
  }
  return sc;
}

LoadResult<Scenario> loadFrom(const std::string& name, const std::string& baseDir,
                              const std::string* text) {
  const YamlFields f(name);
  try {
    const YAML::Node root = f.loadDocument(text);
    Scenario scenario = readScenario(f, root, baseDir);
    f.requireAllKeysRead(root);
    return LoadResult<Scenario>::success(std::move(scenario));
  } catch (const ConfigError& e) {
    return LoadResult<Scenario>::failure(e);
  } catch (const YAML::Exception& e) {
    return LoadResult<Scenario>::failure(
        ConfigError(name, e.mark.line + 1, e.mark.column + 1, "(yaml)", e.msg));
  } catch (const std::exception& e) {  // e.g. std::ios_failure, std::bad_alloc
    return LoadResult<Scenario>::failure(ConfigError(name, 0, 0, "(file)", e.what()));
  }
}

}  // namespace

const char* toString(ControlPhase phase) {
  switch (phase) {
    case ControlPhase::Idle:
      return "idle";
    case ControlPhase::TrackSpeed:
      return "trackSpeed";
    case ControlPhase::HoldStill:
      return "holdStill";
    case ControlPhase::Turn:
      return "turn";
  }
  return "?";
}

LoadResult<Scenario> loadScenario(const std::string& path) {
  return loadFrom(path, directoryOf(path), nullptr);
}

LoadResult<Scenario> loadScenarioText(const std::string& text, const std::string& name,
                                      const std::string& baseDirectory) {
  return loadFrom(name, baseDirectory, &text);
}

}  // namespace hil::sim
