// apps/robot/control/motion_controller.hpp — the robot's motion controller: observer, LQR
// stabiliser and wheel PIDs combined per phase of MotionCommand (seed paper V.B: Fig. 18 in a
// straight pipe, the turn trajectory generator and error check of Fig. 21), one step per 5 ms.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/robot/control/attitude_observer.hpp"
#include "apps/robot/control/health_monitor.hpp"
#include "apps/robot/control/motion_command.hpp"
#include "apps/robot/control/stabiliser.hpp"
#include "apps/robot/control/wheel_pid.hpp"

namespace robot {

/// Everything one control step reads, in SI units.
struct ControlInputs {
  MotionCommand command;
  float accelMps2[3];     ///< MPU-6050 specific force in B, m/s^2
  float gyroRadPerS[3];   ///< MPU-6050 rates in B, rad/s
  bool imuFresh;          ///< a new IMU sample arrived since the previous step
  float wheelRadPerS[3];  ///< wheel speeds (drivers::EncoderSpeeds), rad/s, + = forward
  float batteryV;         ///< battery terminal voltage for the duty scale, V
  /// The battery reading for the low-battery failsafe, V (robot::batteryReadingV); negative:
  /// no reading, not checked.
  float batteryReadingV = -1.0f;
};

/// What one control step produces.
struct ControlOutputs {
  float duty[3];           ///< H-bridge duty per motor, -1..1 (0 when disarmed)
  bool armBridges;         ///< false: the app disables the H-bridges
  MotionPhase phase;       ///< the phase running now (TrackSpeed after a completed turn)
  ControlFault fault;      ///< None unless the controller stopped itself or refuses to move
  bool turnComplete;       ///< the commanded turn reached its rotation (until the next command)
  bool stabiliserActive;   ///< the LQR correction is applied (straight phases, attitude valid)
  uint8_t observerHealth;  ///< observer_health flags
};

/// Tuning of the controller (defaults: the robot of hil/sim/params/robot.yaml in 14 in).
struct MotionControllerConfig {
  ObserverConfig observer;
  WheelPidGains pid;
  float wheelRadiusM = 0.03f;
  float contactRadiusM = 0.1778f;          ///< R_c = D/2 of the pipe (14 in)
  float feedforwardVPerRadPerS = 0.2308f;  ///< 12 V / 52 rad/s: the no-load speed line
  float speedRampMps2 = 0.2f;              ///< set-point slope, > 0
  float handoverS = 0.2f;  ///< LQR fade-in / old differential fade-out on a phase change, > 0
  float maxSpeedMps = 1.5f;
  float turnRadiusM = 0.5334f;          ///< centreline radius of the fitting (1.5 D of a bend)
  float turnSpeedMps = 0.15f;           ///< speed through a fitting when the command gives none
  float turnRotationGainPerS = 3.0f;    ///< rotation error feedback of the turn generator
  float turnRateSlewRadPerS2 = 1.0f;    ///< slew of the generator's feed-forward turn rate
  float turnToleranceRad = 0.0872665f;  ///< 5 deg: the turn is complete within this
  float turnTimeMarginS = 3.0f;         ///< bound = 2 x planned duration + this
  /// A turn whose planned rotation is more than this ahead of (or behind) the measured one
  /// while the gyro shows no rate faults (TurnDiverged), rad: 10 deg.
  float turnDivergenceRad = 0.174533f;
  float imuLossFaultS = 0.1f;
  /// The first move waits at most this long for the gyro bias calibration, s (< 300).
  float calibrationWaitS = 3.0f;
  /// Straight motion with the LQR on for this long before the gyro bias is learnt in motion,
  /// s (< 300): the stabilisation transient is over.
  float biasSettleS = 3.0f;
  /// A wheel that has lost its traction (AttitudeObserver::lostWheel) gets at most this much
  /// duty away from the no-load duty of the body's speed, duty.
  float lostWheelDutyMargin = 0.1f;
};

/// The motion controller. Pure logic (no I/O): the app feeds ControlInputs every period and
/// applies ControlOutputs. Cost of step() in TrackSpeed on the ATmega2560: docs/control.md.
class MotionController {
 public:
  explicit MotionController(const MotionControllerConfig& config = MotionControllerConfig());

  /// Sets the fitting geometry for the next turn: the pipe's contact radius (D/2) and the
  /// centreline radius of the fitting (e.g. 1.5 D for a bend, 0.75 D for a tee branch), m. A
  /// turn under way keeps the geometry it started with.
  void setTurnGeometry(float contactRadiusM, float turnRadiusM);
  /// The command of the next step is a new one even if its phase is the one running (a second
  /// turn after a completed one, a repeated turn command): its phase is entered afresh, so a
  /// Turn starts the turn generator again. Without it only a change of phase does.
  void commandIsNew() { commandIsNew_ = true; }

  /// One control step; `dtS` is the time since the previous step (nominal 0.005 s).
  ControlOutputs step(const ControlInputs& in, float dtS);

