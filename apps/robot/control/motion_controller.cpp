// apps/robot/control/motion_controller.cpp — phases, set-point ramp, turn generator and error
// check (docs/control.md, "Phases" and "Turn generator").
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/control/motion_controller.hpp"

#include "apps/robot/control/float_math.hpp"

namespace robot {

namespace {

constexpr float kSqrt3Over2 = 0.866025404f;
constexpr float kMinTurnSpeedMps = 0.02f;
// HoldStill's place loop: 1 cm/s back per cm of drift, at most 2 cm/s.
constexpr float kHoldGainPerS = 1.0f;
constexpr float kHoldMaxSpeedMps = 0.02f;
// Lost contact: the tilt-first reaction runs from this set-point speed up, when the LQR's
// corrections spread this far on average (over 0.5 s while every wheel touches: the moment the
// wheels hold, not an opening's transient).
constexpr float kLostReactionMinSpeedMps = 0.12f;
constexpr float kLostReactionSpreadDuty = 0.2f;
constexpr float kHeldMomentGain = 0.01f;  // per 5-ms step: 0.5 s

// The spread of the LQR's corrections, max - min, duty.
Real spreadOf(const Duty correction[3]) {
  Duty low = correction[0];
  Duty high = correction[0];
  for (uint8_t i = 1; i < 3; ++i) {
    low = correction[i] < low ? correction[i] : low;
    high = correction[i] > high ? correction[i] : high;
  }
  return dutyToReal(high - low);
}

Real medianOf(const Real v[3]) {
  const Real low = v[0] < v[1] ? v[0] : v[1];
  const Real high = v[0] < v[1] ? v[1] : v[0];
  return v[2] < low ? low : (v[2] > high ? high : v[2]);
}
constexpr float kQuietTurnRadPerS = 0.05f;  // below any turn's rate (TurnDiverged)
constexpr uint8_t kBatterySlot = 0;         // AttitudeObserver::slotRun() with the least work

bool active(MotionPhase phase) { return phase != MotionPhase::Idle; }

// Beyond any output limit: holdDuty() then limits to the PID's own output limits only.
constexpr Duty kMinDutyLimit = -0x7FFFFFFFL;
constexpr Duty kMaxDutyLimit = 0x7FFFFFFFL;

}  // namespace

MotionController::MotionController(const MotionControllerConfig& config)
    : config_(config),
      observer_(config.observer),
      contactRadiusM_(config.contactRadiusM),
      turnRadiusM_(config.turnRadiusM),
      nextContactRadiusM_(config.contactRadiusM),
      nextTurnRadiusM_(config.turnRadiusM) {
  for (uint8_t i = 0; i < 3; ++i) {
    pid_[i].configure(config.pid, 0.005f);
  }
  setPeriod(0.005f);
}

void MotionController::setTurnGeometry(float contactRadiusM, float turnRadiusM) {
  nextContactRadiusM_ = contactRadiusM;
  nextTurnRadiusM_ = turnRadiusM;
}

void MotionController::updateWheelPerRate() {
  wheelPerRateZ_ = contactRadiusM_ * inverseWheelRadiusPerM_;
  wheelPerRateY_ = kSqrt3Over2 * wheelPerRateZ_;
}

void MotionController::setPeriod(float periodS) {
  periodS_ = periodS;
  rampStep_ = toDutyStep(config_.speedRampMps2 * periodS);
  // The hand-over lasts handoverS in whole steps; its weight advances by 1/N per step as a
  // 32-bit fraction (integer additions, no float).
  const float handoverSteps = config_.handoverS / periodS + 0.5f;
  blendSteps_ = handoverSteps < 1.0f     ? static_cast<uint8_t>(1)
                : handoverSteps > 255.0f ? static_cast<uint8_t>(255)
                                         : static_cast<uint8_t>(handoverSteps);
  blendStepQ32_ = 0xFFFFFFFFUL / blendSteps_;
  inverseWheelRadiusPerM_ = 1.0f / config_.wheelRadiusM;
  holdStepM_ = periodS * config_.wheelRadiusM;
  for (uint8_t i = 0; i < 3; ++i) {
    pid_[i].configure(config_.pid, periodS);
  }
  proportionalPerMps_ = config_.pid.kpDutyPerRadPerS * inverseWheelRadiusPerM_;
  integralStepPerMps_ = config_.pid.kiDutyPerRad * periodS * inverseWheelRadiusPerM_;
  feedforwardPerMpsN_ =
      config_.feedforwardVPerRadPerS * kLqrDriveForcePerVoltNPerV * inverseWheelRadiusPerM_;
  feedforwardDutyPerN_ = 0.0f;
  turnRateSlewPerStep_ = config_.turnRateSlewRadPerS2 * periodS;
  lostMarginDuty_ = toDuty(config_.lostWheelDutyMargin);
  calibrationWaitLimit_ = static_cast<uint16_t>(config_.calibrationWaitS / periodS);
  straightSettleSteps_ = static_cast<uint16_t>(config_.biasSettleS / periodS);
  turnAxisYPerStep_ = turnAxisY_ * periodS;
  turnAxisZPerStep_ = turnAxisZ_ * periodS;
  updateWheelPerRate();
}

ControlOutputs MotionController::step(const ControlInputs& in, float dtS) {
  if (bitsOf(dtS) != bitsOf(periodS_) && orderKey(dtS) > 0) {
    setPeriod(dtS);
  }
  observer_.step(in.accelMps2, in.gyroRadPerS, in.imuFresh, in.wheelRadPerS, periodS_);
  // A change of the battery's duty scale is worked off in the observer's lightest slot (50 Hz),
  // one stage per such step, not during a hand-over (whose blend costs as much); while Idle
  // every step.
  stabiliser_.setBatteryVoltage(
      in.batteryV,
      !active(phase_) || (observer_.slotRun() == kBatterySlot && blendStepsLeft_ == 0));

  MotionPhase commanded = in.command.phase;
  // The first move waits for the gyro's start-up calibration with the bridges off, the body
  // resting on its arms (at most calibrationWaitS; then it goes with the bias it has): a bias
  // left in the gyro turns into the rotation error of a turn, 0.5 deg/s into 6 deg over a
  // 135-deg bend in 22 in. (Held by the LQR instead, the body never got quiet enough.)
  if (active(commanded) && !observer_.biasCalibrated() &&
      calibrationWaitSteps_ < calibrationWaitLimit_) {
    ++calibrationWaitSteps_;
    commanded = MotionPhase::Idle;
  }
  // Failsafes (docs/control.md, "Failsafes"): the monitor's checks on this step's readings and
  // the previous step's duties; a move does not start while a refusal lasts (the battery low,
  // an implausible gyro, no usable IMU), and one under way stops on any of them, latched.
  attitudeInvalidS_ = observer_.attitudeValid() ? 0.0f : attitudeInvalidS_ + periodS_;
  ControlFault found = ControlFault::None;
  const uint8_t slot = observer_.slotRun();
  if (slot == HealthMonitor::kMotionSlot) {
    HealthInputs health;
    health.wheelRadPerS = in.wheelRadPerS;
    health.correctedRadPerS = observer_.correctedWheelsRadPerS();
    health.correctedMedianRadPerS = observer_.correctedMedianRadPerS();
    health.dutyApplied = lastDuty_;
    health.rampSpeedMps = rampSpeedMps_;
    health.distanceM = observer_.distanceM();
    health.active = active(phase_);
    found = health_.checkMotion(health);
  } else if (slot == HealthMonitor::kRestSlot) {
    health_.checkRest(in.wheelRadPerS, observer_.phiRateRadPerS(), observer_.psiRateRadPerS(),
                      in.batteryReadingV);
  }
  ControlFault refusal = health_.refusal();
  if (refusal == ControlFault::None && lessF(config_.imuLossFaultS, attitudeInvalidS_)) {
    refusal = ControlFault::ImuLost;
  }
  if (fault_ == ControlFault::None && active(phase_)) {
    fault_ = found != ControlFault::None ? found : refusal;
  }
  ControlFault refused = ControlFault::None;
  if (active(commanded) && fault_ == ControlFault::None && !active(phase_) &&
      refusal != ControlFault::None) {
    refused = refusal;
    commanded = MotionPhase::Idle;
  }
  if (commanded != commandPhase_ || commandIsNew_) {
    commandIsNew_ = false;
    commandPhase_ = commanded;
    turnComplete_ = false;
    if (commanded == MotionPhase::Idle) {
      fault_ = ControlFault::None;
    }
    if (fault_ == ControlFault::None) {
      enter(commanded, in);
    }
  }

  ControlOutputs out;
  out.fault = fault_;
  out.turnComplete = turnComplete_;
  out.stabiliserActive = false;
  out.observerHealth = observer_.health();

  if (fault_ == ControlFault::None && phase_ != MotionPhase::Idle) {
    stepActive(in, out);
  }
  if (fault_ != ControlFault::None || phase_ == MotionPhase::Idle) {
    // Idle, a latched fault, or one raised in this step: duty 0, bridges off, and the
    // observer's pitch back from a turn's hold (a fault latches until the command is Idle).
    phase_ = MotionPhase::Idle;
    observer_.holdPitch(false);
    for (uint8_t i = 0; i < 3; ++i) {
      out.duty[i] = 0.0f;
      lastDuty_[i] = 0.0f;
    }
    out.armBridges = false;
    out.phase = MotionPhase::Idle;
    out.fault = fault_ != ControlFault::None ? fault_ : refused;
    return out;
  }
  out.armBridges = true;
  out.phase = phase_;
  out.turnComplete = turnComplete_;
  return out;
}

inline void MotionController::stepActive(const ControlInputs& in, ControlOutputs& out) {
  if (phase_ == MotionPhase::TrackSpeed) {
    targetSpeedMps_ = clampAbsF(in.command.speedMps, config_.maxSpeedMps);
    if (turnComplete_) {
      // After a turn the command still says Turn: carry on at the turn's speed.
      targetSpeedMps_ = orderKey(rampSpeedMps_) > 0 ? config_.turnSpeedMps : -config_.turnSpeedMps;
      if (!absBelow(in.command.speedMps, kMinTurnSpeedMps)) {
        targetSpeedMps_ = in.command.speedMps;
      }
    }
  } else if (phase_ == MotionPhase::HoldStill) {
    // Hold the place, not just zero speed: at a few mm/s the encoders give a count every few
    // steps, and with one wheel free over an opening (a tee's run node is held above its
    // opening) the speed loop let the body creep 2-4 mm/s, 12 cm during a minute's sampling
    // (mission-network). The place is where the set-point ramp has come down to zero; the
    // median of the three wheels' travels since then is the body's (one free wheel cannot move
    // it; the median of the speeds would be, with counts this sparse); back at 1 cm/s per cm.
    targetSpeedMps_ = 0.0f;
    if (holdLatched_) {
      for (uint8_t i = 0; i < 3; ++i) {
        holdTravelM_[i] += holdStepM_ * in.wheelRadPerS[i];
      }
      const Real driftM = medianOf(holdTravelM_);
      targetSpeedMps_ = clampAbsF(-kHoldGainPerS * driftM, kHoldMaxSpeedMps);
    } else if (rampQ_ == 0) {
      holdLatched_ = true;
      for (Real& travelM : holdTravelM_) {
        travelM = 0.0f;
      }
    }
  }
  // The ramp in Duty (Q5.26 m/s): integer additions and compares; the target is converted when
  // it changes, the ramped speed back to Real for the products that use it.
  if (bitsOf(targetSpeedMps_) != bitsOf(convertedTargetMps_)) {
    convertedTargetMps_ = targetSpeedMps_;
    targetQ_ = toDuty(targetSpeedMps_);
  }
  const Duty towards = targetQ_ - rampQ_;
  const Duty step = nextIncrement(rampStep_, rampCarry_);
  rampQ_ = towards > step ? rampQ_ + step : (towards < -step ? rampQ_ - step : targetQ_);
  rampSpeedMps_ = dutyToReal(rampQ_);

  if (phase_ != MotionPhase::Turn) {
    stepStraight(out);
    return;
  }
  // In a fitting the PIDs own the differential: each wheel against its own speed.
  float setpoint[3];
  stepTurn(setpoint);
  if (fault_ == ControlFault::None) {
    const Real feedforward = rampSpeedMps_ * feedforwardScale();
    for (uint8_t i = 0; i < 3; ++i) {
      const Real duty = pid_[i].update(setpoint[i], in.wheelRadPerS[i], feedforward);
      out.duty[i] = static_cast<float>(duty);
      lastDuty_[i] = duty;
    }
    if (phase_ == MotionPhase::TrackSpeed) {
      handOverToStraight();
    }
  }
}

inline void MotionController::stepStraight(ControlOutputs& out) {
  // Straight phases: every wheel's PID tracks the common speed against the observer's axial
  // speed (the mean of the wheels, the median when one slips). Integral action on each wheel's
  // own speed would hold the wheel-speed differential that a tilt motion needs at zero and
  // freeze the tilt against the LQR; compensating it with the gyro would turn the gyro bias
  // into a steady tilt drift. The differential belongs to the LQR alone.
  // The sums, limits and integrators are in Duty (fixed point): integer additions and compares
  // instead of float calls on the AVR; the multiplies stay in Real (docs/control.md, "AVR cost").
  Duty correction[3] = {0, 0, 0};
  if (observer_.attitudeValid()) {
    Real x[kLqrStateCount];
    observer_.state(x);
    stabiliser_.computeDuty(x, correction);
    out.stabiliserActive = true;
    if (straightSteps_ < straightSettleSteps_) {
      ++straightSteps_;
    }
  } else {
    straightSteps_ = 0;
  }
  // Once the tilt has settled in the straight pipe, its rates average to zero: the gyro's mean
  // is its bias.
  observer_.learnBiasInMotion(straightSteps_ >= straightSettleSteps_);
  if (blendStepsLeft_ != 0) {
    --blendStepsLeft_;
    if (blendStepsLeft_ != 0) {
      // take c + (1 - take) h = h + take (c - h): one fixed-point multiply per wheel.
      blendQ32_ += blendStepQ32_;
      const Fraction take = toFraction(blendQ32_);
      for (uint8_t i = 0; i < 3; ++i) {
        correction[i] = handoverDuty_[i] + scaledDuty(correction[i] - handoverDuty_[i], take);
      }
    }
  }
  // Feed-forward of the common speed along the no-load speed line at the measured battery
  // voltage. The differential is not fed forward: that would cancel the back-EMF damping the
  // LQR was designed with. The three PIDs see the same error: its terms are formed once, in
  // m/s with 1/r_w folded into the gains.
  const Real speedErrorMps = rampSpeedMps_ - observer_.speedMps();
  const Real feedforward = rampSpeedMps_ * feedforwardScale();
  const uint8_t lost = observer_.lostWheel();
  // The reaction holds the speed loop, for the wheels' moment against the tilt: it is needed
  // where they carry a large one (a dry pipe, where the net weight's moment is large: the LQR's
  // corrections spread by 0.4 duty). In water they spread little, and there holding the speed
  // loop let the body surge over a tee's opening: stops up to 37 cm off while positioning
  // (mission-network, 2 of 10 missions passed) and turns begun in a surge 3.5 deg short (15-in
  // tees); there the speed loop stays, on the other two wheels' speed.
  if (lost == AttitudeObserver::kNoWheel) {
    heldMomentDuty_ += kHeldMomentGain * (spreadOf(correction) - heldMomentDuty_);
  } else if (!absBelow(rampSpeedMps_, kLostReactionMinSpeedMps) &&
             !absBelow(heldMomentDuty_, kLostReactionSpreadDuty)) {
    stepLostContact(lost, correction, out);
    return;
  }
  if (!pid_[0].hasDerivative()) {
    const Duty base = toDuty(feedforward + proportionalPerMps_ * speedErrorMps);
    // The three integrators must stay equal (a difference left in them is a tilt moment held
    // against the LQR, which the yaw leak then hides: 4-11 deg of yaw held after a wet tee's
    // opening in mission-long): a wheel at its limit in the last step holds all three (the
    // conditional integration of one alone split them), a lost wheel's own limit not counted.
    bool anyAtLimit = false;
    for (uint8_t i = 0; i < 3; ++i) {
      anyAtLimit = anyAtLimit || (i != lost && pid_[i].saturated());
    }
    const Duty integralStep = anyAtLimit ? 0 : toDuty(integralStepPerMps_ * speedErrorMps);
    const int8_t errorSign = signOf(speedErrorMps);
    for (uint8_t i = 0; i < 3; ++i) {
      // A lost wheel's integrator goes with the others' (its own limit does not stop it: its
      // duty is limited below).
      const int8_t sign = i == lost ? static_cast<int8_t>(0) : errorSign;
      const Real duty = dutyToReal(pid_[i].updateDuty(base + correction[i], integralStep, sign));
      out.duty[i] = static_cast<float>(duty);
      lastDuty_[i] = duty;
    }
    // At the navigator's slow speeds only (positioning, passing beneath a node, HoldStill); at
    // cruise a wet free wheel stays on its PID (held there, it cost 30 cm of odometry over the
    // blind mission-network's last leg, seed 2).
    if (lost != AttitudeObserver::kNoWheel && absBelow(rampSpeedMps_, kLostReactionMinSpeedMps)) {
      limitLostWheel(lost, out);
    }
    return;
  }
  const Real setpoint = rampSpeedMps_ * inverseWheelRadiusPerM_;
  const Real measured = observer_.speedMps() * inverseWheelRadiusPerM_;
  for (uint8_t i = 0; i < 3; ++i) {
    const Real duty = pid_[i].update(setpoint, measured, feedforward + dutyToReal(correction[i]));
    out.duty[i] = static_cast<float>(duty);
    lastDuty_[i] = duty;
  }
}

void MotionController::limitLostWheel(uint8_t lost, ControlOutputs& out) {
  // A free wheel under the speed loop (the reaction above is gated off: slow, or in water)
  // keeps its PID step, so its integrator stays with the other two (the three integrators
  // must stay equal: a difference left in them is a tilt moment the LQR never sees, 4 deg of
  // yaw held after a wet tee's opening in mission-long), but its duty is held within
  // lostWheelDutyMargin of the no-load duty of the body's speed. Driven by the LQR's demand it
  // ran off to 40-55 rad/s against a body pushed back by the flow, was then taken for a
  // reversed encoder, and the yaw leak drew the estimate to 0 while the body stood 13 deg
  // tilted (docs/control.md, "Lost contact").
  const Duty freeDuty = toDuty(observer_.speedMps() * feedforwardScale());
  const Duty margin = lostMarginDuty_;
  const Duty duty = clampDuty(toDuty(lastDuty_[lost]), freeDuty - margin, freeDuty + margin);
  const Real dutyReal = dutyToReal(duty);
  out.duty[lost] = static_cast<float>(dutyReal);
  lastDuty_[lost] = dutyReal;
}

void MotionController::stepLostContact(uint8_t lost, Duty correction[3], ControlOutputs& out) {
  // One wheel has lost its traction (docs/control.md, "Lost contact"). Two wheels cannot hold
  // the speed and both tilt moments: the tilt goes first (the jam is at 30 deg; a surge over an
  // opening of at most 0.56 m is not), so the speed loop is held (no P, no I) and the other two
  // take the LQR's corrections less the lost wheel's, which gives the same two tilt moments
  // without it (the three wheels' moment directions sum to zero). Their feed-forward is the
  // no-load duty of the body's speed, not of the set-point: the LQR's corrections then stay
  // forces while the body surges. The lost wheel keeps its integrator and gets at most
  // lostWheelDutyMargin away from that no-load duty: free, it turns near the body's speed, so it
  // meets the wall again without a jolt, and it cannot run off.
  const Duty freeDuty = toDuty(observer_.speedMps() * feedforwardScale());
  const Duty lostCorrection = correction[lost];
  for (uint8_t i = 0; i < 3; ++i) {
    Duty duty;
    if (i == lost) {
      duty = pid_[i].holdDuty(freeDuty + correction[i], freeDuty - lostMarginDuty_,
                              freeDuty + lostMarginDuty_);
    } else {
      duty =
          pid_[i].holdDuty(freeDuty + correction[i] - lostCorrection, kMinDutyLimit, kMaxDutyLimit);
    }
    const Real dutyReal = dutyToReal(duty);
    out.duty[i] = static_cast<float>(dutyReal);
    lastDuty_[i] = dutyReal;
  }
}

void MotionController::enter(MotionPhase phase, const ControlInputs& in) {
  observer_.holdPitch(false);  // a turn left for another phase gives the pitch back
  observer_.checkContactWhile(phase != MotionPhase::Turn);
  observer_.learnBiasInMotion(false);
  straightSteps_ = 0;
  const bool wasActive = active(phase_);
  if (!active(phase)) {
    phase_ = phase;
    return;
  }
  if (!wasActive) {
    // Start from the speed the wheels have now, with the duty the bridges had (0).
    rampQ_ = toDuty(observer_.speedMps());
    rampSpeedMps_ = dutyToReal(rampQ_);
    for (uint8_t i = 0; i < 3; ++i) {
      lastDuty_[i] = 0.0f;
    }
  }
  const bool wasTurning = phase_ == MotionPhase::Turn;
  const bool wasStraight = wasActive && !wasTurning;
  phase_ = phase;
  holdLatched_ = false;
  if (phase == MotionPhase::Turn) {
    startTurn(in.command);
    // The turn's PIDs own the differential speeds: each takes over its wheel's duty as it is.
    const Real common = rampSpeedMps_ * inverseWheelRadiusPerM_;
    const Real feedforward = rampSpeedMps_ * feedforwardScale();
    for (uint8_t i = 0; i < 3; ++i) {
      pid_[i].track(lastDuty_[i], common, in.wheelRadPerS[i], feedforward);
    }
  } else if (!wasStraight) {
    handOverToStraight();
  }
}

Real MotionController::feedforwardScale() {
  // Duty per m/s of common speed: dutyPerN * kLqrDriveForcePerVoltNPerV is 1 / V_battery.
  // Recomputed when that changes.
  const Real dutyPerN = stabiliser_.dutyPerN();
  if (bitsOf(dutyPerN) != bitsOf(feedforwardDutyPerN_)) {
    feedforwardDutyPerN_ = dutyPerN;
    feedforwardScale_ = feedforwardPerMpsN_ * dutyPerN;
  }
  return feedforwardScale_;
}

void MotionController::handOverToStraight() {
  // In the straight phases the PIDs hold the common speed only (they all see the same error),
  // so the differential part of the present duty is handed to a term that fades out while the
  // LQR correction fades in: no step in any duty, and no differential left in the integrators
  // to fight the LQR.
  const Real mean = (lastDuty_[0] + lastDuty_[1] + lastDuty_[2]) * (1.0f / 3.0f);
  const Real common = rampSpeedMps_ * inverseWheelRadiusPerM_;
  const Real feedforward = rampSpeedMps_ * feedforwardScale();
  const Real measured = observer_.speedMps() * inverseWheelRadiusPerM_;
  for (uint8_t i = 0; i < 3; ++i) {
    handoverDuty_[i] = toDuty(lastDuty_[i] - mean);
    pid_[i].track(mean, common, measured, feedforward);
  }
  blendQ32_ = 0;
  blendStepsLeft_ = blendSteps_;
}

void MotionController::startTurn(const MotionCommand& command) {
  turnAngleRad_ = absF(command.turnAngleRad);
  // The azimuth is measured from up toward the robot's right; up is at (90 deg - roll) from
  // y_B toward z_B, so the side the pipe turns to is at azimuth + 90 deg - roll in B, and the
  // pipe frame turns about (0, -sin side, cos side) (docs/world-model.md, "Turning").
  const float sinAzimuth = sinF(command.turnAzimuthRad);
  const float cosAzimuth = cosF(command.turnAzimuthRad);
  const float sinRoll = observer_.sinRoll();
  const float cosRoll = observer_.cosRoll();
  const float sinSide = cosAzimuth * cosRoll + sinAzimuth * sinRoll;
  const float cosSide = cosAzimuth * sinRoll - sinAzimuth * cosRoll;
  turnAxisY_ = -sinSide;
  turnAxisZ_ = cosSide;
  // A turn with a part about the horizontal transverse axis (up or down) changes the pipe's
  // inclination as it goes; the accelerometer would read the turn as tilt against the old pipe,
  // so the pitch is held to the gyro until the turn is over.
  const float pitchPart = turnAxisZ_ * sinRoll - turnAxisY_ * cosRoll;
  observer_.holdPitch(!absBelow(pitchPart, 0.5f));
  contactRadiusM_ = nextContactRadiusM_;
  turnRadiusM_ = nextTurnRadiusM_;
  updateWheelPerRate();
  turnInverseRadiusPerM_ = 1.0f / turnRadiusM_;
  turnStartDistanceM_ = observer_.distanceM();
  turnRotationRad_ = 0.0f;
  turnPlannedRad_ = 0.0f;
  turnRateRadPerS_ = 0.0f;
  turnSteps_ = 0;
  turnAxisYPerStep_ = turnAxisY_ * periodS_;
  turnAxisZPerStep_ = turnAxisZ_ * periodS_;
  float speedMps = absF(command.speedMps);
  if (speedMps < kMinTurnSpeedMps) {
    speedMps = config_.turnSpeedMps;
  }
  targetSpeedMps_ = command.speedMps < 0.0f ? -speedMps : speedMps;
  turnTimeoutS_ = 2.0f * turnAngleRad_ * turnRadiusM_ / speedMps + config_.turnTimeMarginS;
  turnTimeoutSteps_ = static_cast<uint32_t>(turnTimeoutS_ / periodS_);
}

void MotionController::stepTurn(float wheelSetpointRadPerS[3]) {
  // Float operations only where a value is made (31 of them); compares on the IEEE bits.
  ++turnSteps_;
  // Error check: the rotation about the turn axis, integrated from the gyro.
  turnRotationRad_ += turnAxisYPerStep_ * observer_.psiRateRadPerS() +
                      turnAxisZPerStep_ * observer_.phiRateRadPerS();
  // Trajectory: the pipe's centreline turns by 1/R per metre travelled.
  const float travelledM = absF(observer_.distanceM() - turnStartDistanceM_);
  float planned = travelledM * turnInverseRadiusPerM_;
  float plannedRate = absF(rampSpeedMps_) * turnInverseRadiusPerM_;
  const bool planComplete = !lessF(planned, turnAngleRad_);
  if (planComplete) {
    planned = turnAngleRad_;
    plannedRate = 0.0f;
  }
  turnPlannedRad_ = planned;
  // The feed-forward rate is slewed so that the wheel differential builds up smoothly.
  turnRateRadPerS_ +=
      clampF(plannedRate - turnRateRadPerS_, -turnRateSlewPerStep_, turnRateSlewPerStep_);
  const float gain = config_.turnRotationGainPerS;
  const float lag = planned - turnRotationRad_;
  const float rateCommand = turnRateRadPerS_ + gain * lag;
  // The tilt t = (psi, phi) across the turn axis n, t - (t . n) n, is steered back to zero at
  // the same rate gain (the pipe does not turn that way): omega = n (rate + k t.n) - k t.
  const float psi = observer_.psiRad();
  const float phi = observer_.phiRad();
  const float aboutAxis = rateCommand + gain * (turnAxisY_ * psi + turnAxisZ_ * phi);
  const float rateY = turnAxisY_ * aboutAxis - gain * psi;
  const float rateZ = turnAxisZ_ * aboutAxis - gain * phi;
  // Wheel i's contact speed is v + R_c (omega_y sin(gamma_i) - omega_z cos(gamma_i)), here in
  // wheel rad/s (gamma 0, 120, 240 deg).
  const float common = rampSpeedMps_ * inverseWheelRadiusPerM_;
  const float zPart = wheelPerRateZ_ * rateZ;
  const float yPart = wheelPerRateY_ * rateY;
  const float halfZ = halfOf(zPart);
  wheelSetpointRadPerS[0] = common - zPart;
  wheelSetpointRadPerS[1] = common + yPart + halfZ;
  wheelSetpointRadPerS[2] = common - yPart + halfZ;

  if (planComplete && absBelow(turnRotationRad_ - turnAngleRad_, config_.turnToleranceRad)) {
    // Done: the pipe ahead is the turned one, so the tilt is re-referenced to it.
    observer_.holdPitch(false);
    observer_.rotateReference(turnAxisY_, turnAxisZ_, turnAngleRad_);
    turnComplete_ = true;
    phase_ = MotionPhase::TrackSpeed;
    return;
  }
  if (turnSteps_ > turnTimeoutSteps_) {
    fault_ = ControlFault::TurnTimeout;
  } else if (!absBelow(lag, config_.turnDivergenceRad) &&
             absBelow(observer_.psiRateRadPerS(), kQuietTurnRadPerS) &&
             absBelow(observer_.phiRateRadPerS(), kQuietTurnRadPerS)) {
    // The plan more than the bound ahead while the gyro shows no rate at all (a turn in
    // progress is at least v / R = 0.06 rad/s: 0.05 m/s in 1.5 D of 22 in): a frozen gyro, or
    // one that answers with the same sample, whose turn the rotation feedback would drive into
    // the wall (30 deg of tilt about a second later). A body that lags while it moves, as in
    // the surge at a dry branch opening (the odometry runs ahead), goes on.
    fault_ = ControlFault::TurnDiverged;
  }
}

}  // namespace robot
