// tests/unit/hil/sim/faults_test.cpp — faults the world injects into the sensor outputs and the
// robot's radio path: their start (time or place), duration and effect, the `faults:` loader.
// SPDX-License-Identifier: Apache-2.0
#include "hil/sim/faults.hpp"

#include <gtest/gtest.h>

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
  struct Case {
    const char* yaml;
    const char* field;
    const char* problem;
  };
  for (const Case& c : {
           Case{"faults:\n  - {kind: imuLost, atS: 1}\n", "faults[0].kind", "expected imuStuck"},
           Case{"faults:\n  - {kind: imuStuck}\n", "faults[0].atS", "missing"},
           Case{"faults:\n  - {kind: imuStuck, atS: 1, atRouteM: 2}\n", "faults[0].atRouteM",
                "not both"},
           Case{"faults:\n  - {kind: encoderStuck, atS: 1, wheel: 3}\n", "faults[0].wheel",
                "outside [0, 2]"},
           Case{"faults:\n  - {kind: imuStuck, atS: 1, wheel: 1}\n", "faults[0].wheel",
                "unknown field"},
           Case{"faults:\n  - {kind: radioLoss, atS: 1, lossRate: 1.5}\n", "faults[0].lossRate",
                "outside [0, 1]"},
           Case{"faults:\n  - {kind: imuBias, atS: 1, axis: w, gyroBiasDegps: 1}\n",
                "faults[0].axis", "expected x, y or z"},
           Case{"faults:\n  - {kind: batterySag, atS: 1, sagv: 1}\n", "faults[0].sagv",
                "did you mean 'sagV'?"},
           Case{"faults:\n  - {kind: imuStuck, atRouteM: 25}\n", "faults[0].atRouteM",
                "outside [0, 20]"},
       }) {
    const LoadResult<Scenario> r =
        loadScenarioText(std::string(kStraight) + c.yaml, "inline.yaml", PIPENAV_SOURCE_DIR);
    ASSERT_FALSE(r.ok()) << c.yaml;
    EXPECT_EQ(r.error().field(), c.field) << r.error().what();
    EXPECT_NE(r.error().problem().find(c.problem), std::string::npos) << r.error().what();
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

}  // namespace
}  // namespace hil::sim
