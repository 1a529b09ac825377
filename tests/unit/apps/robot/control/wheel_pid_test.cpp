// tests/unit/apps/robot/control/wheel_pid_test.cpp — the wheel speed PID on a first-order wheel
// model: step response, anti-windup after a long saturation at either limit and through either
// entry, bumpless track(), no derivative
// kick on set-point steps, output limits.
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/control/wheel_pid.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "apps/robot/control/float_math.hpp"

namespace robot {
namespace {

constexpr float kDt = 0.005f;

// The driven wheel at held load: omega' = (52 rad/s * duty - omega) / 0.12 s (no-load line of
// the 12 V gear motor, the robot's axial time constant; docs/control.md "Wheel PIDs").
struct Wheel {
  float omegaRadPerS = 0.0f;
  float loadDuty = 0.0f;  // a steady load expressed as duty lost
  void step(float duty) {
    omegaRadPerS += kDt * (52.0f * (duty - loadDuty) - omegaRadPerS) / 0.12f;
  }
};

TEST(WheelPidTest, StepResponseReachesTheSetPointWithoutSteadyError) {
  WheelPid pid;
  Wheel wheel;
  wheel.loadDuty = 0.1f;
  float peak = 0.0f;
  for (int k = 0; k < 400; ++k) {  // 2 s
    wheel.step(pid.update(10.0f, wheel.omegaRadPerS, 0.0f));
    peak = std::fmax(peak, wheel.omegaRadPerS);
    if (k == 100) {
      EXPECT_NEAR(wheel.omegaRadPerS, 10.0f, 1.5f) << "within 15 % after 0.5 s";
    }
  }
  EXPECT_NEAR(wheel.omegaRadPerS, 10.0f, 0.05f);
  EXPECT_LT(peak, 11.5f) << "overshoot below 15 %";
}

// Anti-windup at either limit, through either entry: update() (the turn) and updateDuty() (the
// straight phases, where the controller forms the error terms once for the three wheels).
struct WindupCase {
  float sign;      // +1: the wheel is held below a forward set-point; -1: above a reverse one
  bool dutyEntry;  // updateDuty() instead of update()
};

class WheelPidWindupTest : public ::testing::TestWithParam<WindupCase> {
 protected:
  // One step of the PID under test at set-point `setpoint`, returns the duty.
  float step(WheelPid& pid, float setpoint, float measured) const {
    if (!GetParam().dutyEntry) {
      return pid.update(setpoint, measured, 0.0f);
    }
    const PidErrorTerms terms = pid.errorTerms(setpoint, measured);
    return dutyToReal(pid.updateDuty(toDuty(terms.proportionalDuty), toDuty(terms.integralStepDuty),
                                     signOf(terms.errorRadPerS)));
  }

  // 5 s against a load the wheel cannot overcome at 0.3 duty (the bridge's limit, applied after
  // the PID), then the load goes: returns the peak speed in the set-point's direction; the
  // wheel is left as it ended. `limitDuty` is the PID's own output limit.
  float saturateThenRelease(float limitDuty, Wheel& wheel) {
    const float sign = GetParam().sign;
    WheelPidGains gains;
    gains.outputMaxDuty = limitDuty;
    gains.outputMinDuty = -limitDuty;
    pid_ = WheelPid(gains, kDt);
    wheel.loadDuty = 0.25f * sign;
    const float setpoint = 10.0f * sign;
    const auto bridge = [](float duty) { return std::fmin(0.3f, std::fmax(-0.3f, duty)); };
    for (int k = 0; k < 1000; ++k) {
      wheel.step(bridge(step(pid_, setpoint, wheel.omegaRadPerS)));
    }
    saturatedBeforeRelease_ = pid_.saturated();
    integralBeforeRelease_ = pid_.integralDuty();
    wheel.loadDuty = 0.0f;
    float peak = 0.0f;
    for (int k = 0; k < 600; ++k) {
      wheel.step(bridge(step(pid_, setpoint, wheel.omegaRadPerS)));
      peak = std::fmax(peak, wheel.omegaRadPerS * sign);
    }
    return peak;
  }

