// tests/unit/apps/robot/navigator_test.cpp — the navigator's state machine in a small scripted
// world (exact odometry, a deterministic RSS bump beneath each node, the wall of a bend, a relay
// that answers Done-Transmission): every transition of the five-part procedure and every fault
// reaction (unknown RNA, stale RNA, RNA out of order, a node that never appears, a lost or
// refused command, a controller fault, an incomplete upload, a stop not reached) with its output.
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/navigator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace {

using robot::ConfigurationType;
using robot::MotionPhase;
using robot::NavEvent;
using robot::NavFailure;
using robot::NavigatorInputs;
using robot::NavigatorOutputs;
using robot::NavState;

constexpr uint32_t kPeriodMs = 50;

robot::MissionMap bendTeeEnd() {
  robot::MissionMap map{};
  map.count = 3;
  map.nodes[0] = {1, ConfigurationType::Bend90, 5000, 419, 410, 356, 12};
  map.nodes[1] = {2, ConfigurationType::TeeRun, 4000, 0, 0, 356, 0};
  map.nodes[2] = {3, ConfigurationType::End, 3000, 400, 340, 356, 0};
  return map;
}

robot::MissionMap teeBendEnd() {
  robot::MissionMap map{};
  map.count = 3;
  map.nodes[0] = {1, ConfigurationType::TeeRun, 5000, 0, 0, 356, 0};
  map.nodes[1] = {2, ConfigurationType::Bend90, 4000, 419, 410, 356, 12};
  map.nodes[2] = {3, ConfigurationType::End, 3000, 400, 340, 356, 0};
  return map;
}

// A scripted world around the navigator: odometry is the truth; node k's stop point is the sum
// of the legs, its antenna peakOffset beyond; it is heard within 1 m.
struct World {
  explicit World(const robot::MissionMap& m, robot::NavigatorConfig config = defaultConfig())
      : nav(config), map(m) {
    nav.setMap(map);
    double atM = 0.0;
    for (uint8_t i = 0; i < map.count; ++i) {
      atM += 0.001 * map.nodes[i].legMm;
      stopM[i] = atM;
      advertising[i] = true;
    }
  }
  static robot::NavigatorConfig defaultConfig() {
    robot::NavigatorConfig c;
    c.rangefinderFitted = true;
    return c;
  }

  robot::Navigator nav;
  robot::MissionMap map;
  double stopM[robot::kMaxMissionNodes] = {};
  bool advertising[robot::kMaxMissionNodes] = {};
  uint32_t nowMs = 0;
  double odometryM = 0.0;
  double speedMps = 0.0;
  bool obeyMotion = true;
  bool relayAnswers = true;
  bool sessionDelivers = true;
  robot::RelayCommand answer = {0, ConfigurationType::End, 90, 150};  // rna, kind: the node's
  bool answerSet = false;
  int stillSteps = 0;
  int turnSteps = 0;
  bool samplesDue = false;
  bool uploadDue = false;
  bool commandDue = false;
  NavigatorOutputs last{};
  int events[32] = {};

  void start() {
    nav.start(static_cast<float>(odometryM), nowMs);
    last.command = {MotionPhase::Idle, 0.0f, 0.0f, 0.0f};
  }

  NavigatorOutputs step(const std::function<void(NavigatorInputs&)>& tweak = nullptr) {
    NavigatorInputs in{};
    const robot::MotionCommand& c = last.command;
    // The controller's set-point ramp (0.2 m/s^2) and the body following it.
    double targetMps = 0.0;
    if (c.phase == MotionPhase::TrackSpeed) {
      targetMps = c.speedMps;
    } else if (c.phase == MotionPhase::Turn) {
      targetMps = 0.15;
      ++turnSteps;
    }
    const double stepMps = 0.2 * kPeriodMs * 1e-3;
    speedMps += std::max(-stepMps, std::min(stepMps, targetMps - speedMps));
    if (c.phase == MotionPhase::Idle || !obeyMotion) {
      speedMps = 0.0;
    }
    odometryM += speedMps * kPeriodMs * 1e-3;
    stillSteps = c.phase == MotionPhase::HoldStill && speedMps == 0.0 ? stillSteps + 1 : 0;
    in.odometryM = static_cast<float>(odometryM);
    in.controllerPhase = c.phase;
    in.isStill = stillSteps >= 2;
    in.turnComplete = c.phase == MotionPhase::Turn && turnSteps >= 20;
    in.controllerFault = robot::ControlFault::None;
    for (uint8_t i = 0; i < map.count && in.advertCount < NavigatorInputs::kMaxAdverts; ++i) {
      const double antennaM = stopM[i] + 0.001 * map.nodes[i].peakOffsetMm;
      const double h = odometryM - antennaM;
      if (advertising[i] && std::abs(h) < 1.0) {
        in.adverts[in.advertCount++] = {map.nodes[i].rna,
                                        static_cast<int16_t>(std::lround(-76.0 - 5.0 * h * h))};
      }
      if (map.nodes[i].sightAtStopMm != 0 && i == nav.nodeIndex()) {
        const double rangeM = stopM[i] - odometryM + 0.001 * map.nodes[i].sightAtStopMm;
        if (rangeM > 0.0 && rangeM <= 2.0) {
          in.rangeValid = true;
          in.rangeM = static_cast<float>(rangeM);
        }
      }
    }
    in.samplesReady = samplesDue;
    in.uploadFinished = uploadDue && sessionDelivers;
    if (commandDue && relayAnswers) {
      commandDue = false;
      in.commandReceived = true;
      in.command = answer;
      if (!answerSet) {
        const robot::MissionNode& n = map.nodes[nav.nodeIndex()];
        in.command.rna = n.rna;
        in.command.kind = n.type;
      }
    }
    if (tweak) {
      tweak(in);
    }
    nowMs += kPeriodMs;
    last = nav.step(in, nowMs);
    ++events[static_cast<int>(last.event)];
    if (last.startSampling) {
      samplesDue = true;
    }
    if (last.sendRecords) {
      samplesDue = false;
      uploadDue = true;
    }
    if (last.sendDoneTransmission) {
      uploadDue = false;
      commandDue = true;
    }
    if (last.command.phase != MotionPhase::Turn) {
      turnSteps = 0;
    }
    return last;
  }

  // Steps until `done` (true) or `limit` steps (false).
  bool runUntil(const std::function<bool(const NavigatorOutputs&)>& done, int limit = 20000) {
    for (int i = 0; i < limit; ++i) {
      if (done(step())) {
        return true;
      }
    }
    return false;
  }
  bool runUntilState(NavState s, int limit = 20000) {
    return runUntil([s](const NavigatorOutputs& o) { return o.state == s; }, limit);
  }
  int count(NavEvent e) const { return events[static_cast<int>(e)]; }
};

TEST(NavigatorTest, StartsCruisingTowardsTheFirstNode) {
  World w(bendTeeEnd());
  EXPECT_EQ(w.nav.state(), NavState::Idle);
  w.start();
  const NavigatorOutputs o = w.step();
  EXPECT_EQ(o.state, NavState::Cruise);
  EXPECT_EQ(o.command.phase, MotionPhase::TrackSpeed);
  EXPECT_FLOAT_EQ(o.command.speedMps, 0.5f);
  EXPECT_TRUE(o.commandIsNew);
  EXPECT_EQ(o.rna, 1);
  EXPECT_FALSE(w.step().commandIsNew);  // the set-point stays: nothing new
}

TEST(NavigatorTest, AnEmptyMapNeverStarts) {
  robot::MissionMap empty{};
  World w(empty);
  w.start();
  EXPECT_EQ(w.step().state, NavState::Idle);
  EXPECT_EQ(w.last.command.phase, MotionPhase::Idle);
}

TEST(NavigatorTest, TheWholeProcedureAtABendThenATeeRunThenTheEnd) {
  World w(bendTeeEnd());
  w.start();
  // Part 1 -> 2: slows for the approach, identifies node 1 from its RNA.
  ASSERT_TRUE(w.runUntilState(NavState::Approach));
  ASSERT_TRUE(w.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::RnaHeard; }));
  EXPECT_EQ(w.last.eventValue, 1.0f);
  // Stop stabilised at the inlet, fixed by the wall ahead.
  ASSERT_TRUE(w.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::Stopped; }));
  EXPECT_EQ(w.last.command.phase, MotionPhase::HoldStill);
  EXPECT_EQ(w.nav.estimator().fix(), robot::StopFix::Rangefinder);
  EXPECT_NEAR(w.odometryM, 5.0, 0.02);
  EXPECT_LT(std::abs(w.last.eventValue), 0.02f);
  // Part 3: sampling, then the records, then Done-Transmission.
  EXPECT_TRUE(w.last.startSampling);
  EXPECT_EQ(w.last.state, NavState::Sample);
  EXPECT_TRUE(w.step().sendRecords);
  EXPECT_EQ(w.last.state, NavState::Upload);
  EXPECT_EQ(w.last.rna, 1);
  EXPECT_TRUE(w.step().sendDoneTransmission);
  EXPECT_EQ(w.last.state, NavState::AwaitCommand);
  EXPECT_EQ(w.last.event, NavEvent::DoneSent);
  // Part 4 -> 5: the command, the turn with the fitting's geometry.
  w.step();
  EXPECT_EQ(w.last.state, NavState::Turn);
  EXPECT_EQ(w.last.command.phase, MotionPhase::Turn);
  EXPECT_TRUE(w.last.commandIsNew);
  EXPECT_NEAR(w.last.command.turnAngleRad, 1.5708f, 1e-4f);
  EXPECT_NEAR(w.last.command.turnAzimuthRad, 1.5708f, 1e-4f);
  EXPECT_FLOAT_EQ(w.last.command.speedMps, 0.15f);
  EXPECT_FLOAT_EQ(w.last.geometry.pipeDiameterM, 0.356f);
  EXPECT_FLOAT_EQ(w.last.geometry.turnRadiusDiameters, 1.5f);
  ASSERT_TRUE(w.runUntilState(NavState::Depart));
  EXPECT_EQ(w.last.event, NavEvent::TurnComplete);
  EXPECT_EQ(w.last.command.phase, MotionPhase::TrackSpeed);
  // The node leaves service (falls silent): the next leg.
  w.advertising[0] = false;
  ASSERT_TRUE(
      w.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::LegStarted; }));
  EXPECT_EQ(w.last.rna, 2);
  EXPECT_EQ(w.last.lastRna, 1);
  // A tee's run: beneath the node by its RSS peak, and straight on without a turn.
  ASSERT_TRUE(w.runUntilState(NavState::PassUnder));
  ASSERT_TRUE(w.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::Stopped; }));
  EXPECT_EQ(w.nav.estimator().fix(), robot::StopFix::RssPeak);
  EXPECT_NEAR(w.odometryM, 9.0, 0.03);
  ASSERT_TRUE(w.runUntilState(NavState::Depart));
  EXPECT_EQ(w.count(NavEvent::TurnStarted), 1);
  // The end: stop short of the cap, mission complete.
  w.advertising[1] = false;
  ASSERT_TRUE(w.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::Stopped; }));
  EXPECT_NEAR(w.odometryM, 12.0, 0.02);
  EXPECT_TRUE(w.last.startSampling);  // the end's node is sampled too
  EXPECT_TRUE(w.step().sendRecords);
  EXPECT_TRUE(w.step().sendDoneTransmission);
  EXPECT_EQ(w.last.state, NavState::Done);  // no command to wait for
  EXPECT_EQ(w.step().event, NavEvent::MissionComplete);
  EXPECT_EQ(w.step().event, NavEvent::None);
  EXPECT_EQ(w.last.command.phase, MotionPhase::HoldStill);
  EXPECT_EQ(w.nav.counters().nodesVisited, 3);
  EXPECT_EQ(w.nav.counters().turnsCompleted, 1);
}

