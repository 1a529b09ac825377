// apps/robot/control/attitude_observer.cpp — complementary tilt filter, roll from gravity, wheel
// odometry and slip checks (docs/control.md, "Observer").
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/control/attitude_observer.hpp"

#include "apps/robot/control/float_math.hpp"

namespace robot {

namespace {

// A lost wheel reading against the body is judged from this many lostContactThreshold of body
// speed up (checkContact).
constexpr float kAgainstMinSpeedFactor = 0.6f;
constexpr float kStandardGravityMps2 = 9.80665f;
constexpr float kInverseGravityS2PerM = 1.0f / kStandardGravityMps2;
constexpr float kSaturationFraction = 0.98f;  // a reading this close to full scale is clipped
constexpr Real kQuietRateRadPerS = 0.05f;     // about 3 deg/s
constexpr Real kQuietAccelMps2 = 0.3f;        // axial acceleration from the wheels
constexpr float kStoppedRadPerS = 0.3f;       // wheel speed below one count per 20 ms
constexpr float kSpeedFilterS = 0.04f;        // low-pass of the speed before differencing
constexpr float kInverseSpeedFilterPerS = 1.0f / kSpeedFilterS;
constexpr float kBiasFilterS = 4.0f;
/// In straight pipe the true tilt rates average to zero (the tilt is held bounded), so the mean
/// gyro reading is its bias; the long filter keeps a slow tilt change (1 deg over the filter)
/// below 0.02 deg/s of bias error.
constexpr float kMotionBiasFilterS = 60.0f;
constexpr float kInverseBiasCalibrationSlots =
    1.0f / static_cast<float>(AttitudeObserver::kBiasCalibrationSlots);
/// The calibration's two half means may differ by 0.002 rad/s (0.11 deg/s, 8 sigma of the
/// MPU-6050's noise over 16 samples at the 44-Hz DLPF): more is the body still moving.
constexpr float kBiasHalfAgreementSum =
    0.002f * static_cast<float>(AttitudeObserver::kBiasCalibrationSlots / 2);
constexpr float kMinGravityNorm2 = 24.0f;  // (4.9 m/s^2)^2: half of g is not gravity
/// cos 60 deg: in a pipe within 30 deg of vertical the accelerometer's pitch is not fused.
constexpr float kMinObservedInclinationCos = 0.5f;
constexpr uint16_t kAxialConfirmSlots = 2;  // 40 ms of a shut gate: axial slip

// Index of the median of three (integer compares of the float order keys).
uint8_t medianIndex(const Real v[3]) {
  const auto a = orderKey(v[0]);
  const auto b = orderKey(v[1]);
  const auto c = orderKey(v[2]);
  if (a < b) {
    if (b < c) {
      return 1;
    }
    return a < c ? 2 : 0;
  }
  if (a < c) {
    return 0;
  }
  return b < c ? 2 : 1;
}

}  // namespace

AttitudeObserver::AttitudeObserver(const ObserverConfig& config) : config_(config) {
  setPeriod(0.005f);
  setPipePitch(0.0f);
}

void AttitudeObserver::setPeriod(float periodS) {
  periodS_ = periodS;
  slotPeriodS_ = static_cast<Real>(kSlots) * periodS;
  accelLimitMps2_ = kSaturationFraction * config_.accelRangeMps2;
  gyroLimitRadPerS_ = kSaturationFraction * config_.gyroRangeRadPerS;
  pitchGain_ = slotPeriodS_ / config_.pitchCrossoverS;
  yawLeak_ = slotPeriodS_ / config_.yawLeakS;
  rollGain_ = slotPeriodS_ / config_.rollFilterS;
  biasGain_ = slotPeriodS_ / kBiasFilterS;
  motionBiasGain_ = slotPeriodS_ / kMotionBiasFilterS;
  speedGain_ = slotPeriodS_ / kSpeedFilterS;
  const Real inverseWheelRadius = 1.0f / config_.wheelRadiusM;
  slipThresholdRadPerS_ = config_.slipThresholdMps * inverseWheelRadius;
  lostThresholdRadPerS_ = config_.lostContactThresholdMps * inverseWheelRadius;
  speedPerTwoWheelsM_ = 0.5f * config_.wheelRadiusM;
  tiltZPerRad_ = config_.contactRadiusM * inverseWheelRadius;
  tiltYPerRad_ = 0.866025404f * tiltZPerRad_;
  pitchGateRad_ = config_.axialSlipThresholdMps2 * kInverseGravityS2PerM;
  speedPerWheelSumM_ = config_.wheelRadiusM * (1.0f / 3.0f);
  const Real stale = static_cast<Real>(kImuStaleMs) * 0.001f / periodS;
  staleSteps_ = stale < 1.0f ? 1U : static_cast<uint16_t>(stale);
}

void AttitudeObserver::reset() {
  const ObserverConfig config = config_;
  const Real periodS = periodS_;
  *this = AttitudeObserver(config);
  setPeriod(periodS);
}

Real AttitudeObserver::rollRad() const { return atan2F(sinRoll_, cosRoll_); }

void AttitudeObserver::setPipePitch(Real pipePitchRad) {
  // f_x = a + g sin(incl + p) = a + g sin(incl) + g cos(incl) p to first order in the tilt p:
  // p = (f_x - a) / (g cos incl) - tan incl. Within 30 deg of vertical (|cos incl| < 1/2) the
  // pitch moves gravity's share along the pipe too little to be read (none when vertical):
  // the measurement is 0 there, so the fusion leaks the pitch towards 0 as the yaw leak does
  // (the arm springs centre the body). Once per turn: a sine, a cosine and a division.
  pipePitchRad_ = pipePitchRad;
  const Real cosine = cosF(pipePitchRad);
  if (absBelow(cosine, kMinObservedInclinationCos)) {
    pitchPerAccel_ = 0.0f;
    pipePitchOffset_ = 0.0f;
    return;
  }
  const Real inverseCosine = 1.0f / cosine;
  pitchPerAccel_ = kInverseGravityS2PerM * inverseCosine;
  pipePitchOffset_ = sinF(pipePitchRad) * inverseCosine;
}

void AttitudeObserver::rotateReference(Real axisY, Real axisZ, Real angleRad) {
  // The rotation's component about the horizontal transverse axis is an inclination of the new
  // pipe: it moves from the tilt into the gravity reference. The component about the vertical
  // is in the yaw estimate only as far as the leak left it; the new pipe defines yaw 0.
  const Real pitchTurnRad = angleRad * (axisZ * sinRoll_ - axisY * cosRoll_);
  setPipePitch(pipePitchRad_ + pitchTurnRad);
  const Real pitchRad = phiRad_ * sinRoll_ - psiRad_ * cosRoll_ - pitchTurnRad;
  phiRad_ = pitchRad * sinRoll_;
  psiRad_ = -pitchRad * cosRoll_;
}

inline void AttitudeObserver::checkSample(const float accelMps2[3], const float gyroRadPerS[3],
                                          bool imuFresh) {
  // Integer compares; the finite test only runs on a value that already failed the range test
  // (|x| < limit is false for NaN and inf too).
  uint8_t health = 0;
  bool accelOk = imuFresh;
  bool gyroOk = imuFresh;
  if (imuFresh) {
    const Real accelLimit = accelLimitMps2_;
    const Real gyroLimit = gyroLimitRadPerS_;
    for (uint8_t i = 0; i < 3; ++i) {
      if (!absBelow(static_cast<Real>(accelMps2[i]), accelLimit)) {
        accelOk = false;
        health |= nonFinite(accelMps2[i]) ? observer_health::kImuNonFinite
                                          : observer_health::kAccelSaturated;
      }
      if (!absBelow(static_cast<Real>(gyroRadPerS[i]), gyroLimit)) {
        gyroOk = false;
        health |= nonFinite(gyroRadPerS[i]) ? observer_health::kImuNonFinite
                                            : observer_health::kGyroSaturated;
      }
    }
    if ((health & observer_health::kImuNonFinite) != 0) {
      accelOk = false;
      gyroOk = false;
    }
  }
  accelOk_ = accelOk;
  gyroOk_ = gyroOk;
  if (accelOk_ || gyroOk_) {
    stepsSinceImu_ = 0;
  } else if (stepsSinceImu_ < 0xFFFFU) {
    ++stepsSinceImu_;
  }
  if (stepsSinceImu_ > staleSteps_) {
    health |= observer_health::kImuStale;
  }
  sampleHealth_ = health;
}

void AttitudeObserver::step(const float accelMps2[3], const float gyroRadPerS[3], bool imuFresh,
                            const float wheelRadPerS[3], float periodS) {
  if (bitsOf(periodS) != bitsOf(periodS_) && orderKey(periodS) > 0) {
    setPeriod(periodS);
  }
  checkSample(accelMps2, gyroRadPerS, imuFresh);
  uint8_t health = sampleHealth_;
  const bool stale = (health & observer_health::kImuStale) != 0;
  if (gyroOk_) {
    gyroYRadPerS_ = gyroRadPerS[1];
    gyroZRadPerS_ = gyroRadPerS[2];
  }
  if (!stale) {
    // Small-angle kinematics: in B, d(phi)/dt = omega_z and d(psi)/dt = omega_y relative to a
    // straight pipe; the tilt's own effect on the gyro axes is second order.
    phiRateRadPerS_ = gyroZRadPerS_ - biasZRadPerS_;
    psiRateRadPerS_ = gyroYRadPerS_ - biasYRadPerS_;
    phiRad_ += periodS_ * phiRateRadPerS_;
    psiRad_ += periodS_ * psiRateRadPerS_;
  }

  // Speed, every step (the PIDs use it): the tilt parts of the wheel speeds sum to zero (sum
  // of cos, sin gamma_i), so the plain mean of the wheels is the axial speed; while a wheel has
  // lost its traction, the mean of the other two tilt-corrected wheels; while one slips, the
  // median of the tilt-corrected wheels (slot 1).
  if (contactCheckOn_) {
    checkContact(wheelRadPerS);
  }
  if (lostWheel_ != kNoWheel) {
    health |= observer_health::kWheelSlip;
    const uint8_t a = lostWheel_ == 0 ? 1U : 0U;
    const uint8_t b = lostWheel_ == 2 ? 1U : 2U;
    speedMps_ = (corrected_[a] + corrected_[b]) * speedPerTwoWheelsM_;
  } else if (slipSlots_ >= kSlipConfirmSlots) {
    health |= observer_health::kWheelSlip;
    speedMps_ = slipFreeSpeedMps_;
  } else {
    speedMps_ = (static_cast<Real>(wheelRadPerS[0]) + wheelRadPerS[1] + wheelRadPerS[2]) *
                speedPerWheelSumM_;
  }

  const bool rateQuiet =
      absBelow(phiRateRadPerS_, kQuietRateRadPerS) && absBelow(psiRateRadPerS_, kQuietRateRadPerS);
  const bool stopped = absBelow(wheelRadPerS[0], kStoppedRadPerS) &&
                       absBelow(wheelRadPerS[1], kStoppedRadPerS) &&
                       absBelow(wheelRadPerS[2], kStoppedRadPerS);
  // One slow part per step, each every kSlots steps with kSlots times the gain.
  switch (slot_) {
    case 0:
      if (!stale && accelOk_ && rollKnown_ && !pitchHeld_) {
        fuseAccel(accelMps2[0]);
      }
      // The latest good rates (a slot whose step had no new sample reuses them).
      if (!stale && rateQuiet && (stopped || (biasLearningInMotion_ && lostWheel_ == kNoWheel))) {
        learnBias(stopped);
      }
      break;
    case 1:
      correctWheels(wheelRadPerS);
      checkSlip();
      break;
    case 2: {
      phiRad_ += pitchCorrectionPhiRad_;
      psiRad_ -= pitchCorrectionPsiRad_;
      pitchCorrectionPhiRad_ = 0.0f;
      pitchCorrectionPsiRad_ = 0.0f;
      // The unobservable component (about the vertical): gyro only, leaking toward zero
      // because the arm springs centre the mean tilt (no steady moment acts about the vertical
      // in a straight pipe).
      // Not while a wheel is off the wall: the two left carry a moment about the vertical,
      // and the true yaw is not centred then.
      if (lostWheel_ == kNoWheel) {
        const Real leak = yawLeak_ * (phiRad_ * cosRoll_ + psiRad_ * sinRoll_);
        phiRad_ -= leak * cosRoll_;
        psiRad_ -= leak * sinRoll_;
      }
      break;
    }
    default: {
      // a = (filtered(k) - filtered(k-1)) / dt = (v - filtered(k-1)) / tau: no division.
      const Real change = speedMps_ - filteredSpeedMps_;
      wheelAccelMps2_ = change * kInverseSpeedFilterPerS;
      filteredSpeedMps_ += speedGain_ * change;
      distanceM_ += slotPeriodS_ * speedMps_;
      if (accelOk_ && (!rollKnown_ || (rateQuiet && absBelow(wheelAccelMps2_, kQuietAccelMps2)))) {
        stepRoll(accelMps2[1], accelMps2[2]);
      }
      break;
    }
  }
  slot_ = static_cast<uint8_t>((slot_ + 1U) & (kSlots - 1U));
  if (!rollKnown_ && accelOk_ && slot_ != 0) {
    // Start-up: the first good sample fixes the roll at once, whatever the slot.
    stepRoll(accelMps2[1], accelMps2[2]);
  }
  if (!rollKnown_) {
    health |= observer_health::kRollUnknown;
  }
  if (gateClosedSteps_ != 0) {
    health |= observer_health::kPitchGated;
  }
  if (gateClosedSteps_ >= kAxialConfirmSlots) {
    health |= observer_health::kAxialSlip;
  }
  health_ = health;
}

inline void AttitudeObserver::learnBias(bool stopped) {
  if (biasCalibrationSlots_ < kBiasCalibrationSlots) {
    // Start-up calibration: the plain mean of quiet standstill samples (the filter below would
    // need several time constants to forget its start at 0). The body may still be settling
    // (the wheels stopped, the tilt not yet): the means of the two halves must agree, else the
    // second half becomes the first and the calibration goes on.
    if (!stopped) {
      return;
    }
    Real* sums =
        biasCalibrationSlots_ < kBiasCalibrationSlots / 2 ? biasHalfSums_[0] : biasHalfSums_[1];
    sums[0] += gyroYRadPerS_;
    sums[1] += gyroZRadPerS_;
    if (++biasCalibrationSlots_ < kBiasCalibrationSlots) {
      return;
    }
    const Real* first = biasHalfSums_[0];
    const Real* second = biasHalfSums_[1];
    if (absBelow(first[0] - second[0], kBiasHalfAgreementSum) &&
        absBelow(first[1] - second[1], kBiasHalfAgreementSum)) {
      biasYRadPerS_ = (first[0] + second[0]) * kInverseBiasCalibrationSlots;
      biasZRadPerS_ = (first[1] + second[1]) * kInverseBiasCalibrationSlots;
      return;
    }
    biasHalfSums_[0][0] = second[0];
    biasHalfSums_[0][1] = second[1];
    biasHalfSums_[1][0] = 0.0f;
    biasHalfSums_[1][1] = 0.0f;
    biasCalibrationSlots_ = kBiasCalibrationSlots / 2;
    return;
  }
  // Tracking the bias's drift: fast at a standstill, slowly in a straight pipe.
  const Real gain = stopped ? biasGain_ : motionBiasGain_;
  biasYRadPerS_ += gain * (gyroYRadPerS_ - biasYRadPerS_);
  biasZRadPerS_ += gain * (gyroZRadPerS_ - biasZRadPerS_);
}

inline void AttitudeObserver::correctWheels(const float wheelRadPerS[3]) {
  // Wheel i turns at (v + R_c (omega_y sin(gamma_i) - omega_z cos(gamma_i))) / r_w: the
  // tilt-rate part is taken out with the gyro, so that only slip is left between the wheels.
  // Every step (the contact check needs it at once): 2 multiplies, 4 additions.
  const Real zPart = tiltZPerRad_ * phiRateRadPerS_;
  const Real zHalf = halfOf(zPart);
  const Real yPart = tiltYPerRad_ * psiRateRadPerS_;
  Real* corrected = corrected_;
  corrected[0] = wheelRadPerS[0] + zPart;
  corrected[1] = wheelRadPerS[1] - (yPart + zHalf);
  corrected[2] = wheelRadPerS[2] + (yPart - zHalf);
  correctedMiddle_ = medianIndex(corrected);
  correctedMedian_ = corrected[correctedMiddle_];
}

inline void AttitudeObserver::checkContact(const float wheelRadPerS[3]) {
  // Lost contact, every step: a wheel over an opening carries nothing and runs off toward its
  // no-load speed (tens of rad/s within 0.1 s when driven); its traction partner in the
  // dry sag is gone at once, so the check cannot wait for the 50-Hz slip check. While every
  // wheel is in contact and the raw wheels agree within the threshold (the usual case) no
  // corrected wheel can be apart either: a tilt motion only moves the raw ones apart. That
  // costs one subtraction (the spread of the raw wheels, by integer compares); the
  // tilt-corrected check runs only beyond it, and then every step until the wheels agree. The
  // spread is looked at every second step (slots 0 and 2): a wheel apart is seen within 5 ms.
  if (lostWheel_ == kNoWheel && contactSteps_ == 0) {
    if ((slot_ & 1U) != 0) {
      return;
    }
    const auto a = orderKey(wheelRadPerS[0]);
    const auto b = orderKey(wheelRadPerS[1]);
    const auto c = orderKey(wheelRadPerS[2]);
    const uint8_t high = a < b ? (b < c ? 2U : 1U) : (a < c ? 2U : 0U);
    const uint8_t low = a < b ? (c < a ? 2U : 0U) : (c < b ? 2U : 1U);
    if (absBelow(wheelRadPerS[high] - wheelRadPerS[low], lostThresholdRadPerS_)) {
      notFreeWheel_ = kNoWheel;
      return;
    }
  }
  correctWheels(wheelRadPerS);
  const Real median = corrected_[correctedMiddle_];
  if (lostWheel_ != kNoWheel) {
    // A lost wheel gets at most 0.1 duty below the no-load duty of the body's speed (the
    // controller's reaction), so free it turns the body's way within a few of the motor's
    // 41-ms time constants. One that still reads against the body's motion by more than half
    // its speed after kAgainstSteps is a reversed encoder (HealthMonitor's EncoderReversed,
    // which needs the wheel driven as in contact): it is not taken for a free wheel again
    // until the wheels agree.
    const Real lostRadPerS = corrected_[lostWheel_];
    // Counted at a body speed of 0.6 times the threshold (0.06 m/s) or more, and reset only by
    // a reading the body's way: a slower step, or one just against the body (quantisation, the
    // tilt part), neither counts nor resets. Slower, a free wheel held near the body's no-load
    // duty by the speed loop (MotionController::limitLostWheel) reads against a body the flow
    // pushes back (mission-long, held above a tee's opening), and was then taken for a
    // reversed encoder while it was free.
    const bool slowForAgainst = absBelow(median, kAgainstMinSpeedFactor * lostThresholdRadPerS_);
    if (slowForAgainst) {
      // too slow to tell
    } else if (signOf(lostRadPerS) == -signOf(median) &&
               !absBelow(lostRadPerS, halfOf(absF(median)))) {
      if (++againstSteps_ >= kAgainstSteps) {
        notFreeWheel_ = lostWheel_;
        lostWheel_ = kNoWheel;
        contactSteps_ = 0;
        againstSteps_ = 0;
        return;
      }
    } else if (signOf(lostRadPerS) == signOf(median)) {
      againstSteps_ = 0;  // turning the body's way (a reading just against it, or 0, holds)
    }
    if (absBelow(corrected_[lostWheel_] - median, lostThresholdRadPerS_)) {
      if (++contactSteps_ >= kRegainConfirmSteps) {
        lostWheel_ = kNoWheel;
        contactSteps_ = 0;
        // Back in contact at speed: a wheel that turns with the body. Near standstill a
        // reversed encoder agrees too (it and the body at 0): its count is kept for the next
        // time it is found lost.
        if (!slowForAgainst) {
          againstSteps_ = 0;
        }
      }
    } else {
      contactSteps_ = 0;
    }
    return;
  }
  // The wheel farthest from the median: one of the other two.
  const uint8_t low = correctedMiddle_ == 0 ? 1U : 0U;
  const uint8_t high = correctedMiddle_ == 2 ? 1U : 2U;
  const Real lowApart = corrected_[low] - median;
  const Real highApart = corrected_[high] - median;
  const bool highFarther = lessF(absF(lowApart), absF(highApart));
  const uint8_t far = highFarther ? high : low;
  if (far == notFreeWheel_ || absBelow(highFarther ? highApart : lowApart, lostThresholdRadPerS_)) {
    lostCandidate_ = kNoWheel;
    contactSteps_ = 0;
    return;
  }
  if (far != lostCandidate_) {
    lostCandidate_ = far;
    contactSteps_ = 0;
  }
  if (++contactSteps_ >= kLostConfirmSteps) {
    if (far != againstWheel_) {
      againstSteps_ = 0;
      againstWheel_ = far;
    }
    lostWheel_ = far;
    lostCandidate_ = kNoWheel;
    contactSteps_ = 0;
  }
}

inline void AttitudeObserver::checkSlip() {
  // Slip: one corrected wheel apart from the median of the three in kSlipConfirmSlots checks.
  const Real* corrected = corrected_;
  const uint8_t middle = correctedMiddle_;
  const Real median = corrected[middle];
  bool apart = false;
  for (uint8_t i = 0; i < 3; ++i) {
    if (i != middle && !absBelow(corrected[i] - median, slipThresholdRadPerS_)) {
      apart = true;
    }
  }
  if (!apart) {
    slipSlots_ = 0;
  } else if (slipSlots_ < 0xFFU) {
    ++slipSlots_;
  }
  if (slipSlots_ >= kSlipConfirmSlots) {
    slipFreeSpeedMps_ = median * config_.wheelRadiusM;  // used only while a wheel slips
  }
}

inline void AttitudeObserver::fuseAccel(Real accelXMps2) {
  // f_x = a_x + g (phi sin(roll) - psi cos(roll)) to first order in the tilt; a_x from the
  // wheels. The innovation is also the disagreement of the IMU's and the wheels' axial
  // accelerations (over g): beyond the gate it is slip, not tilt, and is not fused.
  const Real measuredPitch = (accelXMps2 - wheelAccelMps2_) * pitchPerAccel_ - pipePitchOffset_;
  const Real innovation = measuredPitch - (phiRad_ * sinRoll_ - psiRad_ * cosRoll_);
  if (!pitchKnown_ || gateClosedSteps_ >= kGateResetSlots) {
    // The first fused sample sets the observable component outright (start-up); a gate shut
    // for 2 s means the estimate itself is off.
    setPitchCorrection(innovation);
    pitchKnown_ = true;
    gateClosedSteps_ = 0;
  } else if (absBelow(innovation, pitchGateRad_)) {
    setPitchCorrection(pitchGain_ * innovation);
    gateClosedSteps_ = 0;
  } else {
    ++gateClosedSteps_;
  }
}

void AttitudeObserver::setPitchCorrection(Real pitchRad) {
  // Along the pitch direction (sin roll, -cos roll), applied in slot 2 with the same roll (the
  // roll changes in slot 3 only): the products here, in the lighter slot 0.
  pitchCorrectionPhiRad_ = pitchRad * sinRoll_;
  pitchCorrectionPsiRad_ = pitchRad * cosRoll_;
}

void AttitudeObserver::stepRoll(Real accelY, Real accelZ) {
  // Gravity's specific force in B is g (0, sin(roll), cos(roll)) (the world's convention).
  // Every kRollUpdateSteps slots the new sine and cosine are computed in stages, at most one
  // sqrt or one division per step.
  if (!rollKnown_) {
    gravityYMps2_ = accelY;
    gravityZMps2_ = accelZ;
    const Real norm2 = accelY * accelY + accelZ * accelZ;
    if (norm2 < kMinGravityNorm2) {
      return;
    }
    const Real inverse = 1.0f / sqrtF(norm2);
    sinRoll_ = accelY * inverse;
    cosRoll_ = accelZ * inverse;
    rollKnown_ = true;
    rollCountdown_ = kRollUpdateSteps;
    return;
  }
  if (rollStage_ != 0) {
    if (rollStage_ == 3) {
      rollNorm_ = sqrtF(rollNorm2_);
    } else if (rollStage_ == 2) {
      rollNorm_ = 1.0f / rollNorm_;
    } else {
      sinRoll_ = gravityYMps2_ * rollNorm_;
      cosRoll_ = gravityZMps2_ * rollNorm_;
    }
    --rollStage_;
    return;
  }
  gravityYMps2_ += rollGain_ * (accelY - gravityYMps2_);
  gravityZMps2_ += rollGain_ * (accelZ - gravityZMps2_);
  if (rollCountdown_ > 0) {
    --rollCountdown_;
    return;
  }
  rollCountdown_ = kRollUpdateSteps;
  rollNorm2_ = gravityYMps2_ * gravityYMps2_ + gravityZMps2_ * gravityZMps2_;
  if (!(rollNorm2_ < kMinGravityNorm2)) {
    rollStage_ = 3;
  }
}

}  // namespace robot