  WheelPid pid_;
  bool saturatedBeforeRelease_ = false;
  Real integralBeforeRelease_ = 0.0f;
};

TEST_P(WheelPidWindupTest, GivesNoOvershootAfterALongSaturation) {
  Wheel wheel;
  const float peak = saturateThenRelease(0.3f, wheel);
  EXPECT_TRUE(saturatedBeforeRelease_);
  EXPECT_LE(std::fabs(integralBeforeRelease_), 0.6f) << "the integrator did not wind up";
  EXPECT_LT(peak, 10.5f) << "no overshoot beyond 5 %";
  EXPECT_NEAR(wheel.omegaRadPerS, 10.0f * GetParam().sign, 0.1f);
}

TEST_P(WheelPidWindupTest, WithoutTheLimitTheSameRunOvershoots) {
  // The reference for the test above: the same PID given limits too wide to saturate, behind
  // the bridge's clamp that it does not know about, winds up and overshoots.
  Wheel wheel;
  EXPECT_GT(saturateThenRelease(10.0f, wheel), 12.0f);
}

INSTANTIATE_TEST_SUITE_P(BothLimitsBothEntries, WheelPidWindupTest,
                         ::testing::Values(WindupCase{1.0f, false}, WindupCase{-1.0f, false},
                                           WindupCase{1.0f, true}, WindupCase{-1.0f, true}));

TEST(WheelPidTest, OutputStaysWithinTheLimitsWithFeedForward) {
  WheelPidGains gains;
  gains.outputMaxDuty = 0.8f;
  gains.outputMinDuty = -0.6f;
  WheelPid pid(gains, kDt);
  EXPECT_FLOAT_EQ(pid.update(100.0f, 0.0f, 0.5f), 0.8f);
  EXPECT_FLOAT_EQ(pid.update(-100.0f, 0.0f, -0.5f), -0.6f);
  EXPECT_TRUE(pid.saturated());
}

TEST(WheelPidTest, TrackMakesTheNextOutputContinuous) {
  WheelPid pid;
  pid.track(0.37f, 12.0f, 8.0f, 0.05f);
  EXPECT_NEAR(pid.update(12.0f, 8.0f, 0.05f), 0.37f, 1e-6f);
  // And from a running state with a different feed-forward (an LQR correction that switches).
  Wheel wheel;
  for (int k = 0; k < 200; ++k) {
    wheel.step(pid.update(10.0f, wheel.omegaRadPerS, 0.1f));
  }
  const float before = pid.update(10.0f, wheel.omegaRadPerS, 0.1f);
  pid.track(before, 10.0f, wheel.omegaRadPerS, -0.2f);
  const float after = pid.update(10.0f, wheel.omegaRadPerS, -0.2f);
  EXPECT_NEAR(after, before, 1e-5f);
}

TEST(WheelPidTest, DerivativeActsOnTheMeasurementOnly) {
  WheelPidGains gains;
  gains.kpDutyPerRadPerS = 0.0f;
  gains.kiDutyPerRad = 0.0f;
  gains.kdDutyS2PerRad = 0.002f;
  gains.derivativeFilterS = 0.02f;
  WheelPid pid(gains, kDt);
  EXPECT_FLOAT_EQ(pid.update(0.0f, 5.0f, 0.0f), 0.0f);
  // A set-point step of 20 rad/s: no kick.
  EXPECT_FLOAT_EQ(pid.update(20.0f, 5.0f, 0.0f), 0.0f);
  // The measurement rising at 100 rad/s^2 (0.5 rad/s per step): the filtered derivative
  // settles at -kd * 100 = -0.2 duty.
  float out = 0.0f;
  float measured = 5.0f;
  for (int k = 0; k < 40; ++k) {
    measured += 0.5f;
    out = pid.update(20.0f, measured, 0.0f);
  }
  EXPECT_NEAR(out, -0.2f, 0.002f);
  // First step of the filter: (dt / tau) of the raw derivative.
  WheelPid fresh(gains, kDt);
  fresh.update(0.0f, 0.0f, 0.0f);
  EXPECT_NEAR(fresh.update(0.0f, 0.5f, 0.0f), -0.002f * 0.5f / 0.02f, 1e-6f);
}

TEST(WheelPidTest, ResetClearsTheIntegrator) {
  WheelPid pid;
  for (int k = 0; k < 50; ++k) {
    pid.update(5.0f, 0.0f, 0.0f);
  }
  EXPECT_GT(pid.integralDuty(), 0.0f);
  pid.reset();
  EXPECT_FLOAT_EQ(pid.integralDuty(), 0.0f);
}

}  // namespace
}  // namespace robot
