// apps/robot/control/health_monitor.hpp — the controller's failsafe checks (ArduPilot-style):
// encoders stalled or reversed against the other wheels and the duty, the robot not moving
// although driven, a gyro rate no resting body can have, the battery below its threshold.
// docs/control.md, "Failsafes".
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/robot/control/float_math.hpp"
#include "apps/robot/control/scalar.hpp"

namespace robot {

/// Why the controller stopped on its own or refuses to move: the `fault=` field of the devices
/// line (its number). Latched until the command goes to Idle, except a refusal (below).
enum class ControlFault : uint8_t {
  None = 0,
  TurnTimeout = 1,      ///< the turn did not reach its rotation within the time bound
  ImuLost = 2,          ///< no usable IMU sample for longer than imuLossFaultS while active
  EncoderStalled = 3,   ///< a driven wheel's encoder shows no counts while the body moves
  EncoderReversed = 4,  ///< a wheel's counts run against the body's motion and its duty
  Jammed = 5,           ///< driven hard, but no wheel turns (or every encoder is lost)
  GyroBias = 6,         ///< at a standstill the gyro reports a rate no resting body can have
  BatteryLow = 7,       ///< the battery reading stayed below kBatteryLowV
  TurnDiverged = 8,     ///< a turn's gyro rotation and its odometry plan drifted apart
};

namespace health_detail {

constexpr Real kStoppedRadPerS = 0.3f;  // no count in a 5-ms step (one count: 1.03 rad/s)
constexpr Real kMovingRadPerS = 2.0f;   // the body moves: 0.06 m/s on the 30-mm wheels
/// A wheel driven this hard spins at 0.15 x 52 = 7.8 rad/s even free of the wall: a wheel
/// that shows no count under it is not over an opening.
constexpr Real kStallDuty = 0.15f;
constexpr Real kReverseDuty = 0.1f;
constexpr Real kJamDuty = 0.5f;
constexpr Real kJamSetpointMps = 0.05f;
/// The gyro check's limit: 5 deg/s, 10 sigma of the chip's bias after its own calibration
/// (robot.yaml).
constexpr float kGyroImplausibleRadPerS = 0.0872665f;

inline uint8_t increment(uint8_t count) {
  return count < 0xFFU ? static_cast<uint8_t>(count + 1U) : count;
}

}  // namespace health_detail

/// What the motion checks read (all already at hand in MotionController::step).
struct HealthInputs {
  const float* wheelRadPerS;     ///< the three raw wheel speeds, rad/s
  const Real* correctedRadPerS;  ///< the observer's wheels less their tilt-rate part, rad/s
  Real correctedMedianRadPerS;   ///< their median (what a wheel in contact reads)
  const Real* dutyApplied;       ///< the duties of the previous step (what the wheels answer)
  Real rampSpeedMps;             ///< the speed set-point after the ramp
  Real distanceM;                ///< the observer's odometry, m
  bool active;                   ///< the controller is driving (a phase other than Idle)
};

/// The checks in two of the observer's slots (50 Hz each): the encoders (one wheel a time) and
/// the jam in kMotionSlot, on the corrected wheels of the slip check one step before (slot 1);
/// the gyro at a standstill and the battery in kRestSlot. The slots are the ones where the
/// AVR's worst step grew least (docs/control.md, "AVR cost"). Integer compares of the IEEE bits
/// and saturating counters, two float additions at a standstill. Pure logic.
class HealthMonitor {
 public:
  static constexpr uint8_t kMotionSlot = 2;
  static constexpr uint8_t kRestSlot = 0;
  /// Checks of a wheel (one each 60 ms) a driven wheel's encoder fault must persist: 0.24 s.
  static constexpr uint8_t kEncoderConfirmChecks = 4;
  /// A wheel that reads stalled or reversed while it is hardly driven may be over a branch
  /// opening (free of the wall, coasting or turned by a small duty): a fault only once the body
  /// has travelled this far with it, m (more than the widest opening, 22 in = 0.56 m).
  static constexpr float kEncoderConfirmM = 0.75f;
  /// Debounce of the jam check, checks of 60 ms: 1.02 s.
  static constexpr uint8_t kJamConfirmChecks = 17;
  /// Standstill window of the gyro check: 1.28 s (the calibration's length).
  static constexpr uint8_t kGyroWindowSlots = 64;
  /// Battery debounce, both ways: 2 s.
  static constexpr uint8_t kBatteryConfirmSlots = 100;
  /// A 12-V pack (hil/sim/params/robot.yaml: 10.9 V open circuit at 5 % charge) is low below
  /// this reading, and good again above kBatteryRecoverV (hysteresis).
  static constexpr float kBatteryLowV = 10.5f;
  static constexpr float kBatteryRecoverV = 11.0f;

  /// The encoder and jam checks, in kMotionSlot steps: a fault found in motion (the controller
  /// latches it), else None.
  ControlFault checkMotion(const HealthInputs& in);
  /// The gyro and battery checks, in kRestSlot steps: `wheelRadPerS` the raw wheel speeds,
  /// the bias-corrected rates, the battery reading (HealthInputs). They set refusal().
  void checkRest(const float wheelRadPerS[3], Real phiRateRadPerS, Real psiRateRadPerS,
                 float batteryReadingV);

  /// A condition under which no move may start (and a move under way stops): BatteryLow or
  /// GyroBias while it lasts, else None.
  ControlFault refusal() const {
    return batteryLow_ ? ControlFault::BatteryLow
                       : (gyroImplausible_ ? ControlFault::GyroBias : ControlFault::None);
  }
  /// The wheel (0..2) of the latest encoder fault, 0xFF if none.
  uint8_t faultWheel() const { return faultWheel_; }
  bool batteryLow() const { return batteryLow_; }

