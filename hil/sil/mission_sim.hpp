// hil/sil/mission_sim.hpp — a kinematic mission around the real navigator: the
// scenario's pipe network and relay nodes (hil/sim), the radio model's RSS and packet error
// rate with RSSI noise, odometry with a per-run scale error and slip noise, the rangefinder's
// noise; used by the navigator tests and by pipenav-stop-bench (docs/navigator.md).
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "apps/robot/mission_map.hpp"
#include "apps/robot/navigator.hpp"
#include "hil/sim/scenario.hpp"

namespace robot::test {

/// The robot's mission map as a survey of the scenario's network would give it: the RNAs in
/// route order, each stop point's odometry leg, the RSS peak's offset, the rangefinder's
/// reading at the stop point (bends and caps within its range).
MissionMap missionMapFromScenario(const hil::sim::Scenario& scenario);

/// The stop point of mission entry `k` along the route, m (inlet; beneath the node for a run;
/// short of a cap by kEndStandoffM).
constexpr double kEndStandoffM = 0.4;
std::vector<double> stopPointsM(const hil::sim::Scenario& scenario);

struct MissionSimConfig {
  uint64_t seed = 1;
  bool naive = false;
  double odometryScaleSigma = 0.01;     ///< per-run wheel radius / slip scale error, 1 sigma
  double slipNoise = 0.05;              ///< per-step odometry noise, fraction of the step's travel
  double rssiNoiseDb = 1.5;             ///< RSSI reading noise, 1 sigma (integer dBm reported)
  double advertPeriodS = 0.05;          ///< each relay node's AAT period
  std::size_t advertBytes = 12;         ///< FIFO bytes of an advertisement
  double commandLossProbability = 0.0;  ///< each motion command lost with this probability
  bool rangefinder = true;
  double passSpeedMps = 0.0;  ///< beneath a passable node (0: the navigator's default) ///< the
                              ///< scenario's rangefinder (when it has one)
  double maxSimS = 3600.0;
};

struct StopRecord {
  uint16_t rna = 0;
  double errorM = 0.0;  ///< true rest position minus the intended stop point
  StopFix fix = StopFix::Odometry;
};

struct MissionSimResult {
  bool completed = false;  ///< Done reached
  NavState finalState = NavState::Idle;
  NavFailure failure = NavFailure::None;
  std::vector<StopRecord> stops;
  double simTimeS = 0.0;
  NavigatorCounters counters{};
};

MissionSimResult runMissionSim(const hil::sim::Scenario& scenario, const MissionSimConfig& config);

}  // namespace robot::test