  const AttitudeObserver& observer() const { return observer_; }
  const HealthMonitor& health() const { return health_; }
  const Stabiliser& stabiliser() const { return stabiliser_; }
  const WheelPid& pid(uint8_t wheel) const { return pid_[wheel]; }
  /// Speed set-point after the ramp, m/s.
  Real rampedSpeedMps() const { return rampSpeedMps_; }
  /// Turn: rotation measured about the turn axis since the turn started, rad.
  Real turnRotationRad() const { return turnRotationRad_; }
  /// Turn: rotation the generator plans now, rad.
  Real turnPlannedRad() const { return turnPlannedRad_; }
  /// Turn: seconds since it started, and its bound.
  Real turnElapsedS() const { return static_cast<Real>(turnSteps_) * periodS_; }
  Real turnTimeoutS() const { return turnTimeoutS_; }

 private:
  void setPeriod(float periodS);
  void updateWheelPerRate();
  void enter(MotionPhase phase, const ControlInputs& in);
  void handOverToStraight();
  Real feedforwardScale();
  void startTurn(const MotionCommand& command);
  void stepTurn(float wheelSetpointRadPerS[3]);
  void stepActive(const ControlInputs& in, ControlOutputs& out);
  void stepStraight(ControlOutputs& out);
  void stepLostContact(uint8_t lost, Duty correction[3], ControlOutputs& out);
  void limitLostWheel(uint8_t lost, ControlOutputs& out);

  MotionControllerConfig config_;
  AttitudeObserver observer_;
  HealthMonitor health_;
  Stabiliser stabiliser_;
  WheelPid pid_[3];

  Real periodS_ = 0.0f;
  DutyStep rampStep_;          // speed ramp per step, m/s
  uint16_t rampCarry_ = 0;     // its remainders summed
  uint32_t blendStepQ32_ = 0;  // 2^32 / blendSteps_
  uint8_t blendSteps_ = 1;     // hand-over steps, handoverS / period
  Real inverseWheelRadiusPerM_ = 0.0f;
  Real proportionalPerMps_ = 0.0f;  // kp / r_w
  Real integralStepPerMps_ = 0.0f;  // ki dt / r_w
  Real feedforwardPerMpsN_ = 0.0f;  // feed-forward V/(rad/s) * 2.358 N/V / r_w
  Real contactRadiusM_ = 0.0f;      // of the turn under way (or the last one)
  Real turnRadiusM_ = 0.0f;
  Real nextContactRadiusM_ = 0.0f;  // for the next turn (setTurnGeometry)
  Real nextTurnRadiusM_ = 0.0f;
  bool commandIsNew_ = false;
  uint16_t calibrationWaitSteps_ = 0;  // steps waited for the bias calibration
  uint16_t calibrationWaitLimit_ = 0;
  uint16_t straightSteps_ = 0;  // straight steps with the LQR on, up to straightSettleSteps_
  uint16_t straightSettleSteps_ = 0;

  MotionPhase commandPhase_ = MotionPhase::Idle;  // the command's phase at the previous step
  MotionPhase phase_ = MotionPhase::Idle;
  ControlFault fault_ = ControlFault::None;
  bool turnComplete_ = false;
  Real targetSpeedMps_ = 0.0f;
  Real holdTravelM_[3] = {0.0f, 0.0f, 0.0f};  // HoldStill: each wheel's travel since latched
  Real holdStepM_ = 0.0f;                     // period x wheel radius
  bool holdLatched_ = false;
  Real heldMomentDuty_ = 0.0f;  // the LQR corrections' spread, low-passed while all touch  //
                                // HoldStill: the ramp has come down and the place is set
  Real rampSpeedMps_ = 0.0f;    // dutyToReal(rampQ_)
  Duty rampQ_ = 0;              // the ramped set-point, m/s
  Duty targetQ_ = 0;            // toDuty(convertedTargetMps_)
  Real convertedTargetMps_ = 0.0f;
  Real lastDuty_[3] = {0.0f, 0.0f, 0.0f};
  Real attitudeInvalidS_ = 0.0f;
  Real feedforwardScale_ = 0.0f;     // duty per wheel rad/s of the feed-forward
  Real feedforwardDutyPerN_ = 0.0f;  // dutyPerN() the scale was computed for
  uint32_t blendQ32_ = 0;            // weight of the LQR correction in a hand-over, 2^-32
  uint8_t blendStepsLeft_ = 0;       // steps until the hand-over is complete
  Duty handoverDuty_[3] = {0, 0, 0};
  Duty lostMarginDuty_ = 0;

  Real turnAngleRad_ = 0.0f;
  Real turnAxisY_ = 0.0f;  // unit turn axis in B
  Real turnAxisZ_ = 0.0f;
  Real turnInverseRadiusPerM_ = 0.0f;
  Real turnStartDistanceM_ = 0.0f;
  Real turnRotationRad_ = 0.0f;
  Real turnPlannedRad_ = 0.0f;
  Real turnRateRadPerS_ = 0.0f;
  Real turnTimeoutS_ = 0.0f;
  uint32_t turnSteps_ = 0;         // steps since the turn began
  uint32_t turnTimeoutSteps_ = 0;  // turnTimeoutS_ in steps
  // Precomputed for the turn step: the axis times the period, the feed-forward rate's slew per
  // step, and wheel rad/s per rad/s of body rate about z (R_c / r_w) and y (sqrt(3)/2 R_c / r_w).
  Real turnAxisYPerStep_ = 0.0f;
  Real turnAxisZPerStep_ = 0.0f;
  Real turnRateSlewPerStep_ = 0.0f;
  Real wheelPerRateZ_ = 0.0f;
  Real wheelPerRateY_ = 0.0f;
};

}  // namespace robot