TEST(NavigatorTest, AShortNextLegStartsBeforeItIsOverrun) {
  robot::MissionMap map = bendTeeEnd();
  map.nodes[1].legMm = 1000;  // the tee 1 m after the bend's stop point
  World w(map);
  w.start();
  ASSERT_TRUE(w.runUntilState(NavState::Depart));
  ASSERT_TRUE(
      w.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::LegStarted; }));
  EXPECT_LE(w.last.sinceLastNodeM, 0.5f + 0.03f);  // half the leg, not the 2 m
  ASSERT_TRUE(w.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::Stopped; }));
  EXPECT_NEAR(w.odometryM, 6.0, 0.03);
}

TEST(NavigatorTest, UnknownRnaIsIgnoredAndCounted) {
  World w(bendTeeEnd());
  w.start();
  w.step();
  w.step([](NavigatorInputs& in) { in.adverts[in.advertCount++] = {99, -70}; });
  EXPECT_EQ(w.last.event, NavEvent::UnknownRna);
  EXPECT_EQ(w.last.eventValue, 99.0f);
  EXPECT_EQ(w.last.state, NavState::Cruise);
  w.step([](NavigatorInputs& in) { in.adverts[in.advertCount++] = {99, -70}; });
  EXPECT_EQ(w.last.event, NavEvent::None);  // reported once, counted each time
  EXPECT_EQ(w.nav.counters().unknownRnas, 2);
  EXPECT_EQ(w.last.state, NavState::Cruise);
}

