// tests/unit/apps/robot/control/stabiliser_test.cpp — u = -K x against the committed gains,
// the force limit, the battery-voltage conversion to duty and its clamps.
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/control/stabiliser.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace robot {
namespace {

TEST(StabiliserTest, CopiesTheCommittedGains) {
  const Stabiliser s;
  EXPECT_TRUE(s.structured()) << "the wheel geometry's structure: the short form applies";
  for (uint8_t i = 0; i < kLqrInputCount; ++i) {
    for (uint8_t j = 0; j < kLqrStateCount; ++j) {
      EXPECT_FLOAT_EQ(s.gain(i, j), kLqrGain[i][j]);
    }
  }
}

TEST(StabiliserTest, ReproducesMinusKxAndTheDutyAtTheBatteryVoltage) {
  Stabiliser s;
  s.setBatteryVoltage(11.0f);
  const float x[4] = {0.01f, -0.02f, 0.05f, 0.1f};
  float duty[3];
  s.compute(x, duty);
  float sum = 0.0f;
  for (uint8_t i = 0; i < 3; ++i) {
    double u = 0.0;
    for (uint8_t j = 0; j < 4; ++j) {
      u -= static_cast<double>(kLqrGain[i][j]) * static_cast<double>(x[j]);
    }
    EXPECT_NEAR(s.forceN(i), u, 1e-4) << "wheel " << int(i);
    EXPECT_NEAR(duty[i], u / (kLqrDriveForcePerVoltNPerV * 11.0), 1e-6);
    sum += s.forceN(i);
  }
  EXPECT_NEAR(sum, 0.0f, 1e-3f) << "no common mode";
  EXPECT_FALSE(s.limited());
  // 2 deg of phi asks for 7.6 N on wheel 1 (docs/control-design.md).
  const float twoDeg[4] = {2.0f * 3.14159265f / 180.0f, 0.0f, 0.0f, 0.0f};
  s.compute(twoDeg, duty);
  EXPECT_NEAR(s.forceN(0), 7.58f, 0.01f);
}

TEST(StabiliserTest, ClampsEachWheelToUMax) {
  Stabiliser s;
  s.setBatteryVoltage(12.0f);
  const float x[4] = {0.3f, 0.0f, 0.0f, 0.0f};  // 17 deg: 65 N asked on wheel 1
  float duty[3];
  s.compute(x, duty);
  EXPECT_TRUE(s.limited());
  EXPECT_FLOAT_EQ(s.forceN(0), kLqrCorrectionMaxN);
  EXPECT_FLOAT_EQ(s.forceN(1), -kLqrCorrectionMaxN);
  EXPECT_FLOAT_EQ(s.forceN(2), -kLqrCorrectionMaxN);
  EXPECT_NEAR(duty[0], kLqrCorrectionMaxN / (kLqrDriveForcePerVoltNPerV * 12.0f), 1e-6f);
  EXPECT_NEAR(duty[0], 0.5f, 0.001f) << "u_max is half the duty at 12 V";
}

TEST(StabiliserTest, BatteryVoltageIsClampedAndHysteretic) {
  Stabiliser s;
  s.setBatteryVoltage(0.0f);  // dead ADC
  EXPECT_FLOAT_EQ(s.dutyPerN(), 1.0f / (kLqrDriveForcePerVoltNPerV * Stabiliser::kMinBatteryV));
  s.setBatteryVoltage(std::nanf(""));
  EXPECT_FLOAT_EQ(s.dutyPerN(), 1.0f / (kLqrDriveForcePerVoltNPerV * Stabiliser::kMinBatteryV));
  s.setBatteryVoltage(40.0f);
  EXPECT_FLOAT_EQ(s.dutyPerN(), 1.0f / (kLqrDriveForcePerVoltNPerV * Stabiliser::kMaxBatteryV));
  s.setBatteryVoltage(12.0f);
  const float at12 = s.dutyPerN();
  s.setBatteryVoltage(12.04f);
  EXPECT_FLOAT_EQ(s.dutyPerN(), at12);
  s.setBatteryVoltage(11.9f, false);  // latched; the work waits for an allowed call
  EXPECT_FLOAT_EQ(s.dutyPerN(), at12);
  for (int call = 0; call < 6; ++call) {
    s.setBatteryVoltage(11.9f);  // the change, the force, the band, Newton steps from 12 V ...
    EXPECT_FLOAT_EQ(s.dutyPerN(), at12);
  }
  s.setBatteryVoltage(11.9f);  // ... the last one publishes the scale ...
  EXPECT_NEAR(s.dutyPerN(), 1.0f / (kLqrDriveForcePerVoltNPerV * 11.9f), 1e-5f * s.dutyPerN());
  for (int call = 0; call < 3; ++call) {
    s.setBatteryVoltage(11.9f);  // ... then the limit and the gains in three calls
  }
  const float x[4] = {0.02f, 0.0f, 0.0f, 0.0f};
  float duty[3];
  s.compute(x, duty);
  EXPECT_NEAR(duty[0], 217.254f * 0.02f / (kLqrDriveForcePerVoltNPerV * 11.9f), 1e-5f);
  s.setBatteryVoltage(10.5f);  // a jump: recomputed by division, at once
  EXPECT_FLOAT_EQ(s.dutyPerN(), 1.0f / (kLqrDriveForcePerVoltNPerV * 10.5f));
}

}  // namespace
}  // namespace robot
