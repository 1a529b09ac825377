// hil/sil/sil_main.cpp — pipenav-sil: the robot firmware and one relay firmware per relay node
// (the native build's code, in this process, each on a native board instance of its own) against
// the world model, in lock-step, with a JSON report and optional CSV logs.
// SPDX-License-Identifier: Apache-2.0
//
// Usage: pipenav-sil SCENARIO.yaml [--json FILE] [--csv DIR] [--seed N] [--seconds S]
//                                  [--console FILE] [--log FILE] [--mission] [--naive-stop]
// Without --seconds a run lasts the scenario's control.durationS, else 10 s.
// Exit status: 0 the run passed; 1 it failed (the report says why); 2 bad arguments or a bad
// scenario file (the message names the file, line and field).
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "apps/robot/app.hpp"
#include "apps/session/boot_counter.hpp"
#include "board.hpp"  // boards/native
#include "hil/sil/control_metrics.hpp"
#include "hil/sil/mission_log.hpp"
#include "hil/sil/mission_report.hpp"
#include "hil/sil/mission_sim.hpp"
#include "hil/sil/relay_nodes.hpp"
#include "hil/sil/report.hpp"
#include "hil/sil/world_link.hpp"
#include "hil/sim/scenario.hpp"
#include "hil/sim/world.hpp"
#include "kernel/port.hpp"
#include "kernel/port/host/virtual_clock.hpp"
#include "kernel/scheduler.hpp"
#include "link.hpp"  // boards/native