TEST(NavigatorTest, AnRnaAheadPastATurnFailsSafe) {
  World w(bendTeeEnd());
  w.start();
  w.step();
  w.step([](NavigatorInputs& in) { in.adverts[in.advertCount++] = {2, -70}; });
  EXPECT_EQ(w.last.state, NavState::Failed);
  EXPECT_EQ(w.nav.failure(), NavFailure::OutOfOrder);
  EXPECT_EQ(w.last.event, NavEvent::RnaOutOfOrder);
  EXPECT_TRUE(w.last.beaconPosition);
  EXPECT_EQ(w.last.command.phase, MotionPhase::Idle);  // clears a latched controller fault
  EXPECT_TRUE(w.last.commandIsNew);
  w.step();
  EXPECT_EQ(w.last.command.phase, MotionPhase::HoldStill);  // then stabilised at rest
  EXPECT_TRUE(w.last.commandIsNew);
  // A beacon every beaconPeriodMs, nothing else.
  int beacons = 0;
  for (int i = 0; i < 400; ++i) {  // 20 s
    beacons += w.step().beaconPosition ? 1 : 0;
    EXPECT_EQ(w.last.command.phase, MotionPhase::HoldStill);
  }
  EXPECT_EQ(beacons, 2);
  EXPECT_EQ(w.last.lastRna, 0);
  EXPECT_NEAR(w.last.sinceLastNodeM, w.odometryM, 1e-6);
}

