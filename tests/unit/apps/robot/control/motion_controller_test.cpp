// tests/unit/apps/robot/control/motion_controller_test.cpp — the phases of MotionCommand on
// synthetic sensor data: Idle, the ramped TrackSpeed, HoldStill, bumpless switching, the LQR
// path, a turn completed on a synthetic rotation, and the faults.
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/control/motion_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace robot {
namespace {

constexpr float kG = 9.80665f;
constexpr float kDt = 0.005f;
constexpr float kPi = 3.14159265f;

ControlInputs restingInputs() {
  ControlInputs in;
  in.command = MotionCommand{MotionPhase::Idle, 0.0f, 0.0f, 0.0f};
  in.accelMps2[0] = 0.0f;
  in.accelMps2[1] = kG;  // roll 90 deg: wheel 1 on top
  in.accelMps2[2] = 0.0f;
  for (float& g : in.gyroRadPerS) {
    g = 0.0f;
  }
  in.imuFresh = true;
  for (float& w : in.wheelRadPerS) {
    w = 0.0f;
  }
  in.batteryV = 12.0f;
  return in;
}

// Idle at rest until the gyro's start-up calibration is complete (the first move waits for it).
void calibrate(MotionController& c, const ControlInputs& resting) {
  for (int k = 0; k < 4 * AttitudeObserver::kBiasCalibrationSlots + 4; ++k) {
    c.step(resting, kDt);
  }
  ASSERT_TRUE(c.observer().biasCalibrated());
}

TEST(MotionControllerTest, IdleDisarmsWithZeroDuty) {
  MotionController c;
  const ControlOutputs out = c.step(restingInputs(), kDt);
  EXPECT_FALSE(out.armBridges);
  EXPECT_EQ(out.phase, MotionPhase::Idle);
  EXPECT_EQ(out.fault, ControlFault::None);
  for (float d : out.duty) {
    EXPECT_FLOAT_EQ(d, 0.0f);
  }
}

TEST(MotionControllerTest, TrackSpeedRampsTheSetPointAndStartsFromZeroDuty) {
  MotionController c;
  ControlInputs in = restingInputs();
  calibrate(c, in);
  in.command = MotionCommand{MotionPhase::TrackSpeed, 0.3f, 0.0f, 0.0f};
  ControlOutputs out = c.step(in, kDt);
  EXPECT_TRUE(out.armBridges);
  EXPECT_EQ(out.phase, MotionPhase::TrackSpeed);
  EXPECT_TRUE(out.stabiliserActive);
  for (float d : out.duty) {
    EXPECT_LT(std::fabs(d), 0.01f) << "bumpless from the disarmed bridges";
  }
  for (int k = 1; k < 200; ++k) {
    out = c.step(in, kDt);
  }
  EXPECT_NEAR(c.rampedSpeedMps(), 0.2f, 0.002f) << "0.2 m/s^2";
  // Wheels held at rest: the PIDs push forward, equally (no tilt). (Held so for 1 s more, the
  // jam failsafe would stop them: HealthMonitorTest.)
  EXPECT_GT(out.duty[0], 0.2f);
  EXPECT_NEAR(out.duty[1], out.duty[0], 1e-4f);
  EXPECT_NEAR(out.duty[2], out.duty[0], 1e-4f);
  for (int k = 0; k < 200; ++k) {
    for (float& w : in.wheelRadPerS) {
      w = static_cast<float>(c.rampedSpeedMps()) / 0.03f;  // now rolling with the set-point
    }
    out = c.step(in, kDt);
  }
  EXPECT_EQ(out.fault, ControlFault::None);
  EXPECT_FLOAT_EQ(c.rampedSpeedMps(), 0.3f);
}

TEST(MotionControllerTest, TiltGivesZeroSumLqrCorrections) {
  MotionController c;
  ControlInputs in = restingInputs();
  calibrate(c, in);
  in.command = MotionCommand{MotionPhase::HoldStill, 0.0f, 0.0f, 0.0f};
  // phi = 3 deg at roll 90 is seen in accel x: f_x = g sin(phi) (pitch = phi).
  in.accelMps2[0] = kG * std::sin(3.0f * kPi / 180.0f);
  in.accelMps2[1] = kG * std::cos(3.0f * kPi / 180.0f);
  ControlOutputs out = c.step(in, kDt);
  for (int k = 0; k < 600; ++k) {  // the complementary filter converges (tau 0.5 s)
    out = c.step(in, kDt);
  }
  EXPECT_NEAR(c.observer().phiRad(), 3.0f * kPi / 180.0f, 0.001f);
  EXPECT_EQ(out.phase, MotionPhase::HoldStill);
  EXPECT_TRUE(out.stabiliserActive);
  // u1 = -K11 phi = +11.4 N, u2 = u3 = -5.7 N; at 12 V that is +0.40 / -0.20 duty (plus the
  // PIDs, which see no speed error).
  EXPECT_NEAR(c.stabiliser().forceN(0), 217.254f * 3.0f * kPi / 180.0f, 0.5f);
  EXPECT_GT(out.duty[0], 0.3f);
  EXPECT_LT(out.duty[1], -0.15f);
  EXPECT_NEAR(out.duty[0] + out.duty[1] + out.duty[2], 0.0f, 0.02f);
}

TEST(MotionControllerTest, ALostWheelIsHeldNearTheBodySpeedAndTheOthersTakeItsMoment) {
  MotionController c;
  ControlInputs in = restingInputs();
  calibrate(c, in);
  in.command = MotionCommand{MotionPhase::TrackSpeed, 0.15f, 0.0f, 0.0f};
  // phi = 3 deg (seen in accel x at roll 90): the LQR asks wheel 1 for +11 N, 2 and 3 for -5.7.
  in.accelMps2[0] = kG * std::sin(3.0f * kPi / 180.0f);
  in.accelMps2[1] = kG * std::cos(3.0f * kPi / 180.0f);
  ControlOutputs out = c.step(in, kDt);
  for (int k = 0; k < 600; ++k) {
    for (float& w : in.wheelRadPerS) {
      w = static_cast<float>(c.rampedSpeedMps()) / 0.03f;
    }
    out = c.step(in, kDt);
  }
  ASSERT_FLOAT_EQ(c.rampedSpeedMps(), 0.15f);
  ASSERT_EQ(c.observer().lostWheel(), AttitudeObserver::kNoWheel);
  // Wheel 3 over an opening runs off toward its backward no-load speed, the body surges to
  // 0.3 m/s.
  in.wheelRadPerS[0] = 0.3f / 0.03f;
  in.wheelRadPerS[1] = 0.3f / 0.03f;
  in.wheelRadPerS[2] = 2.0f;
  c.step(in, kDt);
  EXPECT_EQ(c.observer().lostWheel(), AttitudeObserver::kNoWheel);
  int steps = 1;
  while (c.observer().lostWheel() == AttitudeObserver::kNoWheel && steps < 10) {
    c.step(in, kDt);
    ++steps;
  }
  ASSERT_EQ(c.observer().lostWheel(), 2U);
  EXPECT_LE(steps, 3) << "lost within 15 ms";
  const float integral[3] = {static_cast<float>(c.pid(0).integralDuty()),
                             static_cast<float>(c.pid(1).integralDuty()),
                             static_cast<float>(c.pid(2).integralDuty())};
  for (int k = 0; k < 40; ++k) {
    out = c.step(in, kDt);
  }
  ASSERT_EQ(c.observer().lostWheel(), 2U);
  EXPECT_NEAR(c.observer().speedMps(), 0.3f, 1e-4f);
  // The lost wheel: within 0.1 of the no-load duty of the body's speed (0.3 m/s at 12 V).
  const float freeDuty = 0.3f / 0.03f * 0.2308f / 12.0f;
  EXPECT_LE(std::fabs(out.duty[2] - freeDuty), 0.1f + 1e-6f);
  // The speed loop is held: no integrator moves, although the body is 0.15 m/s too fast.
  for (uint8_t i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(static_cast<float>(c.pid(i).integralDuty()), integral[i]) << int(i);
  }
  // The other two: free duty + their correction less the lost wheel's (the same tilt moments
  // without it): wheel 1 +11.4 + 5.7 N, wheel 2 -5.7 + 5.7 = 0 N, about the no-load duty of
  // the body's 0.3 m/s.
  const float dutyPerN = static_cast<float>(c.stabiliser().dutyPerN());
  const float lqr0 = static_cast<float>(c.stabiliser().forceN(0)) * dutyPerN;
  const float lqr2 = static_cast<float>(c.stabiliser().forceN(2)) * dutyPerN;
  EXPECT_GT(lqr0, 0.3f);
  const float lqr1 = static_cast<float>(c.stabiliser().forceN(1)) * dutyPerN;
  EXPECT_NEAR(out.duty[0], freeDuty + integral[0] + lqr0 - lqr2, 1e-4f);
  EXPECT_NEAR(out.duty[1], freeDuty + integral[1] + lqr1 - lqr2, 1e-4f);
  // Back on the wall: the speed loop takes over again after 50 ms.
  in.wheelRadPerS[2] = 0.3f / 0.03f;
  for (int k = 0; k < 10; ++k) {
    out = c.step(in, kDt);
  }
  EXPECT_EQ(c.observer().lostWheel(), AttitudeObserver::kNoWheel);
  out = c.step(in, kDt);
  EXPECT_LT(static_cast<float>(c.pid(0).integralDuty()), integral[0]) << "0.15 m/s too fast";
}

TEST(MotionControllerTest, SwitchingPhasesIsBumpless) {
  MotionController c;
  ControlInputs in = restingInputs();
  calibrate(c, in);
  in.command = MotionCommand{MotionPhase::TrackSpeed, 0.3f, 0.0f, 0.0f};
  ControlOutputs out = c.step(in, kDt);
  for (int k = 0; k < 300; ++k) {
    for (float& w : in.wheelRadPerS) {
      w = c.rampedSpeedMps() / 0.03f * 0.9f;  // the wheels lag behind
    }
    out = c.step(in, kDt);
  }
  const float before = out.duty[0];
  in.command = MotionCommand{MotionPhase::HoldStill, 0.0f, 0.0f, 0.0f};
  out = c.step(in, kDt);
  EXPECT_NEAR(out.duty[0], before, 0.01f) << "HoldStill takes over the duty";
  EXPECT_GT(c.rampedSpeedMps(), 0.29f) << "and ramps the speed down from where it was";
  const float beforeTurn = out.duty[1];
  in.command = MotionCommand{MotionPhase::Turn, 0.15f, 0.5f * kPi, 0.5f * kPi};
  out = c.step(in, kDt);
  EXPECT_EQ(out.phase, MotionPhase::Turn);
  EXPECT_NEAR(out.duty[1], beforeTurn, 0.02f) << "Turn takes over the duty";
}

TEST(MotionControllerTest, TheLostContactReactionRunsOnlyFastAndWithALargeMomentToHold) {
  // The body runs 0.05 m/s too fast with one wheel free. The tilt-first reaction holds the
  // speed loop (its integrators stay) only at 0.12 m/s or more and while the LQR's corrections
  // spread by more than 0.3 duty (phi = 3 deg: about 0.5, as a dry pipe's pendulum sag asks);
  // otherwise the speed loop goes on, on the other two wheels' speed, and slows the body.
  struct Case {
    float setMps;
    float phiDeg;
    bool held;
  };
  for (const Case& k :
       {Case{0.05f, 3.0f, false}, Case{0.15f, 3.0f, true}, Case{0.15f, 0.0f, false}}) {
    MotionController c;
    ControlInputs in = restingInputs();
    calibrate(c, in);
    in.command = MotionCommand{MotionPhase::TrackSpeed, k.setMps, 0.0f, 0.0f};
    in.accelMps2[0] = kG * std::sin(k.phiDeg * kPi / 180.0f);
    in.accelMps2[1] = kG * std::cos(k.phiDeg * kPi / 180.0f);
    c.step(in, kDt);
    for (int n = 0; n < 600; ++n) {
      for (float& w : in.wheelRadPerS) {
        w = static_cast<float>(c.rampedSpeedMps()) / 0.03f;
      }
      c.step(in, kDt);
    }
    in.wheelRadPerS[0] = (k.setMps + 0.05f) / 0.03f;
    in.wheelRadPerS[1] = (k.setMps + 0.05f) / 0.03f;
    in.wheelRadPerS[2] = (k.setMps + 0.05f) / 0.03f + 5.0f;  // spinning ahead, free
    for (int n = 0; n < 5; ++n) {
      c.step(in, kDt);
    }
    ASSERT_EQ(c.observer().lostWheel(), 2U) << k.setMps << " " << k.phiDeg;
    const float before = static_cast<float>(c.pid(0).integralDuty());
    for (int n = 0; n < 20; ++n) {
      c.step(in, kDt);
    }
    const float after = static_cast<float>(c.pid(0).integralDuty());
    if (k.held) {
      EXPECT_FLOAT_EQ(after, before) << "held at " << k.setMps << " m/s, " << k.phiDeg << " deg";
    } else {
      EXPECT_LT(after, before) << "the speed loop slows the body at " << k.setMps << " m/s, "
                               << k.phiDeg << " deg";
    }
  }
}

TEST(MotionControllerTest, HoldStillHoldsThePlaceWhenOneWheelTurnsFree) {
  // Held above a tee's opening: two wheels creep forward with the body at 3 mm/s while the
  // free one turns backwards, as the encoders see it at 200 Hz (one count a step is 1.03
  // rad/s): the two a count every 10 steps, the free one every 5. The mean of the wheels says
  // "still", and so does the median of their speeds most steps.
  constexpr float kCountRadPerS = 1.03f;
  MotionController c;
  ControlInputs in = restingInputs();
  calibrate(c, in);
  in.command = MotionCommand{MotionPhase::HoldStill, 0.0f, 0.0f, 0.0f};
  c.step(in, kDt);
  for (int k = 0; k < 400; ++k) {  // 2 s
    in.wheelRadPerS[0] = k % 10 == 0 ? kCountRadPerS : 0.0f;
    in.wheelRadPerS[1] = k % 10 == 5 ? kCountRadPerS : 0.0f;
    in.wheelRadPerS[2] = k % 5 == 0 ? -kCountRadPerS : 0.0f;
    c.step(in, kDt);
  }
  EXPECT_NEAR(c.observer().speedMps(), 0.0f, 0.01f) << "what the mean of the wheels says";
  EXPECT_LT(c.rampedSpeedMps(), -0.004f) << "HoldStill drives the body back to its place";
  EXPECT_GE(c.rampedSpeedMps(), -0.02f) << "slowly";
}

TEST(MotionControllerTest, AFreeWheelAtSlowSpeedKeepsTheIntegratorsEqualAndItsDutyNearTheBody) {
  // Passing beneath a node at 3 cm/s with wheel 2 over the opening, spinning free, while the
  // body rocks (a tilt rate the LQR answers with large corrections): the free wheel's duty stays
  // within lostWheelDutyMargin of the body's no-load duty, and the three integrators stay equal
  // (a wheel at its limit holds all three; the free wheel's own limit does not stop its own).
  MotionController c;
  ControlInputs in = restingInputs();
  calibrate(c, in);
  in.command = MotionCommand{MotionPhase::TrackSpeed, 0.03f, 0.0f, 0.0f};
  ControlOutputs out = c.step(in, kDt);
  for (int k = 0; k < 400; ++k) {  // 2 s
    in.wheelRadPerS[0] = 0.5f;     // the body held back (the flow): the integrators wind up
    in.wheelRadPerS[1] = 0.5f;
    in.wheelRadPerS[2] = 25.0f;
    in.gyroRadPerS[1] = (k / 40) % 2 == 0 ? 1.5f : -1.5f;  // rocking: the LQR at its limits
    out = c.step(in, kDt);
  }
  ASSERT_EQ(c.observer().lostWheel(), 2U);
  EXPECT_NEAR(out.duty[2], 0.015f * 0.2308f / 12.0f / 0.03f, 0.1f + 1e-3f) << "near the body's";
  EXPECT_FLOAT_EQ(c.pid(0).integralDuty(), c.pid(1).integralDuty());
  EXPECT_FLOAT_EQ(c.pid(0).integralDuty(), c.pid(2).integralDuty());
}

TEST(MotionControllerTest, StaleImuTurnsTheLqrOffButKeepsDriving) {
  MotionController c;
  ControlInputs in = restingInputs();
  calibrate(c, in);
  in.command = MotionCommand{MotionPhase::TrackSpeed, 0.2f, 0.0f, 0.0f};
  c.step(in, kDt);
  in.imuFresh = false;
  ControlOutputs out;
  for (int k = 0; k < 10; ++k) {
    out = c.step(in, kDt);
  }
  EXPECT_TRUE(out.armBridges);
  EXPECT_FALSE(out.stabiliserActive);
  EXPECT_NE(out.observerHealth & observer_health::kImuStale, 0);
  EXPECT_EQ(out.fault, ControlFault::None);
}

// A turn to the right (azimuth +90 deg) with wheel 1 on top: the pipe turns about -y of B.
// The synthetic body follows the pipe: it rotates at v / R while the wheels roll at v.
TEST(MotionControllerTest, TurnCompletesOnTheRotationAndReturnsToTrackSpeed) {
  MotionControllerConfig config;
  MotionController c(config);
  c.setTurnGeometry(0.1778f, 0.5334f);
  ControlInputs in = restingInputs();
  calibrate(c, in);
  const float v = 0.15f;
  for (float& w : in.wheelRadPerS) {
    w = v / 0.03f;
  }
  in.command = MotionCommand{MotionPhase::Turn, v, 0.5f * kPi, 0.5f * kPi};
  ControlOutputs out = c.step(in, kDt);
  EXPECT_EQ(out.phase, MotionPhase::Turn);
  const float plannedS = 0.5f * kPi * 0.5334f / v;  // 5.6 s
  EXPECT_NEAR(c.turnTimeoutS(), 2.0f * plannedS + 3.0f, 0.01f);
  int steps = 0;
  float worstDifferential = 0.0f;
  while (out.phase == MotionPhase::Turn && steps < 4000) {
    in.gyroRadPerS[1] = -v / 0.5334f;
    out = c.step(in, kDt);
    // Wheel 2 (gamma 120 deg) and 3 differ for a turn about y.
    worstDifferential = std::fmax(worstDifferential, std::fabs(out.duty[1] - out.duty[2]));
    ++steps;
  }
  EXPECT_EQ(out.phase, MotionPhase::TrackSpeed);
  EXPECT_TRUE(out.turnComplete);
  EXPECT_EQ(out.fault, ControlFault::None);
  EXPECT_NEAR(steps * kDt, plannedS, 0.3f);
  EXPECT_NEAR(c.turnRotationRad(), 0.5f * kPi, 5.0f * kPi / 180.0f);
  EXPECT_GT(worstDifferential, 0.02f);
  // The tilt is re-referenced to the new pipe: nothing left to correct.
  EXPECT_LT(std::fabs(c.observer().psiRad()), 3.0f * kPi / 180.0f);
  in.gyroRadPerS[1] = 0.0f;
  out = c.step(in, kDt);
  EXPECT_EQ(out.phase, MotionPhase::TrackSpeed) << "the Turn command does not restart the turn";
  EXPECT_TRUE(out.armBridges);
}

// One step of `c` at rest, then the inputs of the wheels rolling at 0.15 m/s with `command`.
ControlInputs rollingInto(MotionController& c, const MotionCommand& command) {
  ControlInputs in = restingInputs();
  calibrate(c, in);
  for (float& w : in.wheelRadPerS) {
    w = 0.15f / 0.03f;
  }
  in.command = command;
  return in;
}

TEST(MotionControllerTest, TurnWheelSetPointsFollowTheRobotModelDifferential) {
  // Azimuth 0 (up) with wheel 1 on top (roll 90): the turn axis is +z of B, and wheel 1 (on the
  // inside of the turn) must roll slower: v1 = v - R_c omega_z.
  MotionController c;
  ControlInputs in = rollingInto(c, MotionCommand{MotionPhase::Turn, 0.15f, 0.5f * kPi, 0.0f});
  ControlOutputs out = c.step(in, kDt);
  for (int k = 0; k < 200; ++k) {
    in.gyroRadPerS[2] = 0.15f / 0.5334f;
    out = c.step(in, kDt);
  }
  EXPECT_EQ(out.phase, MotionPhase::Turn);
  EXPECT_LT(out.duty[0], out.duty[1]);
  EXPECT_NEAR(out.duty[1], out.duty[2], 1e-3f);
  EXPECT_GT(c.turnRotationRad(), 0.2f);
}

// The turn about +z (azimuth 0, wheel 1 on top) with the body tilting about y, across the turn
// axis: the pipe does not turn that way, so the wheels 2 and 3 (which make rotation about y)
// get a differential that turns the tilt back, of the opposite sign for the opposite tilt.
TEST(MotionControllerTest, TurnSteersATiltAcrossTheTurnAxisBack) {
  auto differentialAfterTilt = [](float tiltRateYRadPerS) {
    MotionController c;
    ControlInputs in = rollingInto(c, MotionCommand{MotionPhase::Turn, 0.15f, 0.5f * kPi, 0.0f});
    ControlOutputs out = c.step(in, kDt);
    for (int k = 0; k < 100; ++k) {
      in.gyroRadPerS[1] = tiltRateYRadPerS;
      in.gyroRadPerS[2] = 0.15f / 0.5334f;
      out = c.step(in, kDt);
    }
    EXPECT_EQ(out.phase, MotionPhase::Turn);
    return out.duty[1] - out.duty[2];
  };
  const float none = differentialAfterTilt(0.0f);
  const float positive = differentialAfterTilt(0.1f);
  const float negative = differentialAfterTilt(-0.1f);
  EXPECT_NEAR(none, 0.0f, 1e-3f);
  EXPECT_LT(positive, -0.01f) << "psi > 0 is turned back by rotating about -y";
  EXPECT_GT(negative, 0.01f);
}

TEST(MotionControllerTest, TurnThatCannotCompleteFaultsAfterItsBoundAndIdleClearsIt) {
  MotionController c;
  ControlInputs in =
      rollingInto(c, MotionCommand{MotionPhase::Turn, 0.15f, 0.25f * kPi, -0.5f * kPi});
  ControlOutputs out = c.step(in, kDt);
  const float bound = c.turnTimeoutS();
  int steps = 1;
  while (out.fault == ControlFault::None && steps < 10000) {
    // The body follows the pipe (about +y for a left turn) but stops 8 deg short: within the
    // divergence bound of the plan, never within the 5-deg completion tolerance.
    const bool short8 = c.turnRotationRad() < 0.25f * kPi - 8.0f * kPi / 180.0f;
    in.gyroRadPerS[1] = short8 ? 0.15f / 0.5334f : 0.0f;
    out = c.step(in, kDt);
    ++steps;
  }
  EXPECT_EQ(out.fault, ControlFault::TurnTimeout);
  EXPECT_NEAR(steps * kDt, bound, 0.02f);
  EXPECT_FALSE(out.armBridges);
  EXPECT_EQ(out.phase, MotionPhase::Idle);
  for (float d : out.duty) {
    EXPECT_FLOAT_EQ(d, 0.0f);
  }
  in.command.phase = MotionPhase::TrackSpeed;
  out = c.step(in, kDt);
  EXPECT_EQ(out.fault, ControlFault::TurnTimeout) << "latched";
  EXPECT_FALSE(out.armBridges);
  in.command.phase = MotionPhase::Idle;
  out = c.step(in, kDt);
  EXPECT_EQ(out.fault, ControlFault::None);
  in.command.phase = MotionPhase::TrackSpeed;
  out = c.step(in, kDt);
  EXPECT_TRUE(out.armBridges);
}

// A turn up (azimuth 0 with wheel 1 on top: about the transverse axis) holds the observer's
// pitch to the gyro; however the turn ends, the accelerometer is fused again: completed (the
// synthetic test above), left for another phase, or faulted while the command stays Turn.
TEST(MotionControllerTest, ATurnUpHoldsThePitchUntilItEndsAnyWay) {
  {
    MotionController c;
    ControlInputs in = rollingInto(c, MotionCommand{MotionPhase::Turn, 0.15f, 0.25f * kPi, 0.0f});
    c.step(in, kDt);
    EXPECT_TRUE(c.observer().pitchHeld());
    in.command.phase = MotionPhase::TrackSpeed;
    c.step(in, kDt);
    EXPECT_FALSE(c.observer().pitchHeld()) << "left for phase 1";
  }
  {
    MotionController c;
    ControlInputs in = rollingInto(c, MotionCommand{MotionPhase::Turn, 0.15f, 0.25f * kPi, 0.0f});
    ControlOutputs out = c.step(in, kDt);
    for (int k = 0; k < 10000 && out.fault == ControlFault::None; ++k) {
      out = c.step(in, kDt);  // no rotation: the turn diverges from its plan
    }
    ASSERT_EQ(out.fault, ControlFault::TurnDiverged);
    EXPECT_FALSE(c.observer().pitchHeld()) << "faulted, the command still Turn";
  }
  {
    MotionController c;  // a horizontal turn (left, wheel 1 on top) keeps the fusion
    ControlInputs in =
        rollingInto(c, MotionCommand{MotionPhase::Turn, 0.15f, 0.25f * kPi, -0.5f * kPi});
    c.step(in, kDt);
    EXPECT_FALSE(c.observer().pitchHeld());
  }
}

// The geometry of a fitting applies from the next turn; a new command with the phase running
// (commandIsNew) starts the turn generator again, with the new geometry.
TEST(MotionControllerTest, ANewTurnCommandRestartsTheTurnOnTheNextFittingsGeometry) {
  MotionController c;
  ControlInputs in =
      rollingInto(c, MotionCommand{MotionPhase::Turn, 0.15f, 0.5f * kPi, -0.5f * kPi});
  for (int k = 0; k < 100; ++k) {
    c.step(in, kDt);
  }
  const float bend14 = 2.0f * 0.5f * kPi * 0.5334f / 0.15f + 3.0f;
  EXPECT_NEAR(c.turnTimeoutS(), bend14, 1e-3f);
  EXPECT_NEAR(c.turnElapsedS(), 100 * kDt, 1e-4f);
  c.setTurnGeometry(0.1143f, 0.1715f);  // a 9-in tee branch
  c.step(in, kDt);
  EXPECT_NEAR(c.turnTimeoutS(), bend14, 1e-3f) << "the turn under way keeps its geometry";
  EXPECT_NEAR(c.turnElapsedS(), 101 * kDt, 1e-4f) << "the same command does not restart it";
  c.commandIsNew();
  const ControlOutputs out = c.step(in, kDt);
  EXPECT_EQ(out.phase, MotionPhase::Turn);
  EXPECT_NEAR(c.turnElapsedS(), kDt, 1e-4f) << "restarted";
  EXPECT_NEAR(c.turnTimeoutS(), 2.0f * 0.5f * kPi * 0.1715f / 0.15f + 3.0f, 1e-3f);
}

// The gyro sees no rotation while the wheels roll through the fitting (a frozen IMU that still
// answers, or a body that slides): the rotation feedback would turn the body into the wall, so
// the turn stops once the plan is 10 deg ahead, 0.62 s into the 1.5-D bend at 0.15 m/s.
TEST(MotionControllerTest, ATurnTheGyroDoesNotSeeDivergesAndStops) {
  MotionController c;
  ControlInputs in =
      rollingInto(c, MotionCommand{MotionPhase::Turn, 0.15f, 0.5f * kPi, -0.5f * kPi});
  ControlOutputs out = c.step(in, kDt);
  int steps = 1;
  while (out.fault == ControlFault::None && steps < 2000) {
    out = c.step(in, kDt);
    ++steps;
  }
  EXPECT_EQ(out.fault, ControlFault::TurnDiverged);
  EXPECT_NEAR(steps * kDt, 10.0f * kPi / 180.0f * 0.5334f / 0.15f, 0.05f);
  EXPECT_FALSE(out.armBridges);
}

TEST(MotionControllerTest, LosingTheImuDuringATurnFaults) {
  MotionController c;
  ControlInputs in = restingInputs();
  calibrate(c, in);
  in.command = MotionCommand{MotionPhase::Turn, 0.15f, 0.5f * kPi, 0.0f};
  c.step(in, kDt);
  in.imuFresh = false;
  ControlOutputs out;
  int steps = 0;
  do {
    out = c.step(in, kDt);
    ++steps;
  } while (out.fault == ControlFault::None && steps < 200);
  EXPECT_EQ(out.fault, ControlFault::ImuLost);
  EXPECT_NEAR(steps * kDt, 0.02f + 0.1f, 0.011f);
  EXPECT_FALSE(out.armBridges);
}

TEST(MotionControllerTest, TheFirstMoveWaitsForTheGyroCalibrationAndLearnsTheBias) {
  MotionController c;
  ControlInputs in = restingInputs();
  in.gyroRadPerS[1] = 0.01f;  // 0.57 deg/s of bias about y and -0.29 about z
  in.gyroRadPerS[2] = -0.005f;
  in.command = MotionCommand{MotionPhase::TrackSpeed, 0.3f, 0.0f, 0.0f};
  int stillSteps = 0;
  ControlOutputs out = c.step(in, kDt);
  while (out.phase == MotionPhase::Idle && stillSteps < 1000) {
    EXPECT_FALSE(out.armBridges);
    ++stillSteps;
    out = c.step(in, kDt);
  }
  // Still, bridges off, for 64 slots of 4 steps (1.28 s), then it drives with the bias known.
  EXPECT_GE(stillSteps, 4 * AttitudeObserver::kBiasCalibrationSlots - 4);
  EXPECT_LE(stillSteps, 4 * AttitudeObserver::kBiasCalibrationSlots + 4);
  EXPECT_EQ(out.phase, MotionPhase::TrackSpeed);
  EXPECT_NEAR(c.observer().gyroBiasYRadPerS(), 0.01f, 1e-6f);
  EXPECT_NEAR(c.observer().gyroBiasZRadPerS(), -0.005f, 1e-6f);
}

TEST(MotionControllerTest, ARobotThatCannotStandStillGoesAfterTheCalibrationBound) {
  MotionController c;
  ControlInputs in = restingInputs();
  for (float& w : in.wheelRadPerS) {
    w = 2.0f;  // pushed along by the flow: never stopped, never calibrated
  }
  in.command = MotionCommand{MotionPhase::TrackSpeed, 0.3f, 0.0f, 0.0f};
  int stillSteps = 0;
  ControlOutputs out = c.step(in, kDt);
  while (out.phase == MotionPhase::Idle && stillSteps < 2000) {
    ++stillSteps;
    out = c.step(in, kDt);
  }
  EXPECT_FALSE(c.observer().biasCalibrated());
  EXPECT_EQ(stillSteps, 600) << "calibrationWaitS = 3 s at 5 ms";
  EXPECT_EQ(out.phase, MotionPhase::TrackSpeed);
}

TEST(MotionControllerTest, TheBiasIsLearntInStraightMotionOnlyOnceTheTiltHasSettled) {
  MotionController c;
  ControlInputs in = restingInputs();
  calibrate(c, in);
  // Driving at a steady speed, level, while the bias drifts by 0.01 rad/s.
  in.command = MotionCommand{MotionPhase::TrackSpeed, 0.15f, 0.0f, 0.0f};
  for (float& w : in.wheelRadPerS) {
    w = 0.15f / 0.03f;
  }
  in.gyroRadPerS[1] = 0.01f;
  for (int k = 0; k < 3 * 200 - 10; ++k) {
    c.step(in, kDt);
  }
  EXPECT_FLOAT_EQ(c.observer().gyroBiasYRadPerS(), 0.0f) << "not in the first 3 s";
  for (int k = 0; k < 60 * 200; ++k) {
    c.step(in, kDt);
  }
  // One 60-s time constant: 63 % of the drift learnt.
  EXPECT_NEAR(c.observer().gyroBiasYRadPerS(), 0.0063f, 0.0005f);
  in.command = MotionCommand{MotionPhase::Turn, 0.15f, 0.5f * kPi, 0.5f * kPi};
  const float beforeTurn = c.observer().gyroBiasYRadPerS();
  for (int k = 0; k < 200; ++k) {
    c.step(in, kDt);
  }
  EXPECT_FLOAT_EQ(c.observer().gyroBiasYRadPerS(), beforeTurn) << "never in a fitting";
}

}  // namespace
}  // namespace robot