namespace {

namespace sim = hil::sim;
namespace protocol = hil::protocol;
using Clock = std::chrono::steady_clock;

constexpr double kDefaultSeconds = 10.0;
/// A mission (a scenario without `control`) runs until the navigator is done or failed, at most
/// this long: the long mission's 3 h with margin.
constexpr double kDefaultMissionSeconds = 5.0 * 3600.0;
/// --seconds range: one firmware tick to a simulated day (the limit is counted in ms).
constexpr double kMinSeconds = 0.001;
constexpr double kMaxSeconds = 86400.0;
/// --seed range: the scenario file's (hil/sim/scenario.cpp).
constexpr uint64_t kMaxSeed = 0x7FFFFFFFFFFFFFFFULL;
constexpr uint32_t kCsvPeriodMs = 10;
/// A mission whose navigator failed runs on this long (simulated) so the report can say whether
/// the robot stayed at rest and beaconed (the navigator beacons at once, then every 10 s).
constexpr uint32_t kFailedWatchMs = 12000;
/// The safe reaction: at rest at the end (the world's stop threshold), and since kBrakeMs after
/// the navigator failed (a robot failing at its 0.5 m/s cruise brakes over about 9 cm) no
/// further than kSafeStopDriftM.
constexpr double kRestSpeedMps = 0.005;
constexpr uint32_t kBrakeMs = 3000;
constexpr double kSafeStopDriftM = 0.02;

struct Options {
  std::string scenarioPath;
  std::string jsonPath;
  std::string csvDirectory;
  std::string consolePath;
  std::string logPath;       ///< the mission log; "-" is stderr
  bool isNaiveStop = false;  ///< the robot stops on the first RNA heard (the paper's policy)
  bool isMission = false;    ///< --mission: the robot is deployed and runs the mission itself
  std::optional<uint64_t> seed;
  std::optional<double> seconds;  ///< --seconds; else the scenario's control.durationS
};

[[noreturn]] void usage(const std::string& problem) {
  std::cerr << "pipenav-sil: " << problem << "\n"
            << "usage: pipenav-sil SCENARIO.yaml [--json FILE] [--csv DIR] [--seed N]"
               " [--seconds S] [--console FILE] [--log FILE] [--mission] [--naive-stop]\n";
  std::exit(2);
}

// The whole of `text` as a finite decimal number, or nothing ("inf", "nan", "1e999", "2x",
// " 3", "0x10").
std::optional<double> finiteNumber(const char* text) {
  if (*text == '\0' || std::strspn(text, "0123456789+-.eE") != std::strlen(text)) {
    return std::nullopt;
  }
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || errno == ERANGE || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

// The whole of `text` as decimal digits (no sign, no spaces) up to `max`, or nothing.
std::optional<uint64_t> wholeNumber(const char* text, uint64_t max) {
  if (*text < '0' || *text > '9') {
    return std::nullopt;
  }
  char* end = nullptr;
  errno = 0;
  const unsigned long long value = std::strtoull(text, &end, 10);
  if (*end != '\0' || errno == ERANGE || value > max) {
    return std::nullopt;
  }
  return value;
}

Options parseOptions(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool hasValue = i + 1 < argc;
    if (arg == "--json" && hasValue) {
      options.jsonPath = argv[++i];
    } else if (arg == "--csv" && hasValue) {
      options.csvDirectory = argv[++i];
    } else if (arg == "--console" && hasValue) {
      options.consolePath = argv[++i];
    } else if (arg == "--log" && hasValue) {
      options.logPath = argv[++i];
    } else if (arg == "--naive-stop") {
      options.isNaiveStop = true;
    } else if (arg == "--mission") {
      options.isMission = true;
    } else if (arg == "--seed" && hasValue) {
      options.seed = wholeNumber(argv[++i], kMaxSeed);
      if (!options.seed) {
        usage("--seed needs a whole number 0.." + std::to_string(kMaxSeed) + ", not '" + argv[i] +
              "'");
      }
    } else if (arg == "--seconds" && hasValue) {
      options.seconds = finiteNumber(argv[++i]);
      if (!options.seconds || *options.seconds < kMinSeconds || *options.seconds > kMaxSeconds) {
        usage("--seconds needs a number of seconds in [0.001, 86400], not '" +
              std::string(argv[i]) + "'");
      }
    } else if (!arg.empty() && arg[0] != '-' && options.scenarioPath.empty()) {
      options.scenarioPath = arg;
    } else {
      usage("unexpected argument '" + arg + "'");
    }
  }
  if (options.scenarioPath.empty()) {
    usage("no scenario file given");
  }
  return options;
}

// Everything the lock-step loop touches; one per process.
struct Run {
  sim::World* world = nullptr;
  hil::sil::WorldLink* link = nullptr;
  hil::sil::RelayNodes* relays = nullptr;
  hil::sil::MissionLog* log = nullptr;
  robot::App* robot = nullptr;
  bool isMission = false;
  std::vector<std::size_t> uplinkLogged;  // per relay node: uplink lines already in the log
  robot::NavState loggedNavState = robot::NavState::Idle;
  std::optional<hil::sil::ControlMetrics> metrics;
  const sim::ControlSpec* control = nullptr;
  uint32_t stepsPerTick = 1;
  uint32_t limitMs = 0;
  uint32_t ticks = 0;  // world steps of one tick
  uint32_t unacknowledgedTicks = 0;
  std::optional<uint32_t> failedAtMs;    // when the navigator was first seen Failed
  double failedAtRouteM = 0.0;           // and where the robot was then
  std::optional<double> brakedAtRouteM;  // and kBrakeMs later
  std::string stopReason;
  std::ofstream csv;
  std::vector<protocol::Frame> frames;
};
Run run;

uint32_t nowMs() {
  return static_cast<uint32_t>(kernel::port::host::nowCycles() /
                               (kernel::port::kCyclesPerSecond / 1000U));
}

// The rotation of the latest fitting passage (empty before the first): the body's about the
// turn axis, as the world integrates it, and the pipe centreline's at the robot's position.
void writeTurnColumns(const sim::GroundTruth& truth) {
  run.csv << ',';
  if (truth.turns.empty()) {
    run.csv << ',';
    return;
  }
  const sim::TurnRecord& turn = truth.turns.back();
  double pipeRad = turn.targetRotationRad;  // past the fitting: all of it
  if (truth.fitting == turn.fitting) {
    const sim::RouteLeg& leg = run.world->currentLeg();
    pipeRad = std::clamp(truth.position.offsetM * leg.curvaturePerM, 0.0, turn.targetRotationRad);
  }
  run.csv << turn.rotationAchievedRad * 180.0 / M_PI << ',' << pipeRad * 180.0 / M_PI;
}

void writeCsvRow(uint32_t timeMs) {
  const sim::GroundTruth truth = run.world->groundTruth();
  const auto& duty = run.link->motorDuties();
  run.csv << timeMs / 1000.0 << ',' << truth.position.routeDistanceM << ',' << truth.speedMps << ','
          << truth.psiRad * 180.0 / M_PI << ',' << truth.phiRad * 180.0 / M_PI;
  for (int i = 0; i < sim::kWheels; ++i) {
    run.csv << ',' << truth.wheelSpeedRadps[i];
  }
  for (int i = 0; i < sim::kWheels; ++i) {
    run.csv << ',' << duty[i];
  }
  run.csv << ',' << truth.batteryVoltageV << ',' << (truth.pumpOn ? 1 : 0) << ',';
  // The speed set-point of the latest command sent (empty: none yet, or a phase without one).
  const std::size_t sent = run.link->controlCommandSentMs().size();
  if (run.control != nullptr && sent > 0) {
    const sim::ScheduledCommand& command = run.control->commands[sent - 1];
    if (command.phase == sim::ControlPhase::TrackSpeed) {
      run.csv << command.speedMps;
    } else if (command.phase == sim::ControlPhase::HoldStill) {
      run.csv << 0;
    }
  }
  writeTurnColumns(truth);
  run.csv << ',' << truth.worldPositionM(0) << ',' << truth.worldPositionM(1) << ','
          << truth.worldPositionM(2);
  for (const sim::MissionEntry& node : run.world->missionMap()) {
    run.csv << ',' << run.world->rssiToRelayDbm(node.rna);
  }
  run.csv << '\n';
}

// The mission log's firmware lines: each relay node's new uplink lines, and the robot's
// navigator state when it changes.
void logFirmware(uint32_t nowMs) {
  run.uplinkLogged.resize(run.relays->size(), 0);
  for (std::size_t i = 0; i < run.relays->size(); ++i) {
    const std::vector<std::string>& lines = run.relays->uplinkLines(i);
    for (; run.uplinkLogged[i] < lines.size(); ++run.uplinkLogged[i]) {
      run.log->note(nowMs / 1000.0, "relay " + std::to_string(run.relays->counters(i).rna),
                    lines[run.uplinkLogged[i]]);
    }
  }
  if (run.robot != nullptr && nowMs % 10 == 0) {
    const robot::MissionStatus status = run.robot->missionStatus();
    if (status.isNavigating && status.state != run.loggedNavState) {
      run.loggedNavState = status.state;
      // On the host a flash string is an ordinary one (kernel/progmem.hpp).
      const std::string name = robot::navStateName(status.state).address;
      run.log->note(nowMs / 1000.0, "robot",
                    "navigator " + name + ", nodes visited " +
                        std::to_string(status.navigator.nodesVisited) + ", turns " +
                        std::to_string(status.navigator.turnsCompleted));
    }
  }
}

// The native board calls this at every millisecond boundary of virtual time, before its own
// device work and before the tick interrupt. Virtual time only reaches the boundary when the
// firmware has finished the previous tick's work (its idle handler moves the clock) or is
// busy-waiting at boot, so the world moves in lock-step with the firmware: collect what the
// firmware sent during the millisecond, step the world, hand over what it senses now.
void lockStep(void*) {
  const uint32_t nextMs = nowMs();
  const uint32_t tickMs = nextMs - 1;
  protocol::Frame out[64];
  const uint8_t count = board::link::collect(out, sizeof out / sizeof out[0], tickMs);
  for (uint8_t i = 0; i < count; ++i) {
    run.link->accept(out[i], tickMs);
  }
  if (kernel::SchedulerCore::active() != nullptr && !run.link->isAcknowledged(tickMs)) {
    ++run.unacknowledgedTicks;
  }
  for (uint32_t i = 0; i < run.stepsPerTick; ++i) {
    run.world->step();
  }
  run.relays->step(nextMs);
  logFirmware(nextMs);
  ++run.ticks;
  if (run.csv.is_open() && nextMs % kCsvPeriodMs == 0) {
    writeCsvRow(nextMs);
  }
  const sim::GroundTruth truth = run.world->groundTruth();
  run.log->observe(truth);
  if (run.metrics) {
    run.metrics->sample(nextMs / 1000.0, truth.speedMps, truth.phiRad * 180.0 / M_PI,
                        truth.psiRad * 180.0 / M_PI);
  }
  if (nextMs >= run.limitMs) {
    run.stopReason = "time limit";
  } else if (truth.jammed) {
    run.stopReason = "robot jammed";
  } else if (truth.atRouteEnd) {
    run.stopReason = "route end";
  } else if (run.isMission && run.robot != nullptr && nextMs % 50 == 0) {
    const robot::NavState state = run.robot->missionStatus().state;
    if (state == robot::NavState::Done) {
      run.stopReason = "mission done";
    } else if (state == robot::NavState::Failed && !run.failedAtMs) {
      run.failedAtMs = nextMs;
      run.failedAtRouteM = truth.position.routeDistanceM;
    } else if (state == robot::NavState::Failed && nextMs >= *run.failedAtMs + kFailedWatchMs) {
      run.stopReason = "mission failed";
    } else if (state == robot::NavState::Failed && !run.brakedAtRouteM &&
               nextMs >= *run.failedAtMs + kBrakeMs) {
      run.brakedAtRouteM = truth.position.routeDistanceM;
    }
  }
  if (!run.stopReason.empty()) {
    kernel::port::host::requestStop();
  }
  run.frames.clear();
  run.link->sensorFrames(nextMs, run.frames);
  // The evaluated command's interval ends with the next command, whenever it goes.
  hil::sil::endEvaluatedInterval(run.metrics ? &*run.metrics : nullptr, run.control,
                                 run.link->controlCommandSentMs());
  for (const protocol::Frame& frame : run.frames) {
    board::link::deliver(frame, nextMs);
  }
}

// Writes the robot's mission map (from the scenario's network and route) and the deployment key
// into the robot board's EEPROM, as `map save` and the key tool would on the bench.
void configureRobot(const sim::Scenario& scenario) {
  robot::MissionMapStore<board::Eeprom, robot::kMissionMapAddress> store;
  if (!store.save(robot::test::missionMapFromScenario(scenario))) {
    std::cerr << "pipenav-sil: the scenario's mission map does not fit the robot's map\n";
    std::exit(2);
  }
  while (!board::Eeprom::isIdle()) {
    board::Eeprom::poll();
  }
  uint8_t image[sizeof hil::sil::kSilDeploymentKey.bytes + 2];
  for (std::size_t i = 0; i < sizeof hil::sil::kSilDeploymentKey.bytes; ++i) {
    image[i] = hil::sil::kSilDeploymentKey.bytes[i];
  }
  const uint16_t crc = session::crc16Ccitt(image, 16);
  image[16] = static_cast<uint8_t>(crc & 0xFF);
  image[17] = static_cast<uint8_t>(crc >> 8);
  board::Eeprom::update(robot::kDeploymentKeyAddress, image, sizeof image);
  while (!board::Eeprom::isIdle()) {
    board::Eeprom::poll();
  }
}

using hil::sil::jsonNumber;
using hil::sil::jsonString;

// The kernel's counters, all 0 when the firmware never started its scheduler.
kernel::KernelStats firmwareStats() {
  const kernel::SchedulerCore* core = kernel::SchedulerCore::active();
  return core != nullptr ? core->kernelStats() : kernel::KernelStats{};
}

// The mission's figures (the report keys): from the world's stops and turns, the robot's
// navigator and session, and the relay nodes' uplinks.
struct MissionFigures {
  std::vector<hil::sil::StopResult> stops;
  robot::MissionStatus robot = {};
  hil::sil::Deliveries deliveries;
  std::size_t turnsCompleted = 0;
  /// Samples neither delivered, nor still held by the robot, nor refused by its full store (each
  /// of those is reported): lost without a report. 0 unless something is wrong.
  std::size_t lostUnreported = 0;
  bool isAtRest = false;
  double movedAfterFailureM = 0.0;  ///< route distance from where the navigator failed
  double movedAfterBrakingM = 0.0;  ///< route distance from where it was kBrakeMs later
  std::string outcome;              ///< completed, completed_skipping, safe_stop or unfinished
};

const char* failureName(robot::NavFailure failure) {
  switch (failure) {
    case robot::NavFailure::None:
      return "none";
    case robot::NavFailure::NodeMissing:
      return "node_missing";
    case robot::NavFailure::OutOfOrder:
      return "rna_out_of_order";
    case robot::NavFailure::CommandLost:
      return "command_lost";
    case robot::NavFailure::ControllerFault:
      return "controller_fault";
    case robot::NavFailure::StopNotReached:
      return "stop_not_reached";
  }
  return "?";
}

MissionFigures missionFigures(const sim::GroundTruth& truth) {
  MissionFigures m;
  m.stops = hil::sil::matchStops(hil::sil::plannedStops(run.world->network()), truth.stops);
  m.robot = run.robot->missionStatus();
  std::vector<std::vector<std::string>> uplinks;
  for (std::size_t i = 0; i < run.relays->size(); ++i) {
    uplinks.push_back(run.relays->uplinkLines(i));
  }
  m.deliveries = hil::sil::countDeliveries(uplinks);
  for (const sim::TurnRecord& turn : truth.turns) {
    m.turnsCompleted += turn.outcome == sim::TurnOutcome::Succeeded ? 1 : 0;
  }
  const std::size_t accounted =
      m.deliveries.delivered + m.robot.heldRecords + m.robot.recordsStoreRefused;
  m.lostUnreported = m.robot.samplesTaken > accounted ? m.robot.samplesTaken - accounted : 0;
  m.isAtRest = std::abs(truth.speedMps) < kRestSpeedMps;
  m.movedAfterFailureM =
      run.failedAtMs ? std::abs(truth.position.routeDistanceM - run.failedAtRouteM) : 0.0;
  m.movedAfterBrakingM =
      run.brakedAtRouteM ? std::abs(truth.position.routeDistanceM - *run.brakedAtRouteM) : 0.0;
  const std::size_t visited = m.robot.navigator.nodesVisited;
  const std::size_t skipped = m.robot.navigator.nodesSkipped;
  const bool isClean = m.lostUnreported == 0 && m.deliveries.duplicates == 0;
  if (m.robot.state == robot::NavState::Done && isClean && visited == m.stops.size() &&
      m.deliveries.delivered == m.robot.samplesTaken) {
    m.outcome = "completed";
  } else if (m.robot.state == robot::NavState::Done && isClean && skipped > 0 &&
             visited + skipped == m.stops.size()) {
    m.outcome = "completed_skipping";
  } else if (m.robot.state == robot::NavState::Failed && isClean && m.isAtRest &&
             run.brakedAtRouteM && m.movedAfterBrakingM <= kSafeStopDriftM &&
             run.link->counters().failedBeaconsFromFirmware > 0) {
    m.outcome = "safe_stop";
  } else {
    m.outcome = "unfinished";
  }
  return m;
}

// A mission passes only when the robot did what it was sent to do: every planned node stopped
// at and visited, every sample delivered once, the navigator done.
void missionFailures(const MissionFigures& m, std::vector<std::string>& failures) {
  if (m.robot.state != robot::NavState::Done) {
    failures.push_back(std::string("the mission did not end: navigator state ") +
                       std::to_string(static_cast<int>(m.robot.state)) +
                       (m.robot.state == robot::NavState::Failed
                            ? std::string(", failed: ") + failureName(m.robot.failure)
                            : std::string()) +
                       " (docs/navigator.md)");
  }
  if (m.robot.navigator.nodesVisited < m.stops.size()) {
    failures.push_back("visited " + std::to_string(m.robot.navigator.nodesVisited) + " of " +
                       std::to_string(m.stops.size()) + " relay nodes");
  }
  for (const hil::sil::StopResult& s : m.stops) {
    if (!s.errorM) {
      failures.push_back("no stop for relay node " + std::to_string(s.planned.rna) + " at " +
                         s.planned.fittingId);
    }
  }
  if (m.deliveries.delivered != m.robot.samplesTaken) {
    failures.push_back(std::to_string(m.deliveries.delivered) + " of " +
                       std::to_string(m.robot.samplesTaken) + " samples delivered");
  }
  if (m.deliveries.duplicates != 0) {
    failures.push_back(std::to_string(m.deliveries.duplicates) + " samples delivered twice");
  }
}

std::string report(const Options& options, const sim::Scenario& scenario, uint64_t seed,
                   double wallS, const std::vector<std::string>& failures,
                   const MissionFigures& mission) {
  const sim::GroundTruth truth = run.world->groundTruth();
  const hil::sil::WorldLinkCounters& link = run.link->counters();
  const board::link::LinkCounters firmwareLink = board::link::counters();
  const kernel::KernelStats kernelStats = firmwareStats();
  const double simS = run.world->timeS();
  std::ostringstream j;
  j << std::setprecision(10);
  j << "{\n";
  j << "  \"result\": " << jsonString(failures.empty() ? "pass" : "fail") << ",\n";
  j << "  \"failures\": [";
  for (std::size_t i = 0; i < failures.size(); ++i) {
    j << (i ? ", " : "") << jsonString(failures[i]);
  }
  j << "],\n";
  j << "  \"scenario\": " << jsonString(scenario.name) << ",\n";
  j << "  \"scenario_file\": " << jsonString(options.scenarioPath) << ",\n";
  j << "  \"seed\": " << seed << ",\n";
  j << "  \"stop_reason\": " << jsonString(run.stopReason) << ",\n";
  j << "  \"sim_time_s\": " << simS << ",\n";
  j << "  \"wall_time_s\": " << wallS << ",\n";
  j << "  \"realtime_factor\": " << (wallS > 0.0 ? simS / wallS : 0.0) << ",\n";
  j << "  \"relay_nodes_planned\": " << mission.stops.size() << ",\n";
  j << "  \"relay_nodes_visited\": " << static_cast<int>(mission.robot.navigator.nodesVisited)
    << ",\n";
  j << "  \"samples_taken\": " << mission.robot.samplesTaken << ",\n";
  j << "  \"samples_delivered\": " << mission.deliveries.delivered << ",\n";
  j << "  \"duplicates_delivered\": " << mission.deliveries.duplicates << ",\n";
  j << "  \"stop_error_m\": [";
  bool isFirstStop = true;
  for (const hil::sil::StopResult& s : mission.stops) {
    if (s.errorM) {
      j << (isFirstStop ? "" : ", ") << std::abs(*s.errorM);
      isFirstStop = false;
    }
  }
  j << "],\n";
  j << "  \"turns_completed\": " << mission.turnsCompleted << ",\n";
  j << "  \"commands_refused\": " << mission.robot.commandsRefused << ",\n";
  j << "  \"battery_used_ah\": " << truth.chargeUsedMah / 1000.0 << ",\n";
  j << "  \"tick_overruns\": " << kernelStats.tickOverruns << ",\n";
  j << "  \"navigator_state\": " << static_cast<int>(mission.robot.state) << ",\n";
  j << "  \"uplink_lines_malformed\": " << mission.deliveries.malformed << ",\n";
  j << "  \"mission_outcome\": " << jsonString(mission.outcome) << ",\n";
  j << "  \"navigator_failure\": " << jsonString(failureName(mission.robot.failure)) << ",\n";
  j << "  \"relay_nodes_skipped\": " << static_cast<int>(mission.robot.navigator.nodesSkipped)
    << ",\n";
  j << "  \"samples_held\": " << static_cast<int>(mission.robot.heldRecords) << ",\n";
  j << "  \"samples_store_refused\": " << mission.robot.recordsStoreRefused << ",\n";
  j << "  \"samples_given_up\": " << mission.robot.session.undelivered << ",\n";
  j << "  \"samples_lost_unreported\": " << mission.lostUnreported << ",\n";
  const session::CommandCounters& verdicts = mission.robot.commandVerdicts;
  j << "  \"command_verdicts\": {\"accepted\": " << verdicts.accepted
    << ", \"duplicates\": " << verdicts.duplicates << ", \"forged\": " << verdicts.forged
    << ", \"altered\": " << verdicts.altered << ", \"replayed\": " << verdicts.replayed
    << ", \"unsolicited\": " << verdicts.unsolicited << "},\n";
  const session::SessionCounters& sc = mission.robot.session;
  j << "  \"robot_session\": {\"data_sent\": " << sc.dataSent
    << ", \"retransmissions\": " << sc.retransmissions << ", \"acknowledged\": " << sc.delivered
    << ", \"given_up\": " << sc.undelivered << ", \"stale_acks\": " << sc.staleAcks
    << ", \"done_sent\": " << sc.doneSent << ", \"commands_lost\": " << sc.commandsLost << "},\n";
  j << "  \"beacons_sent\": " << link.beaconsFromFirmware << ",\n";
  j << "  \"failed_beacons_sent\": " << link.failedBeaconsFromFirmware << ",\n";
  j << "  \"at_rest\": " << (mission.isAtRest ? "true" : "false") << ",\n";
  j << "  \"failed_at_s\": "
    << (run.failedAtMs ? jsonNumber(*run.failedAtMs / 1000.0) : std::string("null")) << ",\n";
  j << "  \"moved_after_failure_m\": " << mission.movedAfterFailureM << ",\n";
  j << "  \"moved_after_braking_m\": " << mission.movedAfterBrakingM << ",\n";
  const sim::FaultCounters& fc = truth.faults;
  j << "  \"faults\": {\"packets_lost\": " << fc.packetsLost
    << ", \"packets_corrupted\": " << fc.packetsCorrupted
    << ", \"packets_silenced\": " << fc.packetsSilenced
    << ", \"adverts_rewritten\": " << fc.advertsRewritten
    << ", \"rogue_overheard\": " << fc.rogueOverheard << ", \"rogue_sent\": " << fc.rogueSent
    << ", \"packets_duplicated\": " << fc.packetsDuplicated
    << ", \"packets_delayed\": " << fc.packetsDelayed << "},\n";
  j << "  \"ground_truth\": " << hil::sil::groundTruthJson(truth) << ",\n";
  j << "  \"link\": {\n";
  j << "    \"frames_to_firmware\": " << link.framesToFirmware << ",\n";
  j << "    \"frames_from_firmware\": " << link.framesFromFirmware << ",\n";
  j << "    \"tick_acks\": " << link.tickAcks << ",\n";
  j << "    \"unacknowledged_ticks\": " << run.unacknowledgedTicks << ",\n";
  j << "    \"rig_protocol_errors\": " << run.link->errors().total() << ",\n";
  j << "    \"firmware_protocol_errors\": " << board::link::errors().total() << ",\n";
  j << "    \"radio_packets_to_firmware\": " << link.radioPacketsToFirmware << ",\n";
  j << "    \"radio_packets_into_rx_fifo\": " << firmwareLink.radioPacketsIn << ",\n";
  j << "    \"radio_packets_refused_by_chip\": " << firmwareLink.radioPacketsRefused << ",\n";
  j << "    \"radio_packets_from_firmware\": " << link.radioPacketsFromFirmware << ",\n";
  j << "    \"encoder_edges\": " << firmwareLink.encoderEdges << ",\n";
  j << "    \"control_commands_sent\": " << link.controlCommandsToFirmware << ",\n";
  j << "    \"control_commands_to_firmware\": " << firmwareLink.controlCommandsIn << ",\n";
  j << "    \"control_commands_dropped\": " << firmwareLink.controlCommandsDropped << "\n";
  j << "  },\n";
  const std::vector<uint32_t>& sentMs = run.link->controlCommandSentMs();
  j << "  \"control\": "
    << hil::sil::controlJson(run.control, sentMs, run.metrics ? &*run.metrics : nullptr, truth)
    << ",\n";
  j << "  \"relay_nodes\": " << hil::sil::relayNodesJson(*run.relays) << ",\n";
  j << "  \"mission\": " << hil::sil::missionJson(mission.stops, truth) << ",\n";
  j << "  \"firmware\": {\n";
  j << "    \"ticks\": " << kernelStats.ticks << ",\n";
  j << "    \"tick_overruns\": " << kernelStats.tickOverruns << ",\n";
  j << "    \"watchdog_withheld\": " << kernelStats.watchdogWithheld << ",\n";
  j << "    \"watchdog_expired\": " << (kernel::port::host::hasWatchdogExpired() ? "true" : "false")
    << "\n";
  j << "  }\n";
  j << "}\n";
  return j.str();
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parseOptions(argc, argv);
  sim::LoadResult<sim::Scenario> loaded = sim::loadScenario(options.scenarioPath);
  if (!loaded) {
    const sim::ConfigError& e = loaded.error();
    std::cerr << "pipenav-sil: " << e.file() << ':' << e.line() << ':' << e.column() << ": "
              << e.field() << ": " << e.problem() << '\n';
    return 2;
  }
  const sim::Scenario& scenario = loaded.value();
  const uint64_t seed = options.seed.value_or(scenario.seed);
  sim::World world(scenario, seed);
  hil::sil::WorldLink link(world);
  hil::sil::RelayNodes relays(world);
  run.relays = &relays;
  std::ofstream logFile;
  if (!options.logPath.empty() && options.logPath != "-") {
    logFile.open(options.logPath);
    if (!logFile) {
      std::cerr << "pipenav-sil: cannot write the mission log " << options.logPath << '\n';
      return 2;
    }
  }
  std::ostream* logStream =
      options.logPath.empty() ? nullptr : (options.logPath == "-" ? &std::cerr : &logFile);
  hil::sil::MissionLog missionLog(logStream, hil::sil::plannedStops(world.network()));
  run.log = &missionLog;
  run.world = &world;
  run.link = &link;
  run.stepsPerTick =
      std::max<uint32_t>(1, static_cast<uint32_t>(std::lround(0.001 / world.stepS())));
  const std::optional<double> scenarioSeconds =
      scenario.control ? scenario.control->durationS : std::nullopt;
  if (options.isMission && scenario.control) {
    usage("--mission: the scenario has a control section (the rig's commands would take over)");
  }
  run.isMission = options.isMission;
  const double seconds = options.seconds.value_or(
      scenarioSeconds.value_or(run.isMission ? kDefaultMissionSeconds : kDefaultSeconds));
  run.limitMs = static_cast<uint32_t>(std::lround(seconds * 1000.0));
  if (scenario.control) {
    run.control = &*scenario.control;
    link.setControlSchedule(scenario.control->commands);
    if (const auto window = hil::sil::metricWindow(*scenario.control, run.limitMs / 1000.0)) {
      run.metrics.emplace(*window);
    }
  }

  if (!options.csvDirectory.empty()) {
    std::error_code error;
    std::filesystem::create_directories(options.csvDirectory, error);
    run.csv.open(std::filesystem::path(options.csvDirectory) / "trajectory.csv");
    if (!run.csv) {
      std::cerr << "pipenav-sil: cannot write " << options.csvDirectory << "/trajectory.csv\n";
      return 2;
    }
    run.csv << "time_s,route_distance_m,speed_mps,psi_deg,phi_deg,wheel0_radps,wheel1_radps,"
               "wheel2_radps,duty0,duty1,duty2,battery_v,pump_on,speed_setpoint_mps,"
               "turn_rotation_deg,pipe_rotation_deg,x_m,y_m,z_m";
    for (const sim::MissionEntry& node : run.world->missionMap()) {
      run.csv << ",rss_dbm_rna" << node.rna;
    }
    run.csv << '\n';
  }
  if (!options.consolePath.empty() &&
      std::freopen(options.consolePath.c_str(), "w", stdout) == nullptr) {
    std::cerr << "pipenav-sil: cannot write the console log " << options.consolePath << '\n';
    return 2;
  }

  // The firmware starts as on the bench: its sensors already see the world at time 0.
  run.link->sensorFrames(0, run.frames);
  for (const protocol::Frame& frame : run.frames) {
    board::link::deliver(frame, 0);
  }
  // A mission: the robot is configured as for a deployment before it boots (its map from the
  // scenario's network and the deployment key in its EEPROM), so it starts the mission itself.
  if (run.isMission) {
    configureRobot(scenario);
  }
  // The robot on the process's own board (the relay nodes have theirs): no time limit of its
  // own, the lock-step loop stops it.
  board::setRigClock(&lockStep, nullptr);
  kernel::port::host::setStopAtCycles(0);
  static robot::App robotFirmware;  // as on the target: one static object
  run.robot = &robotFirmware;
  if (options.isNaiveStop) {
    robot::NavigatorConfig naive;
    naive.naiveStop = true;
    robotFirmware.configureNavigator(naive);
  }
  const Clock::time_point wallStart = Clock::now();
  robotFirmware.run();
  const double wallS = std::chrono::duration<double>(Clock::now() - wallStart).count();
  std::fflush(stdout);

  std::vector<std::string> failures;
  if (firmwareStats().ticks == 0) {
    failures.push_back("the firmware never ticked");
  }
  if (kernel::port::host::hasWatchdogExpired()) {
    failures.push_back("the firmware's watchdog expired");
  }
  if (run.unacknowledgedTicks != 0) {
    failures.push_back(std::to_string(run.unacknowledgedTicks) +
                       " ticks without the firmware's TickAck");
  }
  if (run.link->errors().total() != 0 || board::link::errors().total() != 0) {
    failures.push_back("protocol errors on the link");
  }
  if (board::link::counters().controlCommandsDropped != 0) {
    failures.push_back(std::to_string(board::link::counters().controlCommandsDropped) +
                       " motion commands dropped by the firmware's link (its queue was full)");
  }
  for (const uint16_t rna : relays.failedNodes()) {
    failures.push_back("relay node " + std::to_string(rna) + "'s firmware stopped");
  }
  const sim::GroundTruth truth = world.groundTruth();
  if (truth.jammed) {
    failures.push_back("the robot jammed");
  }
  // A run passes only when the robot got through every fitting it entered.
  for (const std::string& failure : hil::sil::fittingFailures(truth)) {
    failures.push_back(failure);
  }
  const MissionFigures mission = missionFigures(truth);
  if (run.isMission) {
    missionFailures(mission, failures);
  }
  const std::string json = report(options, scenario, seed, wallS, failures, mission);
  if (!options.jsonPath.empty()) {
    std::ofstream file(options.jsonPath);
    file << json;
    if (!file) {
      std::cerr << "pipenav-sil: cannot write " << options.jsonPath << '\n';
      return 2;
    }
  }
  std::cerr << "pipenav-sil: " << scenario.name << ": " << (failures.empty() ? "pass" : "fail")
            << " after " << world.timeS() << " s simulated (" << run.stopReason << ") in " << wallS
            << " s wall\n";
  for (const std::string& failure : failures) {
    std::cerr << "pipenav-sil: failure: " << failure << '\n';
  }
  return failures.empty() ? 0 : 1;
}
