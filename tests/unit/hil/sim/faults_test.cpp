// tests/unit/hil/sim/faults_test.cpp — faults the world injects into the sensor outputs and the
// robot's radio path: their start (time or place), duration and effect, the `faults:` loader.
// SPDX-License-Identifier: Apache-2.0
#include "hil/sim/faults.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "hil/sim/world.hpp"
#include "test_support.hpp"

namespace hil::sim {
namespace {

constexpr const char* kStraight = R"(
name: faults
seed: 4
robot: {startOffsetM: 0.5, rollDeg: 90}
network:
  fittings:
    - {id: launch, type: end}
    - {id: cap, type: end, relay: {rna: 1, burialDepthM: 0.0}}
  segments:
    - {id: main, from: launch, to: cap, lengthM: 20.0, diameterIn: 14, filled: false}
route: {start: launch, segments: [main]}
)";

Scenario straight(const std::string& faults = "") {
  return test::loadTextOrFail(std::string(kStraight) + faults);
}

// A fault entry the loader must refuse: the field its error names and part of the problem.
struct RefusedFault {
  const char* yaml;
  const char* field;
  const char* problem;
};

// The entry after kStraight is refused with its field, its problem and its line in the file.
void expectRefused(const RefusedFault& c) {
  const LoadResult<Scenario> r =
      loadScenarioText(std::string(kStraight) + c.yaml, "inline.yaml", PIPENAV_SOURCE_DIR);
  ASSERT_FALSE(r.ok()) << c.yaml;
  EXPECT_EQ(r.error().field(), c.field) << r.error().what();
  EXPECT_NE(r.error().problem().find(c.problem), std::string::npos) << r.error().what();
  EXPECT_EQ(r.error().line(), 13) << "the fault's line in the file: " << r.error().what();
}

void drive(World& world, double duty, int steps) {
  world.setMotorDuties({duty, duty, duty});
  world.run(static_cast<uint64_t>(steps));
}

TEST(SimFaultsTest, LoaderReadsEveryKindWithItsFields) {
  const Scenario sc = straight(R"(faults:
  - {kind: imuStuck, atS: 1, durationS: 0.5}
  - {kind: imuBias, atS: 2, axis: z, gyroBiasDegps: 20}
  - {kind: encoderStuck, wheel: 1, atRouteM: 3}
  - {kind: encoderReversed, wheel: 2, atS: 0}
  - {kind: batterySag, atS: 5, sagV: 2.5}
  - {kind: radioLoss, atS: 0, lossRate: 0.5}
  - {kind: radioCorruption, atS: 0, bitErrorRate: 0.001}
)");
  ASSERT_EQ(sc.faults.size(), 7U);
  EXPECT_EQ(sc.faults[0].kind, FaultKind::ImuStuck);
  EXPECT_EQ(*sc.faults[0].durationS, 0.5);
  EXPECT_EQ(sc.faults[1].axis, 2);
  EXPECT_EQ(sc.faults[1].value, 20.0);
  EXPECT_EQ(*sc.faults[2].atRouteM, 3.0);
  EXPECT_EQ(sc.faults[2].wheel, 1);
  EXPECT_EQ(sc.faults[4].value, 2.5);
  EXPECT_EQ(sc.faults[6].value, 0.001);
  EXPECT_EQ(sc.faults[6].line, 19);
}

TEST(SimFaultsTest, LoaderRefusesBadFaults) {
  for (const RefusedFault& c : {
           RefusedFault{"faults:\n  - {kind: imuLost, atS: 1}\n", "faults[0].kind",
                        "expected imuStuck"},
           RefusedFault{"faults:\n  - {kind: imuStuck}\n", "faults[0].atS", "missing"},
           RefusedFault{"faults:\n  - {kind: imuStuck, atS: 1, atRouteM: 2}\n",
                        "faults[0].atRouteM", "not both"},
           RefusedFault{"faults:\n  - {kind: encoderStuck, atS: 1, wheel: 3}\n", "faults[0].wheel",
                        "outside [0, 2]"},
           RefusedFault{"faults:\n  - {kind: imuStuck, atS: 1, wheel: 1}\n", "faults[0].wheel",
                        "unknown field"},
           RefusedFault{"faults:\n  - {kind: radioLoss, atS: 1, lossRate: 1.5}\n",
                        "faults[0].lossRate", "outside [0, 1]"},
           RefusedFault{"faults:\n  - {kind: imuBias, atS: 1, axis: w, gyroBiasDegps: 1}\n",
                        "faults[0].axis", "expected x, y or z"},
           RefusedFault{"faults:\n  - {kind: batterySag, atS: 1, sagv: 1}\n", "faults[0].sagv",
                        "did you mean 'sagV'?"},
           RefusedFault{"faults:\n  - {kind: imuStuck, atRouteM: 25}\n", "faults[0].atRouteM",
                        "outside [0, 20]"},
       }) {
    expectRefused(c);
  }
}

TEST(SimFaultsTest, LoaderReadsTheRadioRelayRogueAndFlowFaults) {
  const Scenario sc = straight(R"(faults:
  - {kind: radioLoss, atS: 0, lossRate: 0.3}
  - {kind: radioLoss, atS: 0, lossRate: 0.1, direction: both, rna: 1}
  - {kind: radioCorruption, atS: 0, bitErrorRate: 0.001, direction: toRelay}
  - {kind: relayDown, atS: 2, durationS: 30, rna: 1}
  - {kind: wrongRna, atRouteM: 1, rna: 1, claimsRna: 9}
  - {kind: rogueReplay, atS: 0, delayS: 20}
  - {kind: rogueForge, atS: 0, delayS: 0.03, forgery: fields, rssiDbm: -70}
  - {kind: flowSurge, atS: 5, durationS: 60, flowFactor: 3}
)");
  ASSERT_EQ(sc.faults.size(), 8U);
  EXPECT_EQ(sc.faults[0].direction, RadioDirection::ToRobot) << "today's meaning by default";
  EXPECT_EQ(sc.faults[0].rna, 0) << "every node by default";
  EXPECT_EQ(sc.faults[1].direction, RadioDirection::Both);
  EXPECT_EQ(sc.faults[1].rna, 1);
  EXPECT_EQ(sc.faults[2].direction, RadioDirection::ToRelay);
  EXPECT_EQ(sc.faults[3].kind, FaultKind::RelayDown);
  EXPECT_EQ(*sc.faults[3].durationS, 30.0);
  EXPECT_EQ(sc.faults[4].claimedRna, 9);
  EXPECT_EQ(sc.faults[5].delayS, 20.0);
  EXPECT_EQ(sc.faults[5].rssiDbm, -60.0);
  EXPECT_EQ(sc.faults[6].forgery, Forgery::Fields);
  EXPECT_EQ(sc.faults[6].rssiDbm, -70.0);
  EXPECT_EQ(sc.faults[7].value, 3.0);
}

TEST(SimFaultsTest, LoaderRefusesBadRadioRelayRogueAndFlowFaults) {
  for (const RefusedFault& c : {
           RefusedFault{"faults:\n  - {kind: radioLoss, atS: 0, lossRate: 0.1, direction: up}\n",
                        "faults[0].direction", "expected toRobot, toRelay or both"},
           RefusedFault{"faults:\n  - {kind: radioLoss, atS: 0, lossRate: 0.1, rna: 7}\n",
                        "faults[0].rna", "no relay node has RNA 7"},
           RefusedFault{"faults:\n  - {kind: relayDown, atS: 0}\n", "faults[0].rna", "missing"},
           RefusedFault{"faults:\n  - {kind: relayDown, atS: 0, rna: 0}\n", "faults[0].rna",
                        "outside [1, 65534]"},
           RefusedFault{"faults:\n  - {kind: relayDown, atS: 0, rna: 1, lossRate: 1}\n",
                        "faults[0].lossRate", "unknown field"},
           RefusedFault{"faults:\n  - {kind: wrongRna, atS: 0, rna: 1, claimsRna: 1}\n",
                        "faults[0].claimsRna", "its own RNA"},
           RefusedFault{"faults:\n  - {kind: wrongRna, atS: 0, rna: 1, claimsRna: 65535}\n",
                        "faults[0].claimsRna", "outside [1, 65534]"},
           RefusedFault{"faults:\n  - {kind: rogueReplay, atS: 0}\n", "faults[0].delayS",
                        "missing"},
           RefusedFault{"faults:\n  - {kind: rogueReplay, atS: 0, delayS: -1}\n",
                        "faults[0].delayS", "outside"},
           RefusedFault{"faults:\n  - {kind: rogueReplay, atS: 0, delayS: 1, forgery: mac}\n",
                        "faults[0].forgery", "unknown field"},
           RefusedFault{"faults:\n  - {kind: rogueForge, atS: 0, delayS: 1, forgery: tag}\n",
                        "faults[0].forgery", "expected mac or fields"},
           RefusedFault{"faults:\n  - {kind: rogueForge, atS: 0, delayS: 1, rssiDbm: 10}\n",
                        "faults[0].rssiDbm", "outside [-120, 0]"},
           RefusedFault{"faults:\n  - {kind: flowSurge, atS: 0, flowFactor: 11}\n",
                        "faults[0].flowFactor", "outside [0, 10]"},
           RefusedFault{"faults:\n  - {kind: flowSurge, atS: 0}\n", "faults[0].flowFactor",
                        "missing"},
           RefusedFault{"faults:\n  - {kind: imuStuck, atS: 0, rna: 1}\n", "faults[0].rna",
                        "unknown field"},
       }) {
    expectRefused(c);
  }
}

TEST(SimFaultsTest, StuckImuRepeatsItsSampleForTheDuration) {
  World world(straight("faults:\n  - {kind: imuStuck, atS: 0.5, durationS: 0.2}\n"));
  drive(world, 0.6, 500);
  const ImuSample before = world.readImu();
  EXPECT_TRUE(world.isFaultActive(0));
  for (int i = 0; i < 150; ++i) {
    world.step();
    const ImuSample s = world.readImu();
    EXPECT_EQ(s.accelLsb, before.accelLsb);
    EXPECT_EQ(s.gyroLsb, before.gyroLsb);
  }
  world.run(60);
  EXPECT_FALSE(world.isFaultActive(0));
  bool changed = false;
  for (int i = 0; i < 20 && !changed; ++i) {
    world.step();
    changed = world.readImu().accelLsb != before.accelLsb;
  }
  EXPECT_TRUE(changed) << "the IMU's noise shows again once the fault is over";
}

TEST(SimFaultsTest, GyroBiasAddsItsRateInLsb) {
  World plain(straight());
  World biased(straight("faults:\n  - {kind: imuBias, atS: 0, axis: z, gyroBiasDegps: 20}\n"));
  plain.run(10);
  biased.run(10);
  const ImuSample a = plain.readImu();
  const ImuSample b = biased.readImu();
  EXPECT_EQ(b.gyroLsb[2] - a.gyroLsb[2], 2620);  // 20 deg/s * 131 LSB/(deg/s)
  EXPECT_EQ(b.gyroLsb[0], a.gyroLsb[0]);
  EXPECT_EQ(b.accelLsb, a.accelLsb);
}

TEST(SimFaultsTest, StuckEncoderHoldsItsCountFromTheRoutePositionThenFollowsWithoutAJump) {
  World world(
      straight("faults:\n  - {kind: encoderStuck, wheel: 1, atRouteM: 1.0, durationS: 1}\n"));
  world.setMotorDuties({0.6, 0.6, 0.6});
  while (!world.isFaultActive(0) && world.timeS() < 10.0) {
    world.readEncoders();
    world.step();
  }
  ASSERT_TRUE(world.isFaultActive(0));
  EXPECT_GE(world.routeDistanceM(), 1.0);
  const EncoderSample start = world.readEncoders();
  world.run(500);
  const EncoderSample held = world.readEncoders();
  EXPECT_EQ(held.counts[1], start.counts[1]);
  EXPECT_GT(held.counts[0] - start.counts[0], 1000) << "the other wheels count on";
  world.run(600);  // the fault is over
  EXPECT_FALSE(world.isFaultActive(0));
  const EncoderSample after = world.readEncoders();
  world.step();
  const EncoderSample next = world.readEncoders();
  EXPECT_LT(std::abs(next.counts[1] - after.counts[1]), 20) << "no jump when it ends";
  EXPECT_GT(after.counts[1], held.counts[1]);
}

TEST(SimFaultsTest, ReversedEncoderCountsBackwards) {
  World world(straight("faults:\n  - {kind: encoderReversed, wheel: 0, atS: 0.2}\n"));
  drive(world, 0.6, 200);
  const EncoderSample a = world.readEncoders();
  world.run(500);
  const EncoderSample b = world.readEncoders();
  EXPECT_LT(b.counts[0] - a.counts[0], -500);
  EXPECT_GT(b.counts[1] - a.counts[1], 500);
  EXPECT_NEAR(b.counts[0] - a.counts[0], -(b.counts[1] - a.counts[1]), 60);
}

TEST(SimFaultsTest, BatterySagLowersTheAdcAndTheMotorVoltage) {
  World plain(straight());
  World sagging(straight("faults:\n  - {kind: batterySag, atS: 0.1, sagV: 4}\n"));
  drive(plain, 0.8, 1000);
  drive(sagging, 0.8, 1000);
  const double ratio =
      plain.params().adc.batteryDividerRatio * 1024.0 / plain.params().adc.referenceV;
  // 4 V less at the divider, within the few counts the smaller motor current gives back.
  EXPECT_NEAR(plain.readBatteryAdc() - sagging.readBatteryAdc(), 4.0 * ratio, 10.0);
  EXPECT_NEAR(plain.groundTruth().batteryVoltageV - sagging.groundTruth().batteryVoltageV, 4.0,
              0.1);
  EXPECT_LT(sagging.groundTruth().speedMps, 0.8 * plain.groundTruth().speedMps);
}

// The relay above the cap (buried 0 m, dry pipe) is heard all along; what the robot receives of its
// AAT's packets with and without the radio faults.
int packetsHeard(World& world, int packets, bool* anyCorrupt = nullptr) {
  int heard = 0;
  const std::vector<uint8_t> fifo = {10, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  for (int i = 0; i < packets; ++i) {
    world.transmit(World::advertiser(1), fifo);
    world.run(20);
    for (const ReceivedPacket& p : world.takePackets(World::robotRadio())) {
      ++heard;
      if (anyCorrupt != nullptr && (!p.crcOk || p.bytes != fifo)) {
        *anyCorrupt = true;
        EXPECT_FALSE(p.crcOk);
        EXPECT_EQ(p.bytes[0], fifo[0]) << "the length byte is left alone";
      }
    }
  }
  return heard;
}

TEST(SimFaultsTest, RadioLossDropsAboutItsShareOfPackets) {
  World plain(straight());
  World lossy(straight("faults:\n  - {kind: radioLoss, atS: 0, lossRate: 0.5}\n"));
  const int all = packetsHeard(plain, 200);
  const int some = packetsHeard(lossy, 200);
  ASSERT_GT(all, 190);
  EXPECT_NEAR(static_cast<double>(some) / all, 0.5, 0.1);
}

TEST(SimFaultsTest, RadioCorruptionFlipsBitsAndClearsCrcOk) {
  World world(straight("faults:\n  - {kind: radioCorruption, atS: 0, bitErrorRate: 0.01}\n"));
  bool anyCorrupt = false;
  const int heard = packetsHeard(world, 100, &anyCorrupt);
  EXPECT_GT(heard, 90) << "corrupt packets are still delivered";
  EXPECT_TRUE(anyCorrupt);
}

// What the relay node's DET receives of the robot's packets.
int packetsToRelay(World& world, int packets) {
  int heard = 0;
  const std::vector<uint8_t> fifo = {10, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  for (int i = 0; i < packets; ++i) {
    world.transmit(World::robotRadio(), fifo);
    world.run(20);
    heard += static_cast<int>(world.takePackets(World::exchanger(1)).size());
  }
  return heard;
}

TEST(SimFaultsTest, RadioLossActsInTheDirectionAndOnTheNodeGiven) {
  World toRobot(straight("faults:\n  - {kind: radioLoss, atS: 0, lossRate: 1}\n"));
  EXPECT_EQ(packetsHeard(toRobot, 50), 0);
  EXPECT_EQ(packetsToRelay(toRobot, 50), 50) << "by default only the robot's receiver";
  World toRelay(
      straight("faults:\n  - {kind: radioLoss, atS: 0, lossRate: 1, direction: toRelay}\n"));
  EXPECT_EQ(packetsHeard(toRelay, 50), 50);
  EXPECT_EQ(packetsToRelay(toRelay, 50), 0);
  World both(straight("faults:\n  - {kind: radioLoss, atS: 0, lossRate: 0.3, direction: both}\n"));
  EXPECT_NEAR(packetsHeard(both, 300) / 300.0, 0.7, 0.08);
  EXPECT_NEAR(packetsToRelay(both, 300) / 300.0, 0.7, 0.08);
  EXPECT_GT(both.groundTruth().faults.packetsLost, 150U);
}

constexpr const char* kTwoNodes = R"(
name: faults2
seed: 4
robot: {startOffsetM: 0.5, rollDeg: 90}
network:
  fittings:
    - {id: launch, type: end}
    - {id: tee, type: tee, branchDirection: right, relay: {rna: 1, burialDepthM: 0.0}}
    - {id: cap, type: end, relay: {rna: 2, burialDepthM: 0.0}}
    - {id: spur, type: end}
  segments:
    - {id: a, from: launch, to: tee.a, lengthM: 5.0, diameterIn: 14, filled: false}
    - {id: b, from: tee.b, to: cap, lengthM: 5.0, diameterIn: 14, filled: false}
    - {id: c, from: tee.branch, to: spur, lengthM: 2.0, diameterIn: 14, filled: false}
route: {start: launch, segments: [a, b]}
)";

TEST(SimFaultsTest, RadioFaultsLimitedToOneNodeLeaveTheOthers) {
  World world(test::loadTextOrFail(
      std::string(kTwoNodes) +
      "faults:\n  - {kind: radioLoss, atS: 0, lossRate: 1, direction: both, rna: 2}\n"));
  const std::vector<uint8_t> fifo = {10, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  int fromOne = 0;
  int fromTwo = 0;
  int toOne = 0;
  int toTwo = 0;
  for (int i = 0; i < 20; ++i) {
    world.transmit(World::advertiser(1), fifo);
    world.run(5);
    world.transmit(World::advertiser(2), fifo);
    world.run(5);
    world.transmit(World::robotRadio(), fifo);
    world.run(10);
    for (const ReceivedPacket& p : world.takePackets(World::robotRadio())) {
      (p.from.rna == 1 ? fromOne : fromTwo) += 1;
    }
    toOne += static_cast<int>(world.takePackets(World::exchanger(1)).size());
    toTwo += static_cast<int>(world.takePackets(World::exchanger(2)).size());
  }
  EXPECT_EQ(fromOne, 20);
  EXPECT_EQ(fromTwo, 0);
  EXPECT_EQ(toOne, 20);
  EXPECT_EQ(toTwo, 0);
}

TEST(SimFaultsTest, ARelayNodeDownNeitherSendsNorReceivesForItsDuration) {
  World world(straight("faults:\n  - {kind: relayDown, atS: 0, durationS: 1, rna: 1}\n"));
  const std::vector<uint8_t> fifo = {10, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  EXPECT_TRUE(world.isRelayDown(1));
  EXPECT_EQ(world.transmit(World::advertiser(1), fifo), TransmitStatus::Silenced);
  EXPECT_EQ(packetsToRelay(world, 10), 0);
  world.run(1000);
  EXPECT_FALSE(world.isRelayDown(1));
  EXPECT_EQ(world.transmit(World::advertiser(1), fifo), TransmitStatus::Queued);
  world.run(20);
  EXPECT_EQ(world.takePackets(World::robotRadio()).size(), 1U);
  EXPECT_EQ(packetsToRelay(world, 10), 10);
  EXPECT_EQ(world.groundTruth().faults.packetsSilenced, 11U);
}

TEST(SimFaultsTest, AWrongRnaRewritesTheAdvertisementsSourceOnly) {
  World world(straight("faults:\n  - {kind: wrongRna, atS: 0, rna: 1, claimsRna: 513}\n"));
  const std::vector<uint8_t> advert = {7, 0x11, 1, 0, 0xFF, 0xFF, 5, 0};
  const std::vector<uint8_t> ack = {9, 0x13, 1, 0, 0, 0, 5, 0, 1, 0};
  world.transmit(World::advertiser(1), advert);
  world.run(20);
  world.transmit(World::exchanger(1), ack);
  world.run(20);
  const std::vector<ReceivedPacket> got = world.takePackets(World::robotRadio());
  ASSERT_EQ(got.size(), 2U);
  EXPECT_EQ(got[0].bytes, (std::vector<uint8_t>{7, 0x11, 1, 2, 0xFF, 0xFF, 5, 0})) << "RNA 513";
  EXPECT_EQ(got[1].bytes, ack) << "the DET's packets are its own";
  EXPECT_EQ(world.groundTruth().faults.advertsRewritten, 1U);
}

// A command as a DET sends it (FIFO bytes, docs/radio-session.md): counter 0x00010002, a turn.
std::vector<uint8_t> commandFifo() {
  std::vector<uint8_t> c = {28, 0x15, 1, 0, 0, 0, 9, 0, 2, 0, 1, 0, 3, 0, 0, 90, 90, 0, 100, 1, 12};
  for (uint8_t b = 0; b < 8; ++b) {
    c.push_back(static_cast<uint8_t>(0xA0 + b));
  }
  return c;
}

TEST(SimFaultsTest, ARogueReplaysAnOverheardCommandAfterItsDelay) {
  World world(straight("faults:\n  - {kind: rogueReplay, atS: 0, delayS: 0.5}\n"));
  ASSERT_EQ(world.transmit(World::exchanger(1), commandFifo()), TransmitStatus::Queued);
  world.run(400);
  std::vector<ReceivedPacket> got = world.takePackets(World::robotRadio());
  ASSERT_EQ(got.size(), 1U) << "the genuine one";
  EXPECT_EQ(got[0].from, World::exchanger(1));
  world.run(200);
  got = world.takePackets(World::robotRadio());
  ASSERT_EQ(got.size(), 1U) << "the replay, 0.5 s later";
  EXPECT_EQ(got[0].from, World::rogue());
  EXPECT_EQ(got[0].bytes, commandFifo());
  EXPECT_NEAR(got[0].startS, 0.5, 0.002);
  EXPECT_NEAR(got[0].rssiDbm, -60.0, 1e-9);
  EXPECT_EQ(world.groundTruth().faults.rogueSent, 1U);
  EXPECT_TRUE(world.takePackets(World::exchanger(1)).empty()) << "the rogue talks to the robot";
}

TEST(SimFaultsTest, ARogueForgesAnswersToDoneAndAltersCommands) {
  World world(
      straight("faults:\n  - {kind: rogueForge, atS: 0, delayS: 0.01}\n"
               "  - {kind: rogueForge, atS: 0, delayS: 0.2, forgery: fields}\n"));
  // The robot's Done to node 1: boot 3, sequence 7.
  const std::vector<uint8_t> done = {11, 0x14, 0, 0, 1, 0, 7, 0, 3, 0, 1, 0};
  ASSERT_EQ(world.transmit(World::robotRadio(), done), TransmitStatus::Queued);
  world.run(50);
  std::vector<ReceivedPacket> got = world.takePackets(World::robotRadio());
  ASSERT_EQ(got.size(), 1U);
  const std::vector<uint8_t>& forged = got[0].bytes;
  ASSERT_EQ(forged.size(), 29U);
  EXPECT_EQ(forged[1], 0x15) << "a command";
  EXPECT_EQ(forged[2] | forged[3] << 8, 1) << "in the name of the node asked";
  EXPECT_EQ(forged[8] | forged[9] << 8, 7) << "the challenge: the Done's sequence";
  EXPECT_EQ(forged[10] | forged[11] << 8, 3) << "and boot";
  ASSERT_EQ(world.transmit(World::exchanger(1), commandFifo()), TransmitStatus::Queued);
  world.run(300);
  got = world.takePackets(World::robotRadio());
  ASSERT_EQ(got.size(), 2U) << "the genuine command and its altered copy";
  std::vector<uint8_t> altered = commandFifo();
  altered[16] = static_cast<uint8_t>(-180 & 0xFF);  // azimuth 90 + 90 wraps to -180
  altered[17] = static_cast<uint8_t>((-180 >> 8) & 0xFF);
  EXPECT_EQ(got[1].bytes, altered);
  EXPECT_EQ(got[1].from, World::rogue());
}

TEST(SimFaultsTest, AFlowSurgeMultipliesTheWaterSpeed) {
  const std::string filled = std::string(kStraight).replace(
      std::string(kStraight).find("filled: false"), 13, "flowMps: -0.3");
  World plain(test::loadTextOrFail(filled));
  World surging(test::loadTextOrFail(
      filled + "faults:\n  - {kind: flowSurge, atS: 0, durationS: 0.5, flowFactor: 3}\n"));
  World unity(test::loadTextOrFail(
      filled + "faults:\n  - {kind: flowSurge, atS: 0, durationS: 0.5, flowFactor: 1}\n"));
  plain.run(200);
  surging.run(200);
  unity.run(200);
  // The robot at rest is pushed along by the flow; the drag on it grows with the water's speed.
  EXPECT_LT(plain.plant().dragN(), 0.0);
  EXPECT_GT(std::fabs(surging.plant().dragN()), 1.3 * std::fabs(plain.plant().dragN()));
  EXPECT_EQ(unity.plant().dragN(), plain.plant().dragN()) << "a factor of 1 changes nothing";
  surging.run(1000);
  EXPECT_FALSE(surging.isFaultActive(0));
}

TEST(SimFaultsTest, AddFaultActsLikeAScenarioFaultAndIsDeterministic) {
  FaultSpec stuck;
  stuck.kind = FaultKind::EncoderStuck;
  stuck.wheel = 2;
  stuck.atS = 0.3;
  World a(straight("faults:\n  - {kind: encoderStuck, wheel: 2, atS: 0.3}\n"));
  World b(straight());
  EXPECT_EQ(b.addFault(stuck), 0U);
  for (World* w : {&a, &b}) {
    drive(*w, 0.5, 1000);
  }
  EXPECT_EQ(a.readEncoders().counts, b.readEncoders().counts);
  EXPECT_EQ(*b.faultStartS(0), 0.3);
}

TEST(SimFaultsTest, LoaderReadsTheMotorFaults) {
  const Scenario sc = straight(R"(faults:
  - {kind: motorStalled, atS: 1, wheel: 2, durationS: 3}
  - {kind: motorWeak, atRouteM: 2, wheel: 0, torqueFactor: 0.25}
)");
  ASSERT_EQ(sc.faults.size(), 2U);
  EXPECT_EQ(sc.faults[0].kind, FaultKind::MotorStalled);
  EXPECT_EQ(sc.faults[0].wheel, 2);
  EXPECT_EQ(*sc.faults[0].durationS, 3.0);
  EXPECT_EQ(sc.faults[1].kind, FaultKind::MotorWeak);
  EXPECT_EQ(sc.faults[1].wheel, 0);
  EXPECT_EQ(sc.faults[1].value, 0.25);
}

TEST(SimFaultsTest, LoaderRefusesBadMotorFaults) {
  for (const RefusedFault& c : {
           RefusedFault{"faults:\n  - {kind: motorStalled, atS: 0}\n", "faults[0].wheel",
                        "missing"},
           RefusedFault{"faults:\n  - {kind: motorStalled, atS: 0, wheel: -1}\n", "faults[0].wheel",
                        "outside [0, 2]"},
           RefusedFault{"faults:\n  - {kind: motorStalled, atS: 0, wheel: 1, torqueFactor: 0.5}\n",
                        "faults[0].torqueFactor", "unknown field"},
           RefusedFault{"faults:\n  - {kind: motorWeak, atS: 0, wheel: 1}\n",
                        "faults[0].torqueFactor", "missing"},
           RefusedFault{"faults:\n  - {kind: motorWeak, atS: 0, wheel: 1, torqueFactor: 1.5}\n",
                        "faults[0].torqueFactor", "outside [0, 1]"},
           RefusedFault{"faults:\n  - {kind: motorWeak, atS: 0, wheel: 1, torqueFactor: .nan}\n",
                        "faults[0].torqueFactor", ""},
           RefusedFault{"faults:\n  - {kind: motorWeak, atS: 0, wheel: 3, torqueFactor: 0.5}\n",
                        "faults[0].wheel", "outside [0, 2]"},
           RefusedFault{"faults:\n  - {kind: motorWeak, atS: 0, wheel: 1, torquefactor: 0.5}\n",
                        "faults[0].torquefactor", "did you mean 'torqueFactor'?"},
       }) {
    expectRefused(c);
  }
}

TEST(SimFaultsTest, AStalledMotorHoldsItsWheelWhichDragsOnTheWallForTheDuration) {
  World plain(straight());
  World stalled(straight("faults:\n  - {kind: motorStalled, atS: 1, wheel: 0, durationS: 1}\n"));
  drive(plain, 0.5, 1000);
  drive(stalled, 0.5, 1000);
  EXPECT_EQ(stalled.readEncoders().counts, plain.readEncoders().counts) << "not before atS";
  const EncoderSample at = stalled.readEncoders();
  stalled.run(500);
  plain.run(500);
  const EncoderSample held = stalled.readEncoders();
  EXPECT_EQ(held.counts[0], at.counts[0]) << "the held wheel does not turn";
  EXPECT_EQ(stalled.plant().motor(0).wheelSpeedRadps(), 0.0);
  // Locked rotor: the current is V / R (the pack's terminal voltage at half duty over 2.2 Ohm).
  const double stallA = 0.5 * stalled.groundTruth().batteryVoltageV / 2.2;
  EXPECT_NEAR(stalled.plant().motor(0).currentA(), stallA, 0.05 * stallA);
  EXPECT_LT(plain.plant().motor(0).currentA(), 0.5 * stallA);
  // The wheel's contact slides along the wall (kinetic friction against the motion): the body
  // slows, or stops if the other two cannot overcome it.
  EXPECT_LT(stalled.groundTruth().speedMps, 0.8 * plain.groundTruth().speedMps);
  EXPECT_TRUE(stalled.groundTruth().speedMps < 1e-3 || stalled.plant().isSlipping(0));
  stalled.run(600);  // the fault is over: the wheel turns again
  EXPECT_FALSE(stalled.isFaultActive(0));
  EXPECT_GT(stalled.readEncoders().counts[0] - held.counts[0], 100);
}

TEST(SimFaultsTest, AWeakMotorGivesItsShareOfTheTorque) {
  World plain(straight());
  World weak(straight("faults:\n  - {kind: motorWeak, atS: 0, wheel: 1, torqueFactor: 0.2}\n"));
  World whole(straight("faults:\n  - {kind: motorWeak, atS: 0, wheel: 1, torqueFactor: 1}\n"));
  World none(straight("faults:\n  - {kind: motorWeak, atS: 0, wheel: 1, torqueFactor: 0}\n"));
  for (World* w : {&plain, &weak, &whole, &none}) {
    w->setMotorDuties({0.0, 0.6, 0.0});  // only the faulty wheel drives
    w->run(1);
  }
  // The first step from rest: the same current, a fifth of the torque at the wheel.
  const double plainNm = plain.plant().motor(1).freeTorqueNm();
  EXPECT_GT(plainNm, 0.0);
  EXPECT_NEAR(weak.plant().motor(1).freeTorqueNm(), 0.2 * plainNm, 1e-9 * plainNm);
  EXPECT_EQ(none.plant().motor(1).freeTorqueNm(), 0.0);
  EXPECT_EQ(whole.plant().motor(1).freeTorqueNm(), plainNm);
  // All three driven: the weak wheel pulls less, so the robot is slower at the same duties.
  for (World* w : {&plain, &weak, &whole, &none}) {
    drive(*w, 0.5, 1500);
  }
  const double plainMps = plain.groundTruth().speedMps;
  EXPECT_GT(plainMps, 0.1);
  EXPECT_LT(weak.groundTruth().speedMps, plainMps - 0.005);
  EXPECT_LT(none.groundTruth().speedMps, weak.groundTruth().speedMps);
  EXPECT_LT(weak.plant().tractionN(1), 0.5 * weak.plant().tractionN(0));
  EXPECT_EQ(whole.groundTruth().speedMps, plainMps) << "a factor of 1 changes nothing";
}

TEST(SimFaultsTest, LoaderReadsAndRefusesTheWaterSensorFaults) {
  const Scenario sc = straight(R"(faults:
  - {kind: waterSensorOpen, atS: 1, channel: 4}
  - {kind: waterSensorShort, atRouteM: 2, channel: 0, durationS: 5}
)");
  ASSERT_EQ(sc.faults.size(), 2U);
  EXPECT_EQ(sc.faults[0].kind, FaultKind::WaterSensorOpen);
  EXPECT_EQ(sc.faults[0].channel, 4);
  EXPECT_EQ(sc.faults[1].kind, FaultKind::WaterSensorShort);
  EXPECT_EQ(sc.faults[1].channel, 0);
  for (const RefusedFault& c : {
           RefusedFault{"faults:\n  - {kind: waterSensorOpen, atS: 0}\n", "faults[0].channel",
                        "missing"},
           RefusedFault{"faults:\n  - {kind: waterSensorShort, atS: 0, channel: 5}\n",
                        "faults[0].channel", "outside [0, 4]"},
           RefusedFault{"faults:\n  - {kind: waterSensorShort, atS: 0, channel: 1.5}\n",
                        "faults[0].channel", ""},
           RefusedFault{"faults:\n  - {kind: waterSensorOpen, atS: 0, channel: 1, wheel: 1}\n",
                        "faults[0].wheel", "unknown field"},
           RefusedFault{"faults:\n  - {kind: waterSensorOpen, atS: 0, chanel: 1}\n",
                        "faults[0].chanel", "did you mean 'channel'?"},
           RefusedFault{"faults:\n  - {kind: motorStalled, atS: 0, wheel: 1, channel: 1}\n",
                        "faults[0].channel", "unknown field"},
       }) {
    expectRefused(c);
  }
}

TEST(SimFaultsTest, AnOpenOrShortedWaterSensorPinsItsAdcInputAndLeavesTheOthers) {
  World plain(straight());
  World open(
      straight("faults:\n  - {kind: waterSensorOpen, atS: 0.5, channel: 1, durationS: 1}\n"));
  World shorted(straight("faults:\n  - {kind: waterSensorShort, atS: 0, channel: 3}\n"));
  for (World* w : {&plain, &open, &shorted}) {
    w->setPump(true);
    w->run(400);
  }
  EXPECT_EQ(open.readWaterQualityAdc(), plain.readWaterQualityAdc()) << "not before atS";
  shorted.readWaterQualityAdc();
  for (int k = 0; k < 50; ++k) {
    for (World* w : {&plain, &open, &shorted}) {
      w->run(20);
    }
    const auto p = plain.readWaterQualityAdc();
    const auto o = open.readWaterQualityAdc();
    const auto s = shorted.readWaterQualityAdc();
    EXPECT_LE(o[1], 1) << "an open line reads 0 V (the ADC's 0.5-LSB noise: now and then 1)";
    EXPECT_GE(s[3], 1022) << "a short reads the reference (noise below full scale only)";
    for (std::size_t i = 0; i < p.size(); ++i) {
      EXPECT_TRUE(i == 1 || o[i] == p[i]) << "channel " << i << ": the same draws as without";
      EXPECT_TRUE(i == 3 || s[i] == p[i]) << "channel " << i;
    }
  }
  EXPECT_EQ(open.groundTruth().waterSensorV, plain.groundTruth().waterSensorV)
      << "the sensor itself is fine: the truth is its output";
  open.run(600);  // the open fault is over
  EXPECT_FALSE(open.isFaultActive(0));
  EXPECT_EQ(open.readWaterQualityAdc(), plain.readWaterQualityAdc());
}

TEST(SimFaultsTest, LoaderReadsAndRefusesTheNoisyImuFault) {
  const Scenario sc = straight(R"(faults:
  - {kind: imuNoisy, atS: 1, gyroNoiseDegps: 2, accelNoiseMps2: 0.5}
  - {kind: imuNoisy, atS: 1, gyroNoiseDegps: 3}
)");
  ASSERT_EQ(sc.faults.size(), 2U);
  EXPECT_EQ(sc.faults[0].kind, FaultKind::ImuNoisy);
  EXPECT_EQ(sc.faults[0].value, 2.0);
  EXPECT_EQ(sc.faults[0].accelNoiseMps2, 0.5);
  EXPECT_EQ(sc.faults[1].accelNoiseMps2, 0.0);
  for (const RefusedFault& c : {
           RefusedFault{"faults:\n  - {kind: imuNoisy, atS: 0}\n", "faults[0]",
                        "needs gyroNoiseDegps"},
           RefusedFault{"faults:\n  - {kind: imuNoisy, atS: 0, gyroNoiseDegps: 0}\n", "faults[0]",
                        "above 0"},
           RefusedFault{"faults:\n  - {kind: imuNoisy, atS: 0, gyroNoiseDegps: -1}\n",
                        "faults[0].gyroNoiseDegps", "outside [0, 250]"},
           RefusedFault{"faults:\n  - {kind: imuNoisy, atS: 0, accelNoiseMps2: 21}\n",
                        "faults[0].accelNoiseMps2", "outside [0, 20]"},
           RefusedFault{"faults:\n  - {kind: imuNoisy, atS: 0, gyroNoiseDegps: .inf}\n",
                        "faults[0].gyroNoiseDegps", ""},
           RefusedFault{"faults:\n  - {kind: imuNoisy, atS: 0, gyroNoiseDegps: 1, axis: z}\n",
                        "faults[0].axis", "unknown field"},
       }) {
    expectRefused(c);
  }
}

TEST(SimFaultsTest, ANoisyImuAddsWhiteNoiseOfItsSigmaOnEveryAxis) {
  World plain(straight());
  World noisy(
      straight("faults:\n  - {kind: imuNoisy, atS: 0, durationS: 2, gyroNoiseDegps: 2, "
               "accelNoiseMps2: 0.5}\n"));
  // The sample counts: 131 LSB per deg/s (+-250 deg/s), 1671 LSB per m/s^2 (+-2 g).
  constexpr int kSamples = 1000;
  std::array<double, 3> gyroSq{};
  std::array<double, 3> accelSq{};
  for (int k = 0; k < kSamples; ++k) {
    plain.step();
    noisy.step();
    const ImuSample a = plain.readImu();
    const ImuSample b = noisy.readImu();
    for (std::size_t i = 0; i < 3; ++i) {
      gyroSq[i] += std::pow(b.gyroLsb[i] - a.gyroLsb[i], 2);
      accelSq[i] += std::pow(b.accelLsb[i] - a.accelLsb[i], 2);
    }
  }
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(std::sqrt(gyroSq[i] / kSamples), 2.0 * 131.07, 0.08 * 2.0 * 131.07) << i;
    EXPECT_NEAR(std::sqrt(accelSq[i] / kSamples), 0.5 * 1670.7, 0.08 * 0.5 * 1670.7) << i;
  }
  EXPECT_EQ(plain.readEncoders().counts, noisy.readEncoders().counts) << "no other stream moves";
  noisy.run(1100);
  plain.run(1100);
  EXPECT_FALSE(noisy.isFaultActive(0));
  const ImuSample a = plain.readImu();
  const ImuSample b = noisy.readImu();
  EXPECT_EQ(a.gyroLsb, b.gyroLsb) << "the model's own noise is the same with or without";
  EXPECT_EQ(a.accelLsb, b.accelLsb);
}

TEST(SimFaultsTest, LoaderReadsAndRefusesRadioDuplicationAndDelay) {
  const Scenario sc = straight(R"(faults:
  - {kind: radioDuplication, atS: 0, duplicateRate: 0.3, direction: both}
  - {kind: radioDelay, atS: 1, delayS: 0.2}
  - {kind: radioDelay, atS: 1, delayS: 0.5, delayRate: 0.25, direction: toRelay, rna: 1}
)");
  ASSERT_EQ(sc.faults.size(), 3U);
  EXPECT_EQ(sc.faults[0].kind, FaultKind::RadioDuplication);
  EXPECT_EQ(sc.faults[0].value, 0.3);
  EXPECT_EQ(sc.faults[0].direction, RadioDirection::Both);
  EXPECT_EQ(sc.faults[1].kind, FaultKind::RadioDelay);
  EXPECT_EQ(sc.faults[1].delayS, 0.2);
  EXPECT_EQ(sc.faults[1].value, 1.0) << "every packet by default";
  EXPECT_EQ(sc.faults[1].direction, RadioDirection::ToRobot);
  EXPECT_EQ(sc.faults[2].value, 0.25);
  EXPECT_EQ(sc.faults[2].rna, 1);
  for (const RefusedFault& c : {
           RefusedFault{"faults:\n  - {kind: radioDuplication, atS: 0}\n",
                        "faults[0].duplicateRate", "missing"},
           RefusedFault{"faults:\n  - {kind: radioDuplication, atS: 0, duplicateRate: 1.1}\n",
                        "faults[0].duplicateRate", "outside [0, 1]"},
           RefusedFault{"faults:\n  - {kind: radioDelay, atS: 0}\n", "faults[0].delayS", "missing"},
           RefusedFault{"faults:\n  - {kind: radioDelay, atS: 0, delayS: 0}\n", "faults[0].delayS",
                        "outside [0.001, 60]"},
           RefusedFault{"faults:\n  - {kind: radioDelay, atS: 0, delayS: .nan}\n",
                        "faults[0].delayS", ""},
           RefusedFault{"faults:\n  - {kind: radioDelay, atS: 0, delayS: 1, delayRate: 2}\n",
                        "faults[0].delayRate", "outside [0, 1]"},
           RefusedFault{"faults:\n  - {kind: radioDelay, atS: 0, delayS: 1, rna: 4}\n",
                        "faults[0].rna", "no relay node has RNA 4"},
           RefusedFault{
               "faults:\n  - {kind: radioDuplication, atS: 0, duplicateRate: 1, delayS: 1}\n",
               "faults[0].delayS", "unknown field"},
       }) {
    expectRefused(c);
  }
}

TEST(SimFaultsTest, RadioDuplicationDeliversItsShareOfPacketsTwice) {
  World world(straight("faults:\n  - {kind: radioDuplication, atS: 0, duplicateRate: 0.5}\n"));
  const int heard = packetsHeard(world, 200);
  EXPECT_NEAR(heard, 300, 30) << "200 packets, about half of them twice";
  EXPECT_EQ(static_cast<int>(world.groundTruth().faults.packetsDuplicated), heard - 200);
  World all(straight("faults:\n  - {kind: radioDuplication, atS: 0, duplicateRate: 1}\n"));
  const std::vector<uint8_t> fifo = {3, 7, 8, 9};
  all.transmit(World::advertiser(1), fifo);
  all.run(20);
  const std::vector<ReceivedPacket> got = all.takePackets(World::robotRadio());
  ASSERT_EQ(got.size(), 2U);
  EXPECT_EQ(got[0].bytes, fifo);
  EXPECT_EQ(got[1].bytes, fifo);
  EXPECT_EQ(packetsToRelay(all, 20), 20) << "by default only the robot's receiver";
}

TEST(SimFaultsTest, RadioDelayHoldsPacketsBackForItsDelayAndReordersThem) {
  World world(straight("faults:\n  - {kind: radioDelay, atS: 0, delayS: 0.05}\n"));
  const std::vector<uint8_t> first = {3, 1, 1, 1};
  world.transmit(World::advertiser(1), first);
  world.run(20);
  EXPECT_TRUE(world.takePackets(World::robotRadio()).empty()) << "held back when taken";
  world.run(45);
  EXPECT_TRUE(world.takePackets(World::robotRadio()).empty()) << "45 ms after: not yet";
  world.run(5);
  const std::vector<ReceivedPacket> late = world.takePackets(World::robotRadio());
  ASSERT_EQ(late.size(), 1U) << "50 ms after the take that would have had it";
  EXPECT_EQ(late[0].bytes, first);
  EXPECT_EQ(world.groundTruth().faults.packetsDelayed, 1U);
  // Half delayed: some packets overtake earlier ones.
  World half(straight(
      "faults:\n  - {kind: radioDelay, atS: 0, delayS: 0.1, delayRate: 0.5, direction: both}\n"));
  std::vector<uint8_t> order;
  for (uint8_t i = 0; i < 40; ++i) {
    half.transmit(World::advertiser(1), {3, i, i, i});
    half.run(20);
    for (const ReceivedPacket& p : half.takePackets(World::robotRadio())) {
      order.push_back(p.bytes[1]);
    }
  }
  half.run(200);
  for (const ReceivedPacket& p : half.takePackets(World::robotRadio())) {
    order.push_back(p.bytes[1]);
  }
  EXPECT_EQ(order.size(), 40U) << "every packet arrives, once";
  EXPECT_FALSE(std::is_sorted(order.begin(), order.end())) << "late ones come out of order";
  std::sort(order.begin(), order.end());
  EXPECT_EQ(std::adjacent_find(order.begin(), order.end()), order.end());
}

}  // namespace
}  // namespace hil::sim