TEST(NavigatorTest, AnRnaAheadPastAStraightNodeSkipsIt) {
  World w(teeBendEnd());
  w.start();
  w.step();
  w.step([](NavigatorInputs& in) { in.adverts[in.advertCount++] = {2, -70}; });
  EXPECT_EQ(w.last.event, NavEvent::RnaHeard);  // the skip, then node 2 heard
  EXPECT_EQ(w.nav.nodeIndex(), 1);
  EXPECT_EQ(w.nav.counters().nodesSkipped, 1);
  EXPECT_EQ(w.last.state, NavState::Approach);
  EXPECT_EQ(w.last.rna, 2);
  // Dead reckoning for node 2 now runs from node 1's mapped stop point.
  EXPECT_FLOAT_EQ(w.nav.estimator().predictedM(), 9.0f);
}

TEST(NavigatorTest, AnRnaAheadDoesNotSkipAStraightNodeAlreadyHeard) {
  // Passing beneath the tee (node 1), one packet of the bend's (node 2) heard through the pipe:
  // node 1 is not missing, so it is not skipped.
  World w(teeBendEnd());
  w.start();
  w.step();
  w.step([](NavigatorInputs& in) { in.adverts[in.advertCount++] = {1, -75}; });
  ASSERT_EQ(w.last.event, NavEvent::RnaHeard);
  w.step([](NavigatorInputs& in) { in.adverts[in.advertCount++] = {2, -95}; });
  EXPECT_EQ(w.nav.nodeIndex(), 0);
  EXPECT_EQ(w.nav.counters().nodesSkipped, 0);
  EXPECT_NE(w.last.event, NavEvent::NodeSkipped);
}

