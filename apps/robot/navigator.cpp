// apps/robot/navigator.cpp — the mission state machine (see navigator.hpp, docs/navigator.md).
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/navigator.hpp"

#include <math.h>

namespace robot {
namespace {

constexpr float kRadPerDeg = 3.14159265f / 180.0f;
// Straight on from a tee or wye: at the pass speed up to D + this past the stop point.
constexpr float kSlowDepartMarginM = 0.1f;

float absolute(float x) { return x < 0.0f ? -x : x; }

bool isLegState(NavState s) {
  return s == NavState::Cruise || s == NavState::Approach || s == NavState::PassUnder ||
         s == NavState::Position;
}

bool isMovingState(NavState s) {
  return isLegState(s) || s == NavState::Turn || s == NavState::Depart;
}

// The way through the fitting the command asks for must be one the map's fitting offers from
// where the robot stopped: the same; or straight on from a branch node's inlet.
bool isCompatible(ConfigurationType mapped, ConfigurationType commanded) {
  if (mapped == commanded) {
    return true;
  }
  return (mapped == ConfigurationType::TeeBranch && commanded == ConfigurationType::TeeRun) ||
         (mapped == ConfigurationType::WyeBranch && commanded == ConfigurationType::WyeRun);
}

}  // namespace

Navigator::Navigator(const NavigatorConfig& config, const StopEstimatorConfig& estimator)
    : config_(config), estimator_(estimator) {
  defaultMissionMap(map_);
}

void Navigator::start(float odometryM, uint32_t nowMs) {
  counters_ = {0, 0, 0, 0, 0, 0, 0, 0};
  failure_ = NavFailure::None;
  lastRna_ = 0;
  index_ = 0;
  doneReported_ = false;
  stopPointM_ = odometryM;
  stopWasFixed_ = true;  // the start point is known
  odometryScale_ = 1.0f;
  lastOdometryM_ = odometryM;
  if (map_.count == 0) {
    state_ = NavState::Idle;
    return;
  }
  beginLeg(odometryM, nowMs);
}

void Navigator::abort() {
  state_ = NavState::Idle;
  command_ = {MotionPhase::Idle, 0.0f, 0.0f, 0.0f};
}

void Navigator::enter(NavState state, uint32_t nowMs) {
  state_ = state;
  stateSinceMs_ = nowMs;
}

void Navigator::beginLeg(float originM, uint32_t nowMs) {
  legFromFix_ = stopWasFixed_;
  stopPointM_ = originM;
  heard_ = false;
  searching_ = false;
  searchGivenUp_ = false;
  repositions_ = 0;
  commandRetries_ = 0;
  estimator_.begin(node(), originM, odometryScale_);
  enter(NavState::Cruise, nowMs);
}

float Navigator::missingMarginM() const {
  const MissionNode& n = map_.nodes[index_];
  return config_.missingMarginM + config_.missingFraction * 0.001f * static_cast<float>(n.legMm) +
         0.001f * absolute(static_cast<float>(n.peakOffsetMm));
}

void Navigator::note(NavigatorOutputs& out, NavEvent event, float value) {
  // The more important event of a step wins: a later one replaces an earlier one unless the
  // earlier is a failure or a stop.
  if (out.event == NavEvent::ControllerFault || out.event == NavEvent::Stopped ||
      out.event == NavEvent::NodeMissing || out.event == NavEvent::CommandLost ||
      out.event == NavEvent::RnaOutOfOrder) {
    return;
  }
  out.event = event;
  out.eventValue = value;
}

void Navigator::track(float speedMps, NavigatorOutputs& out) {
  // The controller reads a TrackSpeed set-point every step: only a change of phase is new.
  if (command_.phase != MotionPhase::TrackSpeed) {
    out.commandIsNew = true;
  }
  command_ = {MotionPhase::TrackSpeed, speedMps, 0.0f, 0.0f};
}

void Navigator::hold(NavigatorOutputs& out) {
  if (command_.phase != MotionPhase::HoldStill) {
    command_ = {MotionPhase::HoldStill, 0.0f, 0.0f, 0.0f};
    out.commandIsNew = true;
  }
}

void Navigator::fail(NavFailure failure, uint32_t nowMs, NavigatorOutputs& out) {
  failure_ = failure;
  enter(NavState::Failed, nowMs);
  // Idle first: it clears a latched controller fault; the next step holds still.
  command_ = {MotionPhase::Idle, 0.0f, 0.0f, 0.0f};
  out.commandIsNew = true;
  lastBeaconMs_ = nowMs;
  out.beaconPosition = true;
  NavEvent event = NavEvent::Beacon;
  switch (failure) {
    case NavFailure::NodeMissing:
      event = NavEvent::NodeMissing;
      break;
    case NavFailure::OutOfOrder:
      event = NavEvent::RnaOutOfOrder;
      break;
    case NavFailure::CommandLost:
      event = NavEvent::CommandLost;
      break;
    case NavFailure::ControllerFault:
      event = NavEvent::ControllerFault;
      break;
    case NavFailure::None:
    case NavFailure::StopNotReached:
      break;
  }
  out.event = NavEvent::None;  // the failure is this step's event
  note(out, event);
}

void Navigator::handleAdverts(const NavigatorInputs& in, uint32_t nowMs, NavigatorOutputs& out) {
  const uint8_t count =
      in.advertCount < NavigatorInputs::kMaxAdverts ? in.advertCount : NavigatorInputs::kMaxAdverts;
  for (uint8_t k = 0; k < count && state_ != NavState::Failed; ++k) {
    const AdvertHeard& advert = in.adverts[k];
    const int8_t j = map_.indexOf(advert.rna);
    if (j < 0) {
      if (counters_.unknownRnas < 0xFFFFU) {
        ++counters_.unknownRnas;
      }
      if (advert.rna != lastUnknownRna_) {
        lastUnknownRna_ = advert.rna;
        note(out, NavEvent::UnknownRna, static_cast<float>(advert.rna));
      }
      continue;
    }
    const uint8_t at = static_cast<uint8_t>(j);
    if (at == index_ && !isLegState(state_)) {
      lastHeardMs_ = nowMs;  // at the node, or leaving it (Depart watches it fall silent)
      continue;
    }
    if (at < index_) {
      if (counters_.staleRnas < 0xFFFFU) {
        ++counters_.staleRnas;  // a node behind, not yet out of service
      }
      continue;
    }
    if (!isLegState(state_)) {
      continue;  // at a node: the next ones wait for the next leg
    }
    if (at > index_ && heard_) {
      // The node expected has been heard on this leg: it is not missing, and one packet of the
      // next node's (heard through the pipe while passing beneath this one) must not skip it.
      // It did on 3 of 100 mission-network seeds: tee1 skipped 1.4 m into its pass beneath,
      // bend90 3.6 m ahead.
      continue;
    }
    if (at > index_) {
      // Ahead of the node expected: every node skipped must be one the robot passes straight
      // through; otherwise it has missed a turn and must not go on.
      for (uint8_t i = index_; i < at; ++i) {
        if (!isStraightThrough(map_.nodes[i].type)) {
          fail(NavFailure::OutOfOrder, nowMs, out);
          out.eventValue = static_cast<float>(advert.rna);
          return;
        }
      }
      float originM = estimator_.predictedM();
      for (uint8_t i = static_cast<uint8_t>(index_ + 1); i < at; ++i) {
        originM += 0.001f * static_cast<float>(map_.nodes[i].legMm);
      }
      counters_.nodesSkipped = static_cast<uint8_t>(counters_.nodesSkipped + (at - index_));
      index_ = at;
      stopWasFixed_ = false;  // the leg's origin is dead reckoning's
      beginLeg(originM, nowMs);
      note(out, NavEvent::NodeSkipped, static_cast<float>(advert.rna));
    }
    estimator_.addRss(in.odometryM, advert.rssiDbm);
    lastHeardMs_ = nowMs;
    if (!heard_) {
      heard_ = true;
      note(out, NavEvent::RnaHeard, static_cast<float>(advert.rna));
      if (config_.naiveStop) {
        hold(out);  // the paper's policy: stop where the RNA is first heard
        enter(NavState::Settle, nowMs);
      } else if (state_ == NavState::Cruise) {
        enter(NavState::Approach, nowMs);
      }
    }
  }
}

bool Navigator::moveToTarget(const NavigatorInputs& in, NavigatorOutputs& out) {
  const float errorM = estimator_.targetM() - in.odometryM;
  const float commandedMps = command_.phase == MotionPhase::TrackSpeed ? command_.speedMps : 0.0f;
  const float stopRunM = commandedMps * commandedMps / (2.0f * config_.rampMps2);
  const bool movingAway = commandedMps * errorM < 0.0f;
  if (absolute(errorM) <= config_.stopToleranceM + (movingAway ? 0.0f : stopRunM)) {
    hold(out);
    return true;
  }
  float speedMps = sqrtf(2.0f * config_.brakeMps2 * absolute(errorM));
  if (speedMps > config_.approachSpeedMps) {
    speedMps = config_.approachSpeedMps;
  }
  if (speedMps < config_.creepSpeedMps) {
    speedMps = config_.creepSpeedMps;
  }
  // Quantised to mm/s so that the set-point does not change every step.
  speedMps = 0.001f * static_cast<float>(static_cast<int16_t>(speedMps * 1000.0f + 0.5f));
  track(errorM < 0.0f ? -speedMps : speedMps, out);
  return false;
}

void Navigator::arrive(const NavigatorInputs& in, uint32_t nowMs, NavigatorOutputs& out) {
  const float errorM = in.odometryM - estimator_.targetM();
  if (!config_.naiveStop && absolute(errorM) > config_.restToleranceM) {
    if (repositions_ < config_.maxRepositions) {
      ++repositions_;
      enter(NavState::Position, nowMs);
      return;
    }
    fail(NavFailure::StopNotReached, nowMs, out);
    return;
  }
  if (counters_.nodesVisited < 0xFFU) {
    ++counters_.nodesVisited;
  }
  lastRna_ = node().rna;
  // The next leg starts at the stop point as estimated (the naive robot believes it is there).
  const bool fixed = estimator_.fix() != StopFix::Odometry;
  if (config_.learnOdometryScale && !config_.naiveStop && fixed && legFromFix_) {
    const float mappedM = 0.001f * static_cast<float>(node().legMm);
    float scale = (estimator_.targetM() - stopPointM_) / mappedM;
    if (scale < 1.0f - config_.maxScaleError) {
      scale = 1.0f - config_.maxScaleError;
    } else if (scale > 1.0f + config_.maxScaleError) {
      scale = 1.0f + config_.maxScaleError;
    }
    odometryScale_ = scale;
  }
  stopWasFixed_ = fixed;
  stopPointM_ = config_.naiveStop ? in.odometryM : estimator_.targetM();
  restOdometryM_ = in.odometryM;
  note(out, NavEvent::Stopped, errorM);
  out.startSampling = true;  // every node is sampled, the last one too
  enter(NavState::Sample, nowMs);
}

void Navigator::reanchorAfterHold() {
  // From the stop to the command the robot held its place (HoldStill keeps it on the wheels'
  // travel), but the odometry can run on: with a wheel free over an opening it is the other
  // two wheels', whose tilt parts no longer cancel, and it ran 51 cm back over a minute's hold
  // at the blind mission-network's tee2 (seed 2); the next leg then overran into the cap. The
  // stop point moves with it: the place is where the robot held.
  stopPointM_ += holdOdometryM_ - restOdometryM_;
  restOdometryM_ = holdOdometryM_;
}

void Navigator::afterNode(bool turned, uint32_t nowMs, NavigatorOutputs& out) {
  lastHeardMs_ = nowMs;
  // Straight on from a tee or wye (held above its opening, or at a branch node's inlet): the
  // opening is still under the robot, one wheel free, and in counter-flow the two others carry
  // the drag with a tilt moment only the arm springs hold (0.7 m/s: 13 deg at rest). Speeding
  // up there raised it to 21-25 deg and left the fitting misaligned (mission-long): the robot
  // leaves at the pass speed until one pipe diameter past the stop point.
  const MissionNode& n = node();
  slowDepartUntilM_ = stopPointM_;
  if (!turned && isPassable(n.type)) {
    float slowM = 0.001f * static_cast<float>(n.pipeDiameterMm) + kSlowDepartMarginM;
    // Within the part of a short next leg Depart may use (below).
    const float legM = 0.0005f * static_cast<float>(map_.nodes[index_ + 1].legMm);
    slowM = slowM < legM ? slowM : legM;
    slowDepartUntilM_ += slowM;
  }
  track(departSpeed(stopPointM_), out);
  enter(NavState::Depart, nowMs);
}

float Navigator::departSpeed(float odometryM) const {
  return odometryM < slowDepartUntilM_ ? config_.passSpeedMps : config_.cruiseSpeedMps;
}

bool Navigator::acceptCommand(const RelayCommand& command, NavigatorOutputs& out) {
  const MissionNode& n = node();
  if (command.rna != n.rna || !isCompatible(n.type, command.kind) ||
      command.turnAzimuthDeg < -180 || command.turnAzimuthDeg > 180 ||
      (command.turnSpeedMmps != 0 &&
       (command.turnSpeedMmps < kMinTurnSpeedMmps || command.turnSpeedMmps > kMaxTurnSpeedMmps))) {
    return false;
  }
  const uint8_t turnDeg = configurationTurnDeg(command.kind);
  if (turnDeg == 0) {
    return true;  // straight on through the run
  }
  geometry_.pipeDiameterM = 0.001f * static_cast<float>(n.pipeDiameterMm);
  geometry_.turnRadiusDiameters = 0.125f * static_cast<float>(n.turnRadiusEighthD);
  command_.phase = MotionPhase::Turn;
  command_.speedMps = 0.001f * static_cast<float>(command.turnSpeedMmps);
  command_.turnAngleRad = static_cast<float>(turnDeg) * kRadPerDeg;
  command_.turnAzimuthRad = static_cast<float>(command.turnAzimuthDeg) * kRadPerDeg;
  out.commandIsNew = true;
  return true;
}

NavigatorOutputs Navigator::step(const NavigatorInputs& in, uint32_t nowMs) {
  NavigatorOutputs out;
  out.command = command_;  // the phase in force before this step (track() compares)
  out.commandIsNew = false;
  out.startSampling = false;
  out.sendRecords = false;
  out.sendDoneTransmission = false;
  out.beaconPosition = false;
  out.event = NavEvent::None;
  out.eventValue = 0.0f;
  lastOdometryM_ = in.odometryM;

  if (isMovingState(state_) && in.controllerFault != ControlFault::None) {
    fail(NavFailure::ControllerFault, nowMs, out);
  }
  if (isLegState(state_) && in.rangeValid) {
    estimator_.addRange(in.odometryM, in.rangeM);
  }
  if (state_ != NavState::Idle && state_ != NavState::Done && state_ != NavState::Failed) {
    handleAdverts(in, nowMs, out);
  }
  if (isLegState(state_)) {
    estimator_.update(in.odometryM);
    const MissionNode& n = node();
    if (!heard_ && in.odometryM > estimator_.predictedM() + missingMarginM()) {
      if (isStraightThrough(n.type) && index_ + 1 < map_.count) {
        // A straight-through node down: no turn is missed; its stop point is taken as dead
        // reckoning has it and the mission goes on without its samples.
        counters_.nodesSkipped = static_cast<uint8_t>(counters_.nodesSkipped + 1);
        const float originM = estimator_.predictedM();
        ++index_;
        stopWasFixed_ = false;
        beginLeg(originM, nowMs);
        note(out, NavEvent::NodeSkipped, static_cast<float>(n.rna));
      } else {
        fail(NavFailure::NodeMissing, nowMs, out);
      }
    }
  }

  switch (state_) {
    case NavState::Idle:
      command_ = {MotionPhase::Idle, 0.0f, 0.0f, 0.0f};
      break;
    case NavState::Cruise:
      if (!config_.naiveStop && in.odometryM >= estimator_.targetM() - config_.approachDistanceM -
                                                    config_.approachFraction * 0.001f *
                                                        static_cast<float>(node().legMm)) {
        enter(NavState::Approach, nowMs);
      }
      track(state_ == NavState::Cruise ? config_.cruiseSpeedMps : config_.approachSpeedMps, out);
      break;
    case NavState::Approach:
      if (config_.naiveStop) {
        track(config_.approachSpeedMps, out);
      } else if (isPassable(node().type) && !estimator_.isPeakDone()) {
        track(config_.passSpeedMps, out);
        if (in.odometryM >= estimator_.targetM()) {
          enter(NavState::PassUnder, nowMs);
        }
      } else {
        // Dead reckoning's stop point is not enough while the node is unheard (no radio: no
        // command) or a mapped wall is not yet in range: odometry is short. Creep on until
        // both are there; the missing margin bounds the search (beyond it an unheard node is
        // missing; an unseen wall is given up and dead reckoning's point taken).
        const MissionNode& n = node();
        const bool needsWall = config_.rangefinderFitted && n.sightAtStopMm != 0 &&
                               estimator_.fix() == StopFix::Odometry && !searchGivenUp_;
        const bool needsMore = needsWall || !heard_;
        if (searching_ && needsMore) {
          track(config_.approachSpeedMps, out);
          // A wall nearer than the rangefinder's floor is right ahead (at the end: the cap):
          // creeping on would be into it, so the search ends there too.
          if (in.odometryM > estimator_.predictedM() + missingMarginM() ||
              (needsWall && in.rangeTooClose)) {
            searching_ = false;
            searchGivenUp_ = true;
          }
        } else if (moveToTarget(in, out)) {
          if (needsMore) {
            searching_ = true;
            track(config_.approachSpeedMps, out);
          } else {
            enter(NavState::Settle, nowMs);
          }
        }
      }
      break;
    case NavState::PassUnder:
      track(config_.passSpeedMps, out);
      if (estimator_.isPeakDone()) {
        enter(NavState::Position, nowMs);
      }
      break;
    case NavState::Position:
      if (moveToTarget(in, out) || nowMs - stateSinceMs_ >= config_.positionTimeoutMs) {
        hold(out);  // reached, or not within the bound: Settle judges the rest position
        enter(NavState::Settle, nowMs);
      }
      break;
    case NavState::Settle:
      hold(out);
      if ((in.isStill && in.controllerPhase == MotionPhase::HoldStill) ||
          nowMs - stateSinceMs_ >= config_.settleTimeoutMs) {
        arrive(in, nowMs, out);
      }
      break;
    case NavState::Sample:
      hold(out);
      if (in.samplesReady) {
        out.sendRecords = true;
        note(out, NavEvent::UploadStarted);
        enter(NavState::Upload, nowMs);
      }
      break;
    case NavState::Upload:
      hold(out);
      if (in.uploadFinished || nowMs - stateSinceMs_ >= config_.uploadTimeoutMs) {
        if (in.recordsUndeliverable != 0 || !in.uploadFinished) {
          counters_.recordsUndeliverable =
              static_cast<uint8_t>(counters_.recordsUndeliverable + in.recordsUndeliverable);
          note(out, NavEvent::UploadIncomplete, static_cast<float>(in.recordsUndeliverable));
        } else {
          note(out, NavEvent::DoneSent);
        }
        out.sendDoneTransmission = true;
        // The last node (the end, or the last one mapped): nothing to turn into; its DT tells
        // the relay the data is in.
        enter(index_ + 1 >= map_.count ? NavState::Done : NavState::AwaitCommand, nowMs);
      }
      break;
    case NavState::AwaitCommand:
      hold(out);
      holdOdometryM_ = in.odometryM;
      if (in.commandRefused) {
        counters_.commandsRefused = static_cast<uint8_t>(counters_.commandsRefused + 1);
        note(out, NavEvent::CommandRefused);
      }
      if (in.commandReceived) {
        if (acceptCommand(in.command, out)) {
          note(out, NavEvent::CommandAccepted);
          reanchorAfterHold();
          if (command_.phase == MotionPhase::Turn) {
            enter(NavState::Turn, nowMs);
            note(out, NavEvent::TurnStarted);
          } else {
            afterNode(false, nowMs, out);
          }
          break;
        }
        counters_.commandsRefused = static_cast<uint8_t>(counters_.commandsRefused + 1);
        note(out, NavEvent::CommandRefused);
      }
      if (nowMs - stateSinceMs_ >= config_.commandTimeoutMs) {
        counters_.commandTimeouts = static_cast<uint8_t>(counters_.commandTimeouts + 1);
        if (commandRetries_ < config_.maxCommandRetries) {
          ++commandRetries_;
          out.sendDoneTransmission = true;
          note(out, NavEvent::CommandTimeout);
          enter(NavState::AwaitCommand, nowMs);
        } else if (isStraightThrough(node().type)) {
          note(out, NavEvent::CommandLost);
          reanchorAfterHold();
          afterNode(false, nowMs, out);  // straight on: no turn can be wrong
        } else {
          fail(NavFailure::CommandLost, nowMs, out);
        }
      }
      break;
    case NavState::Turn:
      if (in.turnComplete) {
        counters_.turnsCompleted = static_cast<uint8_t>(counters_.turnsCompleted + 1);
        note(out, NavEvent::TurnComplete);
        afterNode(true, nowMs, out);
      }
      break;
    case NavState::Depart:
      track(departSpeed(in.odometryM), out);
      {
        // A short next leg must not be overrun before it starts: half of it at most.
        float departM = 0.0005f * static_cast<float>(map_.nodes[index_ + 1].legMm);
        if (departM > config_.departDistanceM) {
          departM = config_.departDistanceM;
        }
        if ((nowMs - lastHeardMs_ >= config_.departQuietMs ||
             in.odometryM - stopPointM_ >= departM) &&
            in.odometryM >= slowDepartUntilM_) {
          ++index_;
          beginLeg(stopPointM_, nowMs);
          note(out, NavEvent::LegStarted, static_cast<float>(node().rna));
        }
      }
      break;
    case NavState::Done:
      hold(out);
      if (!doneReported_ && nowMs != stateSinceMs_) {
        doneReported_ = true;  // the step after the upload's event
        note(out, NavEvent::MissionComplete);
      }
      break;
    case NavState::Failed:
      if (command_.phase == MotionPhase::Idle && nowMs != stateSinceMs_) {
        hold(out);  // the step after the Idle one: stabilised at rest
      }
      if (nowMs - lastBeaconMs_ >= config_.beaconPeriodMs) {
        lastBeaconMs_ = nowMs;
        out.beaconPosition = true;
        note(out, NavEvent::Beacon);
      }
      break;
  }
  out.command = command_;
  out.geometry = geometry_;
  out.state = state_;
  out.rna = index_ < map_.count ? node().rna : 0;
  out.lastRna = lastRna_;
  out.sinceLastNodeM = in.odometryM - stopPointM_;
  return out;
}

kernel::FlashString navStateName(NavState state) {
  switch (state) {
    case NavState::Idle:
      return PN_FLASH_STRING("idle");
    case NavState::Cruise:
      return PN_FLASH_STRING("cruise");
    case NavState::Approach:
      return PN_FLASH_STRING("approach");
    case NavState::PassUnder:
      return PN_FLASH_STRING("passUnder");
    case NavState::Position:
      return PN_FLASH_STRING("position");
    case NavState::Settle:
      return PN_FLASH_STRING("settle");
    case NavState::Sample:
      return PN_FLASH_STRING("sample");
    case NavState::Upload:
      return PN_FLASH_STRING("upload");
    case NavState::AwaitCommand:
      return PN_FLASH_STRING("awaitCommand");
    case NavState::Turn:
      return PN_FLASH_STRING("turn");
    case NavState::Depart:
      return PN_FLASH_STRING("depart");
    case NavState::Done:
      return PN_FLASH_STRING("done");
    case NavState::Failed:
      return PN_FLASH_STRING("failed");
  }
  return PN_FLASH_STRING("?");
}

kernel::FlashString navEventName(NavEvent event) {
  switch (event) {
    case NavEvent::None:
      return PN_FLASH_STRING("none");
    case NavEvent::RnaHeard:
      return PN_FLASH_STRING("rna_heard");
    case NavEvent::UnknownRna:
      return PN_FLASH_STRING("unknown_rna");
    case NavEvent::RnaOutOfOrder:
      return PN_FLASH_STRING("rna_out_of_order");
    case NavEvent::NodeSkipped:
      return PN_FLASH_STRING("node_skipped");
    case NavEvent::NodeMissing:
      return PN_FLASH_STRING("node_missing");
    case NavEvent::Stopped:
      return PN_FLASH_STRING("stopped");
    case NavEvent::UploadStarted:
      return PN_FLASH_STRING("upload_started");
    case NavEvent::UploadIncomplete:
      return PN_FLASH_STRING("upload_incomplete");
    case NavEvent::DoneSent:
      return PN_FLASH_STRING("done_sent");
    case NavEvent::CommandAccepted:
      return PN_FLASH_STRING("command_accepted");
    case NavEvent::CommandRefused:
      return PN_FLASH_STRING("command_refused");
    case NavEvent::CommandTimeout:
      return PN_FLASH_STRING("command_timeout");
    case NavEvent::CommandLost:
      return PN_FLASH_STRING("command_lost");
    case NavEvent::TurnStarted:
      return PN_FLASH_STRING("turn_started");
    case NavEvent::TurnComplete:
      return PN_FLASH_STRING("turn_complete");
    case NavEvent::LegStarted:
      return PN_FLASH_STRING("leg_started");
    case NavEvent::MissionComplete:
      return PN_FLASH_STRING("mission_complete");
    case NavEvent::ControllerFault:
      return PN_FLASH_STRING("controller_fault");
    case NavEvent::Beacon:
      return PN_FLASH_STRING("beacon");
  }
  return PN_FLASH_STRING("?");
}

}  // namespace robot
