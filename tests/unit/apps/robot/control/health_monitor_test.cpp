// tests/unit/apps/robot/control/health_monitor_test.cpp — the failsafes (docs/control.md,
// "Failsafes"): each detector trips on its fault within its stated latency, and does not trip
// on normal motion, on a wheel that spins free or coasts over a branch opening for the length
// of the opening, or on a body that settles at rest. Then the controller's reactions: fault
// code, bridges off, latch until Idle, a refused start.
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/control/health_monitor.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "apps/robot/control/motion_controller.hpp"

namespace robot {
namespace {

constexpr float kG = 9.80665f;
constexpr float kDt = 0.005f;
constexpr float kSlotS = 4.0f * kDt;           // one check of a kind every observer cycle
constexpr float kWheelCheckS = 3.0f * kSlotS;  // the encoder checks go round the three wheels
constexpr float kRadPerMps = 1.0f / 0.03f;

// The motion checks as the controller gives them, every kMotionSlot step (20 ms): wheels,
// corrected wheels (no tilt rate here: the same), their median, the previous duties.
struct MotionRig {
  HealthMonitor monitor;
  float wheel[3] = {0.0f, 0.0f, 0.0f};
  Real corrected[3] = {0.0f, 0.0f, 0.0f};
  Real duty[3] = {0.0f, 0.0f, 0.0f};
  Real distanceM = 0.0f;
  Real rampMps = 0.0f;