TEST(NavigatorTest, AStaleRnaBehindIsIgnored) {
  World w(bendTeeEnd());
  w.start();
  ASSERT_TRUE(
      w.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::LegStarted; }));
  w.step([](NavigatorInputs& in) { in.adverts[in.advertCount++] = {1, -70}; });
  EXPECT_EQ(w.nav.counters().staleRnas, 1);
  EXPECT_TRUE(w.last.state == NavState::Cruise || w.last.state == NavState::Approach);
  EXPECT_EQ(w.last.event, NavEvent::None);
  EXPECT_EQ(w.nav.nodeIndex(), 1);
}

TEST(NavigatorTest, ATurningNodeThatNeverAppearsStopsAndBeacons) {
  robot::NavigatorConfig c = World::defaultConfig();
  c.rangefinderFitted = false;  // no wall either: only the radio could find it
  World blind(bendTeeEnd(), c);
  blind.advertising[0] = false;
  blind.start();
  ASSERT_TRUE(blind.runUntilState(NavState::Failed));
  EXPECT_EQ(blind.nav.failure(), NavFailure::NodeMissing);
  EXPECT_EQ(blind.last.event, NavEvent::NodeMissing);
  EXPECT_TRUE(blind.last.beaconPosition);
  // Failed past predicted (5 m) + 1 m + 5 % of 5 m + the 0.419 m peak offset.
  EXPECT_GT(blind.odometryM, 5.0 + 1.0 + 0.25 + 0.419);
  EXPECT_LT(blind.odometryM, 5.0 + 1.0 + 0.25 + 0.419 + 0.05);
}

TEST(NavigatorTest, AWallNearerThanTheRangefindersFloorEndsTheSearchForIt) {
  // The end cap: dead reckoning's stop at 3 m, the cap 0.34 m beyond the sensor there. The
  // rangefinder sees no target (an absorbing cap) until it is within its 0.3 m floor, where it
  // reports "too close" and no distance: the search must end there, not creep on into the cap.
  robot::MissionMap end{};
  end.count = 1;
  end.nodes[0] = {1, ConfigurationType::End, 3000, 400, 340, 356, 0};
  World w(end);
  w.start();
  double furthestM = 0.0;
  const auto blindUntilTheFloor = [&w](NavigatorInputs& in) {
    const double sensorToCapM = 3.0 + 0.34 - w.odometryM;
    in.rangeValid = false;
    in.rangeTooClose = sensorToCapM < 0.3;
  };
  bool stopped = false;
  for (int i = 0; i < 20000 && !stopped; ++i) {
    stopped = w.step(blindUntilTheFloor).event == NavEvent::Stopped;
    furthestM = std::max(furthestM, w.odometryM);
  }
  ASSERT_TRUE(stopped);
  EXPECT_GT(furthestM, 3.04);  // it did search past dead reckoning, up to the floor
  EXPECT_LT(furthestM, 3.0 + 0.34 - 0.3 + 0.04);  // and no further than its stopping run
  EXPECT_NEAR(w.odometryM, 3.0, 0.02);            // back at dead reckoning's stop point
  EXPECT_EQ(w.nav.estimator().fix(), robot::StopFix::Odometry);
}

