// hil/sil/mission_sim.cpp — the kinematic mission (see mission_sim.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "hil/sil/mission_sim.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "hil/sim/radio_channel.hpp"

namespace robot::test {
namespace {

using hil::sim::ConfigurationType;
using hil::sim::MissionEntry;
using hil::sim::PipeNetwork;
using hil::sim::RouteLeg;
using hil::sim::Scenario;

robot::ConfigurationType toRobot(ConfigurationType type) {
  return static_cast<robot::ConfigurationType>(static_cast<uint8_t>(type));
}

std::vector<MissionEntry> relayEntries(const Scenario& scenario) {
  std::vector<MissionEntry> entries;
  for (const MissionEntry& e : scenario.network.missionMap()) {
    entries.push_back(e);
  }
  return entries;
}

double fittingDiameterM(const Scenario& s, const MissionEntry& e) {
  return s.network.fittings()[static_cast<std::size_t>(e.fitting)].diameterM;
}

// The fitting's leg on the route (the leg starting at the entry's route distance).
const RouteLeg* fittingLeg(const Scenario& s, const MissionEntry& e) {
  for (const RouteLeg& leg : s.network.legs()) {
    if (leg.kind == hil::sim::LegKind::Fitting && leg.fitting == e.fitting) {
      return &leg;
    }
  }
  return nullptr;
}

// World::rssiToRelayDbm's geometry at route distance `xM`. `straightFrom` (a branch fitting's
// leg, or null): the robot has driven on past that inlet along the run instead of turning.
double rssiDbm(const Scenario& s, const hil::sim::RadioChannel& channel, int fitting, double xM,
               int& hint, const RouteLeg* straightFrom) {
  const PipeNetwork& net = s.network;
  hint = net.legAt(xM, hint);
  const RouteLeg* legAtX = &net.legs()[static_cast<std::size_t>(hint)];
  Eigen::Vector3d robotM = legAtX->positionAt(xM - legAtX->startM);
  if (straightFrom != nullptr && xM > straightFrom->startM) {
    legAtX = straightFrom;
    robotM = straightFrom->entryPositionM +
             straightFrom->entryFrame.col(0) * (xM - straightFrom->startM);
  }
  const RouteLeg& leg = *legAtX;
  const Eigen::Vector3d antennaM =
      net.relayAntennaPositionM(fitting, s.robot.radio.relayAntennaHeightM);
  const hil::sim::Fitting& f = net.fittings()[static_cast<std::size_t>(fitting)];
  const double insideM = 0.5 * leg.diameterM;
  const double soilM = f.relay->burialDepthM;
  const double verticalM = antennaM(2) - robotM(2);
  const double airAboveM = std::max(0.0, verticalM - insideM - soilM);
  const double layersM = insideM + soilM + airAboveM;
  const double slant = std::max(1.0, (antennaM - robotM).norm() / layersM);
  hil::sim::RadioPath path;
  path.waterM = leg.filled ? insideM * slant : 0.0;
  path.soilM = soilM * slant;
  path.airM = (airAboveM + (leg.filled ? 0.0 : insideM)) * slant;
  path.throughPipeWall = true;
  return channel.rssiDbm(path);
}

}  // namespace

std::vector<double> stopPointsM(const Scenario& scenario) {
  std::vector<double> stops;
  for (const MissionEntry& e : relayEntries(scenario)) {
    double stopM = e.routeDistanceM;
    if (e.configuration == ConfigurationType::TeeRun ||
        e.configuration == ConfigurationType::WyeRun) {
      stopM += 0.5 * fittingDiameterM(scenario, e);  // beneath the node
    } else if (e.configuration == ConfigurationType::End) {
      stopM -= kEndStandoffM;
    }
    stops.push_back(stopM);
  }
  return stops;
}

MissionMap missionMapFromScenario(const Scenario& scenario) {
  MissionMap map{};
  const std::vector<MissionEntry> entries = relayEntries(scenario);
  const std::vector<double> stops = stopPointsM(scenario);
  double previousM = scenario.start.routeOffsetM;
  const double axialM = scenario.robot.body.wheelAxialOffsetM;
  for (std::size_t k = 0; k < entries.size() && k < kMaxMissionNodes; ++k) {
    const MissionEntry& e = entries[k];
    const hil::sim::Fitting& f = scenario.network.fittings()[static_cast<std::size_t>(e.fitting)];
    MissionNode& n = map.nodes[map.count++];
    n.rna = e.rna;
    n.type = toRobot(e.configuration);
    n.legMm = static_cast<uint32_t>(std::lround((stops[k] - previousM) * 1000.0));
    previousM = stops[k];
    const RouteLeg* leg = fittingLeg(scenario, e);
    double peakM = e.routeDistanceM;  // an end: the antenna above the cap
    if (f.type == hil::sim::FittingType::Bend) {
      peakM += 0.5 * f.angleRad * f.radiusDiameters * f.diameterM;
    } else if (f.type != hil::sim::FittingType::End) {
      peakM += 0.5 * f.diameterM;
    }
    n.peakOffsetMm = static_cast<int16_t>(std::lround((peakM - stops[k]) * 1000.0));
    n.sightAtStopMm = 0;
    if (f.type == hil::sim::FittingType::Bend || f.type == hil::sim::FittingType::End) {
      // Seen from the approach and extrapolated to the stop point: at the inlet the sensor is
      // already inside the bend, where the reading is no longer linear in the travel.
      constexpr double kBackM = 0.5;
      const double sightM =
          scenario.network.straightAheadM(stops[k] + axialM - kBackM, 0, 10.0) - kBackM;
      if (sightM <= scenario.robot.rangefinder.maxRangeM) {
        n.sightAtStopMm = static_cast<uint16_t>(std::lround(sightM * 1000.0));
      }
    }
    n.pipeDiameterMm = static_cast<uint16_t>(std::lround(f.diameterM * 1000.0));
    n.turnRadiusEighthD = 0;
    if (configurationTurnDeg(n.type) != 0 && leg != nullptr && leg->curvaturePerM > 0.0) {
      n.turnRadiusEighthD =
          static_cast<uint8_t>(std::lround(8.0 / (leg->curvaturePerM * f.diameterM)));
    }
  }
  return map;
}

MissionSimResult runMissionSim(const Scenario& scenario, const MissionSimConfig& config) {
  MissionSimResult result;
  const PipeNetwork& net = scenario.network;
  const std::vector<MissionEntry> entries = relayEntries(scenario);
  const std::vector<double> stops = stopPointsM(scenario);
  const hil::sim::RadioChannel channel(scenario.robot.radio);
  const hil::sim::RangefinderParams& rp = scenario.robot.rangefinder;

  std::mt19937_64 rng(config.seed * 0x9E3779B97F4A7C15ULL + 17);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  const bool rangefinder = config.rangefinder && scenario.start.rangefinderFitted;
  NavigatorConfig navConfig;
  navConfig.naiveStop = config.naive;
  navConfig.rangefinderFitted = rangefinder;
  if (config.passSpeedMps > 0.0) {
    navConfig.passSpeedMps = static_cast<float>(config.passSpeedMps);
  }
  Navigator nav(navConfig);
  nav.setMap(missionMapFromScenario(scenario));

  constexpr double kStepS = 0.01;
  constexpr int kNavEvery = 5;  // 50 ms navigation period
  const double scale = config.odometryScaleSigma * gauss(rng);
  double xM = scenario.start.routeOffsetM;
  double vMps = 0.0;
  double setpointMps = 0.0;
  double odometryM = 0.0;
  double stillS = 0.0;
  int hint = 0;
  std::vector<double> nextAdvertS(entries.size());
  for (double& t : nextAdvertS) {
    t = uniform(rng) * config.advertPeriodS;
  }
  std::vector<bool> inService(entries.size(), true);
  // The relay side: a command is due at this time (< 0: none).
  double commandDueS = -1.0;
  double samplesDueS = -1.0;
  double uploadDueS = -1.0;
  double turnLeftM = 0.0;  // route left to travel in a turn
  bool turnComplete = false;
  MotionCommand command = {MotionPhase::Idle, 0.0f, 0.0f, 0.0f};

  nav.start(0.0f, 0);
  const double rampMps2 = 0.2;
  const double lagS = 0.15;
  for (long step = 0;; ++step) {
    const double tS = step * kStepS;
    result.simTimeS = tS;
    if (tS > config.maxSimS) {
      break;
    }
    // Plant: the controller's ramped set-point, the body following it with a lag.
    double targetMps = 0.0;
    if (command.phase == MotionPhase::TrackSpeed) {
      targetMps = command.speedMps;
    } else if (command.phase == MotionPhase::Turn) {
      targetMps = 0.15;
    }
    const double dv = std::clamp(targetMps - setpointMps, -rampMps2 * kStepS, rampMps2 * kStepS);
    setpointMps += dv;
    vMps += (setpointMps - vMps) * (kStepS / lagS);
    if (command.phase == MotionPhase::Idle) {
      vMps = 0.0;
      setpointMps = 0.0;
    }
    double travelM = vMps * kStepS;
    if (command.phase == MotionPhase::Turn && !turnComplete) {
      travelM = std::min(travelM, turnLeftM);
      turnLeftM -= travelM;
      if (turnLeftM <= 0.0) {
        turnComplete = true;
      }
    }
    xM += travelM;
    odometryM += travelM * (1.0 + scale + config.slipNoise * gauss(rng));
    stillS =
        (command.phase == MotionPhase::HoldStill && std::abs(vMps) < 0.005) ? stillS + kStepS : 0.0;
    if (step % kNavEvery != 0) {
      continue;
    }
    NavigatorInputs in{};
    in.odometryM = static_cast<float>(odometryM);
    in.controllerPhase = command.phase == MotionPhase::Turn && turnComplete
                             ? MotionPhase::TrackSpeed
                             : command.phase;
    in.isStill = stillS >= 0.3;
    in.turnComplete = turnComplete;
    in.controllerFault = ControlFault::None;
    if (rangefinder) {
      const double trueM =
          net.straightAheadM(xM + scenario.robot.body.wheelAxialOffsetM, hint, 2.0 * rp.maxRangeM);
      const double measuredM = trueM + gauss(rng) * (rp.noiseSigmaM + rp.noiseFraction * trueM);
      if (trueM <= rp.maxRangeM && measuredM <= rp.maxRangeM) {
        in.rangeValid = true;
        in.rangeM = static_cast<float>(measuredM);
      }
    }
    // Ahead of a branch node and not turning: past its inlet the robot is in the tee's run.
    const RouteLeg* straightFrom = nullptr;
    if (command.phase != MotionPhase::Turn && nav.nodeIndex() < entries.size()) {
      const MissionEntry& e = entries[nav.nodeIndex()];
      if (e.configuration == ConfigurationType::TeeBranch ||
          e.configuration == ConfigurationType::WyeBranch) {
        straightFrom = fittingLeg(scenario, e);
      }
    }
    // Advertisements since the previous navigation step.
    for (std::size_t k = 0; k < entries.size(); ++k) {
      while (nextAdvertS[k] <= tS) {
        nextAdvertS[k] += config.advertPeriodS;
        if (!inService[k]) {
          continue;
        }
        const double trueDbm =
            rssiDbm(scenario, channel, entries[k].fitting, xM, hint, straightFrom);
        if (trueDbm < scenario.robot.radio.detectionFloorDbm ||
            uniform(rng) < channel.packetErrorRate(trueDbm, config.advertBytes)) {
          continue;
        }
        if (in.advertCount < NavigatorInputs::kMaxAdverts) {
          AdvertHeard& a = in.adverts[in.advertCount++];
          a.rna = entries[k].rna;
          a.rssiDbm = static_cast<int16_t>(std::lround(trueDbm + config.rssiNoiseDb * gauss(rng)));
        }
      }
    }
    const uint32_t nowMs = static_cast<uint32_t>(std::lround(tS * 1000.0));
    if (commandDueS >= 0.0 && tS >= commandDueS) {
      commandDueS = -1.0;
      const MissionEntry& e = entries[nav.nodeIndex()];
      const hil::sim::Fitting& f = net.fittings()[static_cast<std::size_t>(e.fitting)];
      in.commandReceived = true;
      in.command.rna = e.rna;
      in.command.kind =
          static_cast<robot::ConfigurationType>(static_cast<uint8_t>(e.configuration));
      in.command.turnAzimuthDeg =
          static_cast<int16_t>(std::lround((f.directionRad - M_PI / 2.0) * 180.0 / M_PI));
      if (in.command.turnAzimuthDeg > 180) {
        in.command.turnAzimuthDeg = static_cast<int16_t>(in.command.turnAzimuthDeg - 360);
      }
      in.command.turnSpeedMmps = 150;
    }
    if (samplesDueS >= 0.0 && tS >= samplesDueS) {
      in.samplesReady = true;
    }
    if (uploadDueS >= 0.0 && tS >= uploadDueS) {
      in.uploadFinished = true;
      uploadDueS = -1.0;
    }
    const NavigatorOutputs out = nav.step(in, nowMs);
    if (out.command.phase == MotionPhase::Turn && command.phase != MotionPhase::Turn) {
      const MissionEntry& e = entries[nav.nodeIndex()];
      const RouteLeg* leg = fittingLeg(scenario, e);
      turnLeftM = leg != nullptr ? leg->lengthM : 0.5;
      turnComplete = false;
    }
    if (out.command.phase != MotionPhase::Turn) {
      turnComplete = false;
    }
    command = out.command;
    if (out.startSampling) {
      samplesDueS = tS + 1.0;
    }
    if (out.sendRecords) {
      samplesDueS = -1.0;
      uploadDueS = tS + 0.5;
    }
    if (out.sendDoneTransmission && uniform(rng) >= config.commandLossProbability) {
      commandDueS = tS + 0.3;
    }
    if (out.event == NavEvent::LegStarted) {
      for (std::size_t k = 0; k < nav.nodeIndex() && k < inService.size(); ++k) {
        inService[k] = false;  // paper part 5: the node behind leaves service
      }
    }
    if (out.event == NavEvent::Stopped) {
      const std::size_t k = nav.nodeIndex();
      StopRecord r;
      r.rna = entries[k].rna;
      r.errorM = xM - stops[k];
      r.fix = nav.estimator().fix();
      result.stops.push_back(r);
    }
    if (nav.state() == NavState::Done || nav.state() == NavState::Failed) {
      result.completed = nav.state() == NavState::Done;
      break;
    }
  }
  result.finalState = nav.state();
  result.failure = nav.failure();
  result.counters = nav.counters();
  return result;
}

}  // namespace robot::test