  // One check of the body moving at `speedMps` (all wheels roll with it unless overridden).
  ControlFault check(float speedMps) {
    distanceM += speedMps * kSlotS;
    rampMps = speedMps;
    for (uint8_t i = 0; i < 3; ++i) {
      corrected[i] = wheel[i];
    }
    Real sorted[3] = {corrected[0], corrected[1], corrected[2]};
    for (int a = 0; a < 3; ++a) {
      for (int b = a + 1; b < 3; ++b) {
        if (sorted[b] < sorted[a]) {
          const Real t = sorted[a];
          sorted[a] = sorted[b];
          sorted[b] = t;
        }
      }
    }
    HealthInputs in;
    in.wheelRadPerS = wheel;
    in.correctedRadPerS = corrected;
    in.correctedMedianRadPerS = sorted[1];
    in.dutyApplied = duty;
    in.rampSpeedMps = rampMps;
    in.distanceM = distanceM;
    in.active = true;
    return monitor.checkMotion(in);
  }
  void roll(float speedMps, float dutyEach) {
    for (uint8_t i = 0; i < 3; ++i) {
      wheel[i] = speedMps * kRadPerMps;
      duty[i] = dutyEach;
    }
  }
};

// Checks until a fault or `maxS`; the time it took (maxS + 1 if none).
float secondsToFault(MotionRig& rig, float speedMps, float maxS, ControlFault* fault,
                     const std::function<void(MotionRig&)>& perturb = nullptr) {
  for (float t = 0.0f; t < maxS; t += kSlotS) {
    if (perturb) {
      perturb(rig);
    }
    const ControlFault f = rig.check(speedMps);
    if (f != ControlFault::None) {
      *fault = f;
      return t + kSlotS;
    }
  }
  *fault = ControlFault::None;
  return maxS + 1.0f;
}

TEST(HealthMonitorTest, NormalMotionWithTiltDifferentialsNeverTrips) {
  MotionRig rig;
  ControlFault fault;
  int k = 0;
  // 0.2 m/s, duties of a dry sag (one wheel pushes, the others near 0 or slightly negative) and
  // encoder quantisation of one count per step on each wheel: 60 s.
  const float t = secondsToFault(rig, 0.2f, 60.0f, &fault, [&k](MotionRig& r) {
    r.roll(0.2f, 0.0f);
    r.duty[0] = 0.39f;
    r.duty[1] = -0.07f;
    r.duty[2] = -0.07f;
    r.wheel[k % 3] += 1.033f;
    ++k;
  });
  EXPECT_EQ(fault, ControlFault::None) << t;
}

TEST(HealthMonitorTest, AStalledDrivenEncoderTripsWithinQuarterOfASecond) {
  MotionRig rig;
  ControlFault fault;
  const float t = secondsToFault(rig, 0.2f, 2.0f, &fault, [](MotionRig& r) {
    r.roll(0.2f, 0.3f);
    r.wheel[1] = 0.0f;  // wheel 1's count holds
  });
  EXPECT_EQ(fault, ControlFault::EncoderStalled);
  EXPECT_EQ(rig.monitor.faultWheel(), 1);
  EXPECT_LE(t, 0.24f + 2.0f * kWheelCheckS) << "docs/control.md: 0.24 s";
  EXPECT_GE(t, 0.24f) << "debounced";
}

TEST(HealthMonitorTest, AStalledUndrivenEncoderTripsAfterTheOpeningLength) {
  // A wheel with hardly any duty may coast to a stop over an opening: the fault comes after
  // kEncoderConfirmM of travel (0.75 m: 3.75 s at 0.2 m/s), not before.
  MotionRig rig;
  ControlFault fault;
  const float t = secondsToFault(rig, 0.2f, 10.0f, &fault, [](MotionRig& r) {
    r.roll(0.2f, 0.02f);
    r.wheel[2] = 0.0f;
  });
  EXPECT_EQ(fault, ControlFault::EncoderStalled);
  EXPECT_EQ(rig.monitor.faultWheel(), 2);
  EXPECT_NEAR(t, 0.75f / 0.2f, 2.0f * kWheelCheckS) << "docs/control.md: 0.75 m";
}

TEST(HealthMonitorTest, AWheelOverAnOpeningDoesNotTrip) {
  // The widest opening (22 in, 0.56 m) at 0.15 m/s: 3.7 s with the wheel free of the wall.
  // Driven, it spins ahead of the body; undriven it coasts to a stop; with a small negative
  // duty (the dry sag's bottom wheels) or a larger one it turns backwards, following its duty.
  const float openingS = 0.56f / 0.15f;
  const float freeRadPerS[] = {18.0f, 0.0f, -3.6f, -7.8f};
  const float freeDuty[] = {0.35f, 0.0f, -0.07f, -0.15f};
  for (int c = 0; c < 4; ++c) {
    MotionRig rig;
    ControlFault fault;
    float elapsed = 0.0f;
    const float t = secondsToFault(rig, 0.15f, 8.0f, &fault, [&](MotionRig& r) {
      r.roll(0.15f, 0.1f);
      if (elapsed >= 1.0f && elapsed < 1.0f + openingS) {
        r.wheel[0] = freeRadPerS[c];
        r.duty[0] = freeDuty[c];
      }
      elapsed += kSlotS;
    });
    EXPECT_EQ(fault, ControlFault::None) << "case " << c << " at " << t;
  }
}

TEST(HealthMonitorTest, AReversedDrivenEncoderTripsWithinQuarterOfASecond) {
  MotionRig rig;
  ControlFault fault;
  const float t = secondsToFault(rig, 0.2f, 2.0f, &fault, [](MotionRig& r) {
    r.roll(0.2f, 0.3f);
    r.wheel[0] = -r.wheel[0];
  });
  EXPECT_EQ(fault, ControlFault::EncoderReversed);
  EXPECT_EQ(rig.monitor.faultWheel(), 0);
  EXPECT_LE(t, 0.24f + 2.0f * kWheelCheckS);
  EXPECT_GE(t, 0.24f) << "debounced";
}

TEST(HealthMonitorTest, AReversedEncoderOnABrakingWheelTripsAfterTheOpeningLength) {
  // Its duty against the motion: it could be a free wheel turning with its duty; the travel
  // decides.
  MotionRig rig;
  ControlFault fault;
  const float t = secondsToFault(rig, -0.2f, 10.0f, &fault, [](MotionRig& r) {
    r.roll(-0.2f, -0.3f);
    r.wheel[1] = -r.wheel[1];
    r.duty[1] = 0.05f;
  });
  EXPECT_EQ(fault, ControlFault::EncoderReversed) << "backwards too";
  EXPECT_NEAR(t, 0.75f / 0.2f, 2.0f * kWheelCheckS);
}

TEST(HealthMonitorTest, DrivenHardWithoutAnyWheelTurningIsAJam) {
  MotionRig rig;
  ControlFault fault;
  const float t = secondsToFault(rig, 0.2f, 5.0f, &fault, [](MotionRig& r) {
    r.roll(0.0f, 0.8f);  // the set-point says 0.2 m/s
  });
  EXPECT_EQ(fault, ControlFault::Jammed);
  EXPECT_NEAR(t, 1.02f, kWheelCheckS) << "docs/control.md: 1 s";
  // With the battery reading under its threshold the wheels stop for want of voltage: the
  // battery rule names that (after its own debounce), not the jam rule.
  MotionRig flat;
  const float wheels[3] = {0.0f, 0.0f, 0.0f};
  flat.monitor.checkRest(wheels, 0.0f, 0.0f, 0.0f);
  EXPECT_GT(secondsToFault(flat, 0.2f, 5.0f, &fault, [](MotionRig& r) { r.roll(0.0f, 0.8f); }),
            5.0f);
  // A start from rest with a moderate duty and a set-point still ramping is not one.
  MotionRig starting;
  EXPECT_GT(secondsToFault(starting, 0.2f, 5.0f, &fault, [](MotionRig& r) { r.roll(0.0f, 0.3f); }),
            5.0f);
}

// The rest checks, every kRestSlot step.
void rest(HealthMonitor& m, float seconds, Real phiRate, Real psiRate, float batteryV,
          float wheelRadPerS = 0.0f) {
  const float wheels[3] = {wheelRadPerS, wheelRadPerS, wheelRadPerS};
  for (float t = 0.0f; t < seconds; t += kSlotS) {
    m.checkRest(wheels, phiRate, psiRate, batteryV);
  }
}

TEST(HealthMonitorTest, AGyroRateAtAStandstillIsImplausibleAndRefusesAMove) {
  HealthMonitor m;
  const Real twentyDegPerS = 0.349f;
  rest(m, 1.0f, 0.0f, twentyDegPerS, 12.5f);
  EXPECT_EQ(m.refusal(), ControlFault::None) << "a 1.28-s window";
  rest(m, 0.3f, 0.0f, twentyDegPerS, 12.5f);
  EXPECT_EQ(m.refusal(), ControlFault::GyroBias);
  rest(m, 1.3f, 0.0f, 0.001f, 12.5f);
  EXPECT_EQ(m.refusal(), ControlFault::None) << "a quiet window clears it";
  // Moving wheels: no verdict (the body's rates are real then).
  HealthMonitor moving;
  rest(moving, 5.0f, twentyDegPerS, 0.0f, 12.5f, 6.7f);
  EXPECT_EQ(moving.refusal(), ControlFault::None);
  // A body settling on its arms swings through zero: 0.2 rad/s amplitude, no trip.
  HealthMonitor swinging;
  const float wheels[3] = {0.0f, 0.0f, 0.0f};
  for (int k = 0; k < 500; ++k) {
    const Real rate = (k / 14) % 2 == 0 ? 0.2f : -0.2f;  // 0.56-s period
    swinging.checkRest(wheels, rate, -rate, 12.5f);
  }
  EXPECT_EQ(swinging.refusal(), ControlFault::None);
}

TEST(HealthMonitorTest, BatteryLowIsDebouncedWithHysteresis) {
  HealthMonitor m;
  const float debounceS = 2.0f;  // docs/control.md
  rest(m, debounceS - 0.1f, 0.0f, 0.0f, 3.98f);
  EXPECT_FALSE(m.batteryLow()) << "2 s below first";
  rest(m, 0.2f, 0.0f, 0.0f, 3.98f);
  EXPECT_TRUE(m.batteryLow());
  EXPECT_EQ(m.refusal(), ControlFault::BatteryLow);
  rest(m, 10.0f, 0.0f, 0.0f, 10.8f);
  EXPECT_TRUE(m.batteryLow()) << "10.8 V is inside the hysteresis";
  rest(m, debounceS + 0.1f, 0.0f, 0.0f, 11.2f);
  EXPECT_FALSE(m.batteryLow());
  // Short dips (a load step) do not trip; a reading of 0 V does (robot::batteryReadingV gives
  // -1 for an ADC at 0, the open sense line); no reading (-1) decides nothing.
  HealthMonitor dips;
  for (int k = 0; k < 20; ++k) {
    rest(dips, 1.0f, 0.0f, 0.0f, 10.2f);
    rest(dips, 0.1f, 0.0f, 0.0f, 12.0f);
  }
  EXPECT_FALSE(dips.batteryLow());
  rest(dips, 10.0f, 0.0f, 0.0f, -1.0f);
  EXPECT_FALSE(dips.batteryLow());
  rest(dips, debounceS + 0.1f, 0.0f, 0.0f, 0.0f);
  EXPECT_TRUE(dips.batteryLow());
}

// ---- The controller's reactions --------------------------------------------------------------

ControlInputs restingInputs() {
  ControlInputs in;
  in.command = MotionCommand{MotionPhase::Idle, 0.0f, 0.0f, 0.0f};
  in.accelMps2[0] = 0.0f;
  in.accelMps2[1] = kG;
  in.accelMps2[2] = 0.0f;
  for (float& g : in.gyroRadPerS) {
    g = 0.0f;
  }
  in.imuFresh = true;
  for (float& w : in.wheelRadPerS) {
    w = 0.0f;
  }
  in.batteryV = 12.0f;
  in.batteryReadingV = 12.4f;
  return in;
}

void calibrate(MotionController& c, const ControlInputs& resting) {
  for (int k = 0; k < 4 * AttitudeObserver::kBiasCalibrationSlots + 4; ++k) {
    c.step(resting, kDt);
  }
  ASSERT_TRUE(c.observer().biasCalibrated());
}

TEST(FailsafeReactionTest, AStalledEncoderDisarmsLatchesAndIdleClearsIt) {
  MotionController c;
  ControlInputs in = restingInputs();
  calibrate(c, in);
  in.command = MotionCommand{MotionPhase::TrackSpeed, 0.2f, 0.0f, 0.0f};
  ControlOutputs out = c.step(in, kDt);
  ASSERT_TRUE(out.armBridges);
  // Rolling with the set-point, wheel 2's encoder dead.
  int steps = 0;
  do {
    const float w = static_cast<float>(c.rampedSpeedMps()) * kRadPerMps;
    in.wheelRadPerS[0] = w;
    in.wheelRadPerS[1] = w;
    in.wheelRadPerS[2] = 0.0f;
    out = c.step(in, kDt);
    ++steps;
  } while (out.fault == ControlFault::None && steps < 2000);
  EXPECT_EQ(out.fault, ControlFault::EncoderStalled);
  EXPECT_FALSE(out.armBridges);
  EXPECT_EQ(out.phase, MotionPhase::Idle);
  for (float d : out.duty) {
    EXPECT_EQ(d, 0.0f);
  }
  for (int k = 0; k < 100; ++k) {
    out = c.step(in, kDt);
  }
  EXPECT_EQ(out.fault, ControlFault::EncoderStalled) << "latched while the command stands";
  EXPECT_FALSE(out.armBridges);
  in.command = MotionCommand{MotionPhase::Idle, 0.0f, 0.0f, 0.0f};
  out = c.step(in, kDt);
  EXPECT_EQ(out.fault, ControlFault::None);
}

TEST(FailsafeReactionTest, TheImuLostInStraightMotionStopsAfterTheBound) {
  MotionController c;
  ControlInputs in = restingInputs();
  calibrate(c, in);
  in.command = MotionCommand{MotionPhase::TrackSpeed, 0.2f, 0.0f, 0.0f};
  c.step(in, kDt);
  in.imuFresh = false;
  ControlOutputs out;
  int steps = 0;
  do {
    out = c.step(in, kDt);
    ++steps;
  } while (out.fault == ControlFault::None && steps < 200);
  EXPECT_EQ(out.fault, ControlFault::ImuLost);
  EXPECT_NEAR(steps * kDt, 0.02f + 0.1f, 0.011f) << "stale after 20 ms, then imuLossFaultS";
  EXPECT_FALSE(out.armBridges);
}

TEST(FailsafeReactionTest, ALowBatteryRefusesAMoveAndStopsOneUnderWay) {
  MotionController c;
  ControlInputs in = restingInputs();
  calibrate(c, in);
  in.batteryReadingV = 9.8f;
  for (int k = 0; k < 500; ++k) {
    c.step(in, kDt);  // 2.5 s at rest: the monitor has decided
  }
  in.command = MotionCommand{MotionPhase::TrackSpeed, 0.2f, 0.0f, 0.0f};
  ControlOutputs out = c.step(in, kDt);
  EXPECT_FALSE(out.armBridges) << "refused";
  EXPECT_EQ(out.fault, ControlFault::BatteryLow);
  // Charged again: the same command starts (the wheels roll with the set-point).
  in.batteryReadingV = 12.4f;
  for (int k = 0; k < 500; ++k) {
    for (float& wheel : in.wheelRadPerS) {
      wheel = static_cast<float>(c.rampedSpeedMps()) * kRadPerMps;
    }
    out = c.step(in, kDt);
  }
  EXPECT_TRUE(out.armBridges);
  EXPECT_EQ(out.fault, ControlFault::None);
  // Sagging in motion: stopped within the debounce and latched.
  in.batteryReadingV = 3.98f;
  int steps = 0;
  do {
    const float w = static_cast<float>(c.rampedSpeedMps()) * kRadPerMps;
    for (float& wheel : in.wheelRadPerS) {
      wheel = w;
    }
    out = c.step(in, kDt);
    ++steps;
  } while (out.fault == ControlFault::None && steps < 2000);
  EXPECT_EQ(out.fault, ControlFault::BatteryLow);
  EXPECT_NEAR(steps * kDt, 2.0f, 2.0f * kSlotS) << "docs/control.md: 2 s";
  EXPECT_FALSE(out.armBridges);
  in.batteryReadingV = 12.4f;
  for (int k = 0; k < 500; ++k) {
    out = c.step(in, kDt);
  }
  EXPECT_EQ(out.fault, ControlFault::BatteryLow) << "no restart on its own";
  EXPECT_FALSE(out.armBridges);
}

TEST(FailsafeReactionTest, AGyroBiasFromBootRefusesTheFirstMove) {
  // 20 deg/s on z from power-on: the calibration never sees a quiet rate, and the rest check
  // calls the rate implausible; the command waits with the bridges off.
  MotionController c;
  ControlInputs in = restingInputs();
  in.gyroRadPerS[2] = 0.349f;
  in.command = MotionCommand{MotionPhase::TrackSpeed, 0.2f, 0.0f, 0.0f};
  ControlOutputs out;
  for (int k = 0; k < 2000; ++k) {  // 10 s, past the 3-s calibration bound
    out = c.step(in, kDt);
    ASSERT_FALSE(out.armBridges) << "step " << k;
  }
  EXPECT_EQ(out.fault, ControlFault::GyroBias);
}

}  // namespace
}  // namespace robot