TEST(NavigatorTest, ARangefinderThatTurnsUnfittedMidSearchEndsTheSearch) {
  // The app takes a broken sensor output as no rangefinder: once it says so, the robot stops
  // creeping on for the cap and takes dead reckoning's stop point.
  robot::MissionMap end{};
  end.count = 1;
  end.nodes[0] = {1, ConfigurationType::End, 3000, 400, 340, 356, 0};
  World w(end);
  w.start();
  const auto broken = [](NavigatorInputs& in) { in.rangeValid = false; };
  for (int i = 0; i < 20000 && w.odometryM <= 3.05; ++i) {
    w.step(broken);  // searching on past dead reckoning
  }
  ASSERT_GT(w.odometryM, 3.05);
  ASSERT_EQ(w.last.state, NavState::Approach);
  w.nav.setRangefinderFitted(false);
  double furthestM = w.odometryM;
  bool stopped = false;
  for (int i = 0; i < 20000 && !stopped; ++i) {
    stopped = w.step(broken).event == NavEvent::Stopped;
    furthestM = std::max(furthestM, w.odometryM);
  }
  ASSERT_TRUE(stopped);
  EXPECT_LT(furthestM, 3.05 + 0.04);
  EXPECT_NEAR(w.odometryM, 3.0, 0.02);
}

TEST(NavigatorTest, AStraightNodeThatNeverAppearsIsSkipped) {
  World w(teeBendEnd());
  w.advertising[0] = false;
  w.start();
  ASSERT_TRUE(
      w.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::NodeSkipped; }));
  EXPECT_EQ(w.nav.nodeIndex(), 1);
  EXPECT_EQ(w.last.rna, 2);
  EXPECT_NE(w.last.state, NavState::Failed);
  ASSERT_TRUE(w.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::Stopped; }));
  EXPECT_NEAR(w.odometryM, 9.0, 0.02);  // node 2 found by its wall
}

TEST(NavigatorTest, ALostCommandIsAskedForAgainThenFailsSafeAtATurn) {
  World w(bendTeeEnd());
  w.relayAnswers = false;
  w.start();
  ASSERT_TRUE(w.runUntilState(NavState::AwaitCommand));
  int doneTransmissions = 1;
  ASSERT_TRUE(w.runUntil([&](const NavigatorOutputs& o) {
    doneTransmissions += o.sendDoneTransmission ? 1 : 0;
    return o.state != NavState::AwaitCommand;
  }));
  EXPECT_EQ(doneTransmissions, 6);  // the first and five retries
  EXPECT_EQ(w.count(NavEvent::CommandTimeout), 5);
  EXPECT_EQ(w.last.state, NavState::Failed);
  EXPECT_EQ(w.nav.failure(), NavFailure::CommandLost);
  EXPECT_EQ(w.last.event, NavEvent::CommandLost);
  EXPECT_TRUE(w.last.beaconPosition);
  EXPECT_EQ(w.nav.counters().commandTimeouts, 6);
}

TEST(NavigatorTest, ALostCommandAtAStraightNodeGoesOnStraight) {
  World w(teeBendEnd());
  w.relayAnswers = false;
  w.start();
  ASSERT_TRUE(w.runUntilState(NavState::AwaitCommand));
  ASSERT_TRUE(
      w.runUntil([](const NavigatorOutputs& o) { return o.state != NavState::AwaitCommand; }));
  EXPECT_EQ(w.last.state, NavState::Depart);
  EXPECT_EQ(w.last.event, NavEvent::CommandLost);
  EXPECT_EQ(w.last.command.phase, MotionPhase::TrackSpeed);
}

TEST(NavigatorTest, RefusedCommandsAreCountedAndTheRightOneIsTaken) {
  World w(bendTeeEnd());
  w.relayAnswers = false;
  w.start();
  ASSERT_TRUE(w.runUntilState(NavState::AwaitCommand));
  const robot::RelayCommand bad[] = {
      {2, ConfigurationType::Bend90, 90, 150},   // another node's
      {1, ConfigurationType::Bend45, 90, 150},   // not this fitting
      {1, ConfigurationType::Bend90, 200, 150},  // azimuth out of range
      {1, ConfigurationType::Bend90, 90, 400},   // turn speed out of range
      {1, ConfigurationType::Bend90, 90, 20},
  };
  for (const robot::RelayCommand& c : bad) {
    w.step([&](NavigatorInputs& in) {
      in.commandReceived = true;
      in.command = c;
    });
    EXPECT_EQ(w.last.event, NavEvent::CommandRefused);
    EXPECT_EQ(w.last.state, NavState::AwaitCommand);
    EXPECT_EQ(w.last.command.phase, MotionPhase::HoldStill);
  }
  w.step([](NavigatorInputs& in) { in.commandRefused = true; });  // the session's (MAC, replay)
  EXPECT_EQ(w.last.event, NavEvent::CommandRefused);
  EXPECT_EQ(w.nav.counters().commandsRefused, 6);
  w.step([](NavigatorInputs& in) {
    in.commandReceived = true;
    in.command = {1, ConfigurationType::Bend90, -90, 0};
  });
  EXPECT_EQ(w.last.state, NavState::Turn);
  EXPECT_NEAR(w.last.command.turnAzimuthRad, -1.5708f, 1e-4f);
  EXPECT_FLOAT_EQ(w.last.command.speedMps, 0.0f);  // the controller's default turn speed
}