 private:
  ControlFault checkEncoder(const HealthInputs& in, uint8_t wheel);
  ControlFault checkJam(const HealthInputs& in);
  static bool confirmed(bool condition, bool driven, Real distanceM, uint8_t& checks, Real& fromM);
  void checkGyro(const float wheelRadPerS[3], Real phiRateRadPerS, Real psiRateRadPerS);
  void checkBattery(float readingV);

  uint8_t stalledChecks_[3] = {0, 0, 0};
  uint8_t reversedChecks_[3] = {0, 0, 0};
  uint8_t nextWheel_ = 0;
  Real stalledFromM_[3] = {0.0f, 0.0f, 0.0f};  // odometry where each condition began
  Real reversedFromM_[3] = {0.0f, 0.0f, 0.0f};
  uint8_t jamChecks_ = 0;
  uint8_t gyroSlots_ = 0;
  Real gyroSumPhi_ = 0.0f;
  Real gyroSumPsi_ = 0.0f;
  uint8_t batterySlots_ = 0;
  uint8_t faultWheel_ = 0xFF;
  bool gyroImplausible_ = false;
  bool batteryLow_ = false;
  bool batteryBelow_ = false;  // the latest reading under kBatteryLowV (not debounced)
};

// The checks of kMotionSlot, inline: the controller's step builds HealthInputs for them on the
// spot (no call frame, no stores of fields it does not read).

inline ControlFault HealthMonitor::checkMotion(const HealthInputs& in) {
  if (!in.active) {
    for (uint8_t i = 0; i < 3; ++i) {
      stalledChecks_[i] = 0;
      reversedChecks_[i] = 0;
    }
    jamChecks_ = 0;
    return ControlFault::None;
  }
  // One wheel per check (each every 60 ms), the jam check with wheel 0's.
  const uint8_t wheel = nextWheel_;
  nextWheel_ = wheel == 2 ? 0 : static_cast<uint8_t>(wheel + 1U);
  const ControlFault encoder = checkEncoder(in, wheel);
  return encoder != ControlFault::None || wheel != 0 ? encoder : checkJam(in);
}

inline ControlFault HealthMonitor::checkEncoder(const HealthInputs& in, uint8_t i) {
  // A wheel in contact reads the body's speed plus its tilt-rate part; less that part (the
  // observer's corrected wheels) every wheel reads about the median, in a turn too (the turn
  // is a body rate the gyro sees). A wheel over an opening spins free: it follows its duty.
  const Real median = in.correctedMedianRadPerS;
  if (absBelow(median, health_detail::kMovingRadPerS)) {
    stalledChecks_[i] = 0;
    reversedChecks_[i] = 0;
    return ControlFault::None;
  }
  const Real half = halfOf(absF(median));
  const int8_t motion = signOf(median);
  const Real corrected = in.correctedRadPerS[i];
  const Real duty = in.dutyApplied[i];
  // Stalled: no count, far below what the body's motion turns it at. Reversed: against the
  // body's motion by more than half its speed. Driven (a duty that would spin a free wheel
  // the body's way), kEncoderConfirmChecks confirm either; hardly driven, kEncoderConfirmM of
  // travel.
  const bool far = !absBelow(corrected, half);
  const bool stalled =
      !far && absBelow(static_cast<Real>(in.wheelRadPerS[i]), health_detail::kStoppedRadPerS);
  const bool reversed = far && signOf(corrected) == -motion;
  const bool stallDriven = !absBelow(duty, health_detail::kStallDuty);
  const bool reverseDriven = signOf(duty) == motion && !absBelow(duty, health_detail::kReverseDuty);
  if (confirmed(stalled, stallDriven, in.distanceM, stalledChecks_[i], stalledFromM_[i])) {
    faultWheel_ = i;
    return ControlFault::EncoderStalled;
  }
  if (confirmed(reversed, reverseDriven, in.distanceM, reversedChecks_[i], reversedFromM_[i])) {
    faultWheel_ = i;
    return ControlFault::EncoderReversed;
  }
  return ControlFault::None;
}

inline bool HealthMonitor::confirmed(bool condition, bool driven, Real distanceM, uint8_t& checks,
                                     Real& fromM) {
  if (!condition) {
    checks = 0;
    return false;
  }
  if (checks == 0) {
    fromM = distanceM;  // where it began
  }
  // Checks count only while driven (the first marks the start); the travel counts in any case.
  checks =
      driven ? health_detail::increment(checks) : (checks == 0 ? static_cast<uint8_t>(1) : checks);
  return checks > kEncoderConfirmChecks || !absBelow(distanceM - fromM, kEncoderConfirmM);
}

inline ControlFault HealthMonitor::checkJam(const HealthInputs& in) {
  // Driven (a set-point and a large duty) with no wheel turning for 1 s: the body is stuck,
  // or every encoder is lost (the two look the same from here).
  bool stopped = !absBelow(in.rampSpeedMps, health_detail::kJamSetpointMps);
  bool driven = false;
  for (uint8_t i = 0; i < 3; ++i) {
    stopped =
        stopped && absBelow(static_cast<Real>(in.wheelRadPerS[i]), health_detail::kStoppedRadPerS);
    driven = driven || !absBelow(in.dutyApplied[i], health_detail::kJamDuty);
  }
  // Below the low-battery threshold the wheels stop for want of voltage: the battery rule
  // names that cause (its 2 s debounce outlasts the jam's 1 s).
  jamChecks_ = stopped && driven && !batteryBelow_ ? health_detail::increment(jamChecks_) : 0;
  return jamChecks_ >= kJamConfirmChecks ? ControlFault::Jammed : ControlFault::None;
}

}  // namespace robot
