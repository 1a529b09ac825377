// tests/unit/drivers/dc_motor_test.cpp — slew limit, duty-to-bridge map, failsafe enable.
// SPDX-License-Identifier: Apache-2.0
#include "drivers/motor/dc_motor.hpp"

#include <gtest/gtest.h>

#include "drivers/host/fake_io.hpp"

namespace {

TEST(MotorCommandTest, ClampsTheTargetToFullScale) {
  drivers::MotorCommand command(1000);
  command.setTarget(1500);
  EXPECT_EQ(command.targetPermille(), 1000);
  command.setTarget(-32768);
  EXPECT_EQ(command.targetPermille(), -1000);
}

TEST(MotorCommandTest, SlewLimitsTheOutputAndReachesTheTarget) {
  drivers::MotorCommand command(20);  // 20 permille per ms: 0 -> full in 50 ms
  command.setTarget(1000);
  command.advance(5);
  EXPECT_EQ(command.outputPermille(), 100);
  for (int i = 0; i < 9; ++i) {
    command.advance(5);
  }
  EXPECT_EQ(command.outputPermille(), 1000);
  command.setTarget(-1000);  // reversal also goes through the slew limit
  command.advance(50);
  EXPECT_EQ(command.outputPermille(), 0);
  command.advance(100);
  EXPECT_EQ(command.outputPermille(), -1000);
}

// advance() works in 16 bits: compare it with the rule in wide arithmetic where the product
// slew * elapsed would overflow 16 bits (a slow slew over a long time, a fast one over 40 ms).
TEST(MotorCommandTest, AdvanceFollowsTheSlewRuleForAnySlewAndElapsedTime) {
  const uint16_t slews[] = {1, 7, 20, 333, 2000, 40000};
  const uint16_t elapsed[] = {0, 1, 5, 33, 40, 99, 100, 1999, 2000, 2001, 40000, 65535};
  const int16_t targets[] = {-1000, -999, -1, 0, 1, 517, 1000};
  for (uint16_t slew : slews) {
    for (uint16_t ms : elapsed) {
      for (int16_t from : targets) {
        for (int16_t to : targets) {
          drivers::MotorCommand command(slew);
          command.setTarget(from);
          command.advance(65535);
          command.setTarget(to);
          command.advance(ms);
          const int64_t maxStep = static_cast<int64_t>(slew) * ms;
          int64_t expected = to;
          if (to - from > maxStep) {
            expected = from + maxStep;
          } else if (from - to > maxStep) {
            expected = from - maxStep;
          }
          EXPECT_EQ(command.outputPermille(), expected)
              << "slew " << slew << " ms " << ms << " from " << from << " to " << to;
        }
      }
    }
  }
}

TEST(MotorCommandTest, StopIsImmediate) {
  drivers::MotorCommand command(1);
  command.setTarget(500);
  command.advance(500);
  ASSERT_EQ(command.outputPermille(), 500);
  command.stop();
  EXPECT_EQ(command.outputPermille(), 0);
  EXPECT_EQ(command.targetPermille(), 0);
}

struct BridgeCase {
  int16_t dutyPermille;
  bool inA;
  bool inB;
  uint16_t counts;
};

TEST(MotorCommandTest, MapsSignedDutyToBridgeInputs) {
  const BridgeCase cases[] = {
      {0, false, false, 0},    {1000, true, false, 400}, {-1000, false, true, 400},
      {500, true, false, 200}, {-1, false, true, 0},     {3, true, false, 1},
  };
  for (const BridgeCase& c : cases) {
    drivers::MotorCommand command(2000);
    command.setTarget(c.dutyPermille);
    command.advance(1);
    const drivers::BridgeOutput out = command.bridge(400);
    EXPECT_EQ(out.inA, c.inA) << c.dutyPermille;
    EXPECT_EQ(out.inB, c.inB) << c.dutyPermille;
    EXPECT_EQ(out.pwmCounts, c.counts) << c.dutyPermille;
  }
}

TEST(MotorCommandTest, PwmCountsAreWithinOneCountOfTheExactScaling) {
  for (uint16_t top = 1; top <= 1023; ++top) {
    for (int16_t duty = 0; duty <= 1000; ++duty) {
      drivers::MotorCommand command(2000);
      command.setTarget(duty);
      command.advance(1);
      const uint32_t exact = static_cast<uint32_t>(duty) * top / 1000U;
      const uint16_t counts = command.bridge(top).pwmCounts;
      ASSERT_GE(counts, exact) << duty << " of " << top;
      ASSERT_LE(counts, exact + 1) << duty << " of " << top;
      // Bit for bit the map the controller was tuned with: a turn's outcome can move by a degree
      // for one count (a 15-in wet tee, seed-sweep maximum 2.7 -> 3.5 deg with a rounding that
      // still met the two bounds above).
      const uint64_t tuned = (static_cast<uint64_t>(duty) * top * 4195U) >> 22;
      ASSERT_EQ(counts, tuned) << duty << " of " << top;
    }
    drivers::MotorCommand full(2000);
    full.setTarget(1000);
    full.advance(1);
    EXPECT_EQ(full.bridge(top).pwmCounts, top) << "full duty is exactly TOP";
  }
}

TEST(DcMotorTest, DrivesPwmAndDirectionPins) {
  using Pwm = host::FakePwmChannel<1, 400>;
  using InA = host::FakePin<11>;
  using InB = host::FakePin<12>;
  drivers::DcMotor<Pwm, InA, InB> motor(100);
  motor.initialize();
  EXPECT_TRUE(Pwm::isConnected());
  EXPECT_TRUE(InA::isOutput() && InB::isOutput());
  motor.setTarget(-750);
  motor.update(10);
  EXPECT_EQ(Pwm::dutyCounts(), 300);
  EXPECT_FALSE(InA::level());
  EXPECT_TRUE(InB::level());
  motor.stop();
  EXPECT_EQ(Pwm::dutyCounts(), 0);
  EXPECT_FALSE(InA::level() || InB::level()) << "stopped = braked to ground";
}

TEST(MotorEnableTest, StartsDisarmedAndFailsafeCutsAtOnce) {
  using Enable = host::FakePin<20>;
  Enable::level() = true;
  drivers::MotorEnable<Enable>::initialize();
  EXPECT_FALSE(drivers::MotorEnable<Enable>::isArmed());
  drivers::MotorEnable<Enable>::arm();
  EXPECT_TRUE(drivers::MotorEnable<Enable>::isArmed());
  drivers::MotorEnable<Enable>::failsafe();
  EXPECT_FALSE(drivers::MotorEnable<Enable>::isArmed());
}

}  // namespace