TEST(NavigatorTest, ABranchNodeMayBeToldToGoStraightOn) {
  robot::MissionMap map = bendTeeEnd();
  map.nodes[1] = {2, ConfigurationType::TeeBranch, 4000, 178, 0, 356, 6};
  World w(map);
  w.start();
  ASSERT_TRUE(
      w.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::LegStarted; }));
  w.advertising[0] = false;
  w.answerSet = true;
  w.answer = {2, ConfigurationType::TeeRun, 0, 0};
  ASSERT_TRUE(
      w.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::CommandAccepted; }));
  EXPECT_EQ(w.last.state, NavState::Depart);
  EXPECT_NEAR(w.odometryM, 9.0, 0.03);  // stopped at the tee's inlet, its peak D/2 beyond
  // The reverse is refused: a branch turn from a run node's stop (beneath, D/2 late).
  robot::MissionMap runMap = bendTeeEnd();
  World r(runMap);
  r.start();
  ASSERT_TRUE(
      r.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::LegStarted; }));
  r.advertising[0] = false;
  r.answerSet = true;
  r.answer = {2, ConfigurationType::TeeBranch, 90, 0};
  ASSERT_TRUE(
      r.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::CommandRefused; }));
}

TEST(NavigatorTest, AControllerFaultInTheTurnFailsSafe) {
  World w(bendTeeEnd());
  w.start();
  ASSERT_TRUE(w.runUntilState(NavState::Turn));
  w.step([](NavigatorInputs& in) { in.controllerFault = robot::ControlFault::TurnTimeout; });
  EXPECT_EQ(w.last.state, NavState::Failed);
  EXPECT_EQ(w.nav.failure(), NavFailure::ControllerFault);
  EXPECT_EQ(w.last.event, NavEvent::ControllerFault);
  EXPECT_EQ(w.last.command.phase, MotionPhase::Idle);
  w.step();
  EXPECT_EQ(w.last.command.phase, MotionPhase::HoldStill);
  EXPECT_EQ(w.last.lastRna, 1);
}

TEST(NavigatorTest, AnIncompleteUploadIsReportedAndTheMissionGoesOn) {
  World w(bendTeeEnd());
  w.sessionDelivers = false;
  w.start();
  ASSERT_TRUE(w.runUntilState(NavState::Upload));
  w.step([](NavigatorInputs& in) {
    in.uploadFinished = true;
    in.recordsUndeliverable = 2;
  });
  EXPECT_EQ(w.last.event, NavEvent::UploadIncomplete);
  EXPECT_EQ(w.last.eventValue, 2.0f);
  EXPECT_TRUE(w.last.sendDoneTransmission);
  EXPECT_EQ(w.nav.counters().recordsUndeliverable, 2);
}

TEST(NavigatorTest, AnUploadThatNeverFinishesTimesOut) {
  World w(bendTeeEnd());
  w.sessionDelivers = false;
  w.start();
  ASSERT_TRUE(w.runUntilState(NavState::Upload));
  const uint32_t since = w.nowMs;
  ASSERT_TRUE(w.runUntilState(NavState::AwaitCommand));
  EXPECT_EQ(w.last.event, NavEvent::UploadIncomplete);
  EXPECT_GE(w.nowMs - since, 60000U);
  EXPECT_LE(w.nowMs - since, 60000U + kPeriodMs);
}

TEST(NavigatorTest, NaivePolicyStopsWhereTheRnaIsFirstHeard) {
  robot::NavigatorConfig c = World::defaultConfig();
  c.naiveStop = true;
  World w(bendTeeEnd(), c);
  w.start();
  ASSERT_TRUE(w.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::RnaHeard; }));
  EXPECT_EQ(w.last.command.phase, MotionPhase::HoldStill);
  EXPECT_EQ(w.last.state, NavState::Settle);
  const double heardM = w.odometryM;
  EXPECT_NEAR(heardM, 5.419 - 1.0, 0.03);  // at the radio range, not the inlet
  ASSERT_TRUE(w.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::Stopped; }));
  // It comes to rest one braking run (0.5^2 / (2 x 0.2) m) on, wherever that is.
  EXPECT_NEAR(w.odometryM, heardM + 0.625, 0.03);
  EXPECT_EQ(w.count(NavEvent::Stopped), 1);
}

TEST(NavigatorTest, AStopOffTargetIsRepositionedThenFailsIfNeverReached) {
  World w(bendTeeEnd());
  w.start();
  ASSERT_TRUE(w.runUntilState(NavState::Settle));
  // The robot is pushed 10 cm back while it holds: at rest off target, it positions again.
  w.odometryM -= 0.10;
  ASSERT_TRUE(w.runUntilState(NavState::Position));
  ASSERT_TRUE(w.runUntil([](const NavigatorOutputs& o) { return o.event == NavEvent::Stopped; }));
  EXPECT_NEAR(w.odometryM, 5.0, 0.02);

  World stuck(bendTeeEnd());
  stuck.start();
  ASSERT_TRUE(stuck.runUntilState(NavState::Settle));
  stuck.odometryM -= 0.10;
  stuck.obeyMotion = false;  // wedged: nothing moves
  const uint32_t since = stuck.nowMs;
  ASSERT_TRUE(stuck.runUntilState(NavState::Failed));
  EXPECT_EQ(stuck.nav.failure(), NavFailure::StopNotReached);
  EXPECT_TRUE(stuck.last.beaconPosition);
  // Three positioning moves of at most 60 s each, and their settling.
  EXPECT_LE(stuck.nowMs - since, 3U * (60000U + 10000U) + 10000U + 1000U);
}

TEST(NavigatorTest, SettleGivesUpWaitingForStillnessAfterItsTimeout) {
  World w(bendTeeEnd());
  w.start();
  ASSERT_TRUE(w.runUntilState(NavState::Settle));
  const uint32_t since = w.nowMs;
  int steps = 0;
  while (w.last.state == NavState::Settle && steps < 1000) {
    w.step([](NavigatorInputs& in) { in.isStill = false; });
    ++steps;
  }
  EXPECT_EQ(w.last.state, NavState::Sample);
  EXPECT_GE(w.nowMs - since, 10000U);
}

TEST(NavigatorTest, TheLegAfterAFixedStopLearnsOdometrysScale) {
  World w(bendTeeEnd());
  w.start();
  // Odometry reads 2 % long: the map's 5 m read as 5.1 m.
  w.obeyMotion = false;
  for (int i = 0; i < 40000 && w.last.event != NavEvent::Stopped; ++i) {
    const robot::MotionCommand c = w.last.command;
    const double trueStepM =
        c.phase == MotionPhase::TrackSpeed ? c.speedMps * kPeriodMs * 1e-3 : 0.0;
    w.odometryM += trueStepM * 1.02;
    // The wall seen in true metres: true position = odometry / 1.02.
    w.step([&](NavigatorInputs& in) {
      const double rangeM = 5.0 - w.odometryM / 1.02 + 0.41;
      in.rangeValid = rangeM > 0.0 && rangeM < 2.0;
      in.rangeM = static_cast<float>(rangeM);
    });
  }
  ASSERT_EQ(w.last.event, NavEvent::Stopped);
  EXPECT_NEAR(w.nav.odometryScale(), 1.02f, 0.005f);
}

}  // namespace
