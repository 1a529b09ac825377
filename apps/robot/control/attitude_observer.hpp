// apps/robot/control/attitude_observer.hpp — the robot's observer: tilt (phi, psi) and tilt
// rates in the wheel frame B from the MPU-6050, the roll about the pipe axis, and speed and
// odometry from the three wheel encoders with slip checks (seed paper Fig. 18 "observer").
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/robot/control/scalar.hpp"

namespace robot {

/// Health flags of the observer (bit set = condition present in the latest step).
namespace observer_health {
constexpr uint8_t kAccelSaturated = 0x01;  ///< an accel axis at the range limit: not fused
constexpr uint8_t kGyroSaturated = 0x02;   ///< a gyro axis at the range limit: rate held
constexpr uint8_t kImuNonFinite = 0x04;    ///< NaN/inf in the sample: sample dropped
constexpr uint8_t kImuStale = 0x08;        ///< no fresh IMU sample for more than kImuStaleMs
constexpr uint8_t kWheelSlip = 0x10;       ///< one wheel differs from the median
constexpr uint8_t kAxialSlip = 0x20;       ///< wheel acceleration disagrees with the IMU's
constexpr uint8_t kRollUnknown = 0x40;     ///< no valid gravity sample seen yet
constexpr uint8_t kPitchGated = 0x80;      ///< accelerometer tilt far from the estimate: not fused
/// Flags that make the attitude unusable for the stabiliser.
constexpr uint8_t kAttitudeInvalid = kImuNonFinite | kImuStale | kRollUnknown;
}  // namespace observer_health

/// Fixed configuration of the observer (the defaults are the robot of hil/sim/params/robot.yaml).
struct ObserverConfig {
  float wheelRadiusM = 0.03f;           ///< r_w
  float accelRangeMps2 = 19.6133f;      ///< configured full scale (AFS_SEL 0: 2 g)
  float gyroRangeRadPerS = 4.36332f;    ///< configured full scale (FS_SEL 0: 250 deg/s)
  float pitchCrossoverS = 0.5f;         ///< complementary filter time constant, 0.05..5 s
  float yawLeakS = 0.2f;                ///< leak of the unobservable tilt component, 0.1..20 s
  float rollFilterS = 2.0f;             ///< low-pass of the gravity direction for the roll
  float contactRadiusM = 0.1778f;       ///< R_c = D/2 of the pipe (14 in)
  float slipThresholdMps = 0.08f;       ///< wheel vs median, after the tilt-rate differential
  float axialSlipThresholdMps2 = 1.5f;  ///< wheel vs IMU axial acceleration (also the gate)
  /// Lost contact: one tilt-corrected wheel this far from the median (checked every step), m/s.
  float lostContactThresholdMps = 0.1f;
};

/// Complementary attitude filter and wheel odometry, stepped once per control period.
/// Cost per step: about 12 float operations every step plus at most 8 in the step's slot, one
/// more every second step for the lost-contact check (about 10 more while the wheels are apart
/// or one is lost); no division or transcendental call (the roll update is spread over steps:
/// one sqrtf in one, one division in another).
class AttitudeObserver {
 public:
  /// A fresh IMU sample older than this counts as stale, ms.
  static constexpr uint16_t kImuStaleMs = 20;
  /// The roll's sine and cosine are recomputed from the filtered gravity every this many roll
  /// updates (kSlots steps each: 0.4 s).
  static constexpr uint8_t kRollUpdateSteps = 20;
  /// The slow parts (accelerometer fusion, yaw leak, speed filter, roll, bias) run in turn,
  /// one per step, each every this many steps (50 Hz): the cost of a step stays flat.
  static constexpr uint8_t kSlots = 4;
  /// Slip checks (one per kSlots steps) in a row a wheel must differ from the median before
  /// kWheelSlip is raised: 40 ms.
  static constexpr uint8_t kSlipConfirmSlots = 2;
  /// Lost contact: steps in a row a wheel must be apart (lostContactThresholdMps) before it is
  /// taken as free of the wall (10 ms), and steps in a row back within it before it is taken as
  /// in contact again (50 ms).
  static constexpr uint8_t kLostConfirmSteps = 2;
  static constexpr uint8_t kRegainConfirmSteps = 10;
  /// Steps a lost wheel may read against the body's motion before it is taken for a reversed
  /// encoder instead (100 ms).
  static constexpr uint8_t kAgainstSteps = 20;
  /// lostWheel() when every wheel is in contact.
  static constexpr uint8_t kNoWheel = 3;
  /// Quiet standstill slots whose gyro mean is the start-up bias calibration (1.28 s), in two
  /// halves whose means must agree.
  static constexpr uint8_t kBiasCalibrationSlots = 64;
  /// Slots (of kSlots steps) the accelerometer gate must stay shut before the estimate is
  /// re-seeded from the accelerometer: 2 s.
  static constexpr uint16_t kGateResetSlots = 100;

  explicit AttitudeObserver(const ObserverConfig& config = ObserverConfig());

  /// Precomputes the per-step coefficients for `periodS` (> 0; one division each). Called by
  /// the constructor with 5 ms and by step() when the period changes.
  void setPeriod(float periodS);

  /// Clears the estimates (tilt 0, roll unknown, odometry 0).
  void reset();

  /// One step. `accelMps2`, `gyroRadPerS`: body-frame specific force and rates as the MPU-6050
  /// reports them in B (x along the pipe, y through wheel 1); `imuFresh`: a new sample arrived
  /// since the previous step; `wheelRadPerS`: the three wheel speeds (+ = forward);
  /// `periodS`: time since the previous step (the coefficients are recomputed if it changed).
  /// The roll and the gyro bias are only learnt while the body is quiet (rates and axial
  /// acceleration small; the bias only with the wheels stopped).
  void step(const float accelMps2[3], const float gyroRadPerS[3], bool imuFresh,
            const float wheelRadPerS[3], float periodS);

  /// Tilt about z of B relative to the pipe axis, rad (small-angle estimate).
  Real phiRad() const { return phiRad_; }
  /// Tilt about y of B, rad.
  Real psiRad() const { return psiRad_; }
  /// d(phi)/dt, rad/s (gyro z less its bias).
  Real phiRateRadPerS() const { return phiRateRadPerS_; }
  /// d(psi)/dt, rad/s (gyro y less its bias).
  Real psiRateRadPerS() const { return psiRateRadPerS_; }
  /// The LQR state x = [phi, psi, phi_dot, psi_dot].
  void state(Real x[4]) const {
    x[0] = phiRad_;
    x[1] = psiRad_;
    x[2] = phiRateRadPerS_;
    x[3] = psiRateRadPerS_;
  }

  /// Roll of B about the pipe axis (wheel 1's angle from left toward up), rad, -pi..pi.
  /// Calls atan2f: for telemetry and phase changes, not for the 200 Hz path.
  Real rollRad() const;
  Real sinRoll() const { return sinRoll_; }
  Real cosRoll() const { return cosRoll_; }

  /// Speed along the pipe from the wheels, m/s (mean; median when a wheel slips).
  Real speedMps() const { return speedMps_; }
  /// Distance travelled since reset(), m.
  Real distanceM() const { return distanceM_; }
  /// Axial acceleration from the filtered wheel speed, m/s^2.
  Real wheelAccelMps2() const { return wheelAccelMps2_; }

  /// The slow part (0..kSlots-1) the latest step() ran: 0 accelerometer fusion and bias, 1 slip
  /// check, 2 pitch correction and yaw leak, 3 speed filter, odometry and roll. A caller with
  /// slow work of its own can put it into the lightest slot.
  uint8_t slotRun() const { return static_cast<uint8_t>((slot_ + kSlots - 1U) & (kSlots - 1U)); }

  /// The wheel speeds less the tilt-rate part the gyro predicts, rad/s, and their median, as
  /// the latest slip check (slot 1) or lost-contact check formed them: what each wheel reads
  /// with the body's motion alone (HealthMonitor's encoder checks).
  const Real* correctedWheelsRadPerS() const { return corrected_; }
  Real correctedMedianRadPerS() const { return correctedMedian_; }

  /// The wheel that has lost its traction (free of the wall over an opening, or spinning on a
  /// slippery patch), or kNoWheel: checked every step, a tilt-corrected wheel apart from the
  /// median of the three by lostContactThresholdMps in kLostConfirmSteps steps in a row; back
  /// once within it for kRegainConfirmSteps steps in a row (docs/control.md, "Lost contact").
  /// While a wheel is lost the speed is the mean of the other two, and neither the yaw leak nor
  /// the gyro bias in motion is run.
  uint8_t lostWheel() const { return lostWheel_; }

  /// observer_health flags of the latest step.
  uint8_t health() const { return health_; }
  bool attitudeValid() const { return (health_ & observer_health::kAttitudeInvalid) == 0; }

  /// Re-references the tilt after the pipe itself turned by `angleRad` about the B-frame axis
  /// (0, axisY, axisZ) (unit), at the end of a turn: the part about the horizontal transverse
  /// axis becomes the pipe's inclination (the accelerometer's pitch is read about it from now
  /// on, linear in the tilt; beyond 60 deg of inclination it is not read and the pitch leaks to
  /// zero instead), the part about the vertical is dropped with the yaw estimate.
  void rotateReference(Real axisY, Real axisZ, Real angleRad);
  /// While `held`, the accelerometer's pitch is not fused (gyro only): for a turn that changes
  /// the pipe's inclination, whose pitch the accelerometer reads against the old pipe's.
  void holdPitch(bool held) { pitchHeld_ = held; }
  /// Whether the lost-contact check runs (the straight phases; in a turn the wheels' planned
  /// differential and the gyro's lag behind it at the turn's start are not slip): off, no wheel
  /// is lost.
  void checkContactWhile(bool on) {
    contactCheckOn_ = on;
    if (!on) {
      lostWheel_ = kNoWheel;
      lostCandidate_ = kNoWheel;
    }
  }
  bool pitchHeld() const { return pitchHeld_; }
  /// Inclination of the pipe in the observable plane that the turns so far added, rad.
  Real pipePitchRad() const { return pipePitchRad_; }

  /// Allows the bias to be learnt while the robot moves (a slow filter of the mean rate): only
  /// where the true tilt rates average to zero, i.e. in a straight pipe with the tilt held, not
  /// in a fitting or a stabilisation transient. Set by the controller.
  void learnBiasInMotion(bool allowed) { biasLearningInMotion_ = allowed; }
  /// The start-up calibration is complete: kBiasCalibrationSlots quiet standstill samples.
  bool biasCalibrated() const { return biasCalibrationSlots_ >= kBiasCalibrationSlots; }
  /// Gyro bias estimate about y and z, rad/s: the mean of the first quiet standstill samples,
  /// then tracked at every quiet standstill (4-s filter) and in straight motion (60 s).
  Real gyroBiasYRadPerS() const { return biasYRadPerS_; }
  Real gyroBiasZRadPerS() const { return biasZRadPerS_; }

 private:
  void checkSample(const float accelMps2[3], const float gyroRadPerS[3], bool imuFresh);
  void fuseAccel(Real accelXMps2);
  void correctWheels(const float wheelRadPerS[3]);
  void checkContact(const float wheelRadPerS[3]);
  void checkSlip();
  void learnBias(bool stopped);
  void stepRoll(Real accelY, Real accelZ);
  void setPitchCorrection(Real pitchRad);
  void setPipePitch(Real pipePitchRad);

  ObserverConfig config_;
  Real periodS_ = 0.0f;
  // Per-step coefficients (setPeriod(), updateRollTerms()): no division in step(). "Slot"
  // gains are for work done every kSlots steps.
  Real accelLimitMps2_ = 0.0f;
  Real gyroLimitRadPerS_ = 0.0f;
  Real slotPeriodS_ = 0.0f;     // kSlots dt
  Real pitchGain_ = 0.0f;       // kSlots dt / pitchCrossoverS
  Real yawLeak_ = 0.0f;         // kSlots dt / yawLeakS
  Real rollGain_ = 0.0f;        // kSlots dt / rollFilterS
  Real biasGain_ = 0.0f;        // kSlots dt / 4 s
  Real motionBiasGain_ = 0.0f;  // kSlots dt / 60 s
  Real speedGain_ = 0.0f;       // kSlots dt / 40 ms
  Real slipThresholdRadPerS_ = 0.0f;
  Real lostThresholdRadPerS_ = 0.0f;
  Real speedPerTwoWheelsM_ = 0.0f;  // r_w / 2
  Real tiltYPerRad_ = 0.0f;         // R_c / r_w sqrt(3)/2: wheel rad/s per rad/s of omega_y
  Real tiltZPerRad_ = 0.0f;         // R_c / r_w
  Real pitchGateRad_ = 0.0f;        // axialSlipThresholdMps2 / g
  Real speedPerWheelSumM_ = 0.0f;   // r_w / 3
  uint16_t staleSteps_ = 0;         // kImuStaleMs in steps

  Real phiRad_ = 0.0f;
  Real psiRad_ = 0.0f;
  Real pipePitchRad_ = 0.0f;
  // The pitch measurement p = (f_x - a) pitchPerAccel_ - pipePitchOffset_, linear about the
  // pipe's inclination: 1 / (g cos incl) and tan incl; both 0 where gravity shows no pitch.
  Real pitchPerAccel_ = 0.0f;
  Real pipePitchOffset_ = 0.0f;
  bool pitchHeld_ = false;
  Real pitchCorrectionPhiRad_ = 0.0f;  // computed in slot 0, applied in slot 2: pitch sin roll
  Real pitchCorrectionPsiRad_ = 0.0f;  // and pitch cos roll
  Real phiRateRadPerS_ = 0.0f;
  Real psiRateRadPerS_ = 0.0f;
  Real gyroYRadPerS_ = 0.0f;  // last good raw rates
  Real gyroZRadPerS_ = 0.0f;
  Real biasYRadPerS_ = 0.0f;
  Real biasZRadPerS_ = 0.0f;
  Real biasHalfSums_[2][2] = {{0.0f, 0.0f}, {0.0f, 0.0f}};  // calibration halves' y, z sums
  uint8_t biasCalibrationSlots_ = 0;
  bool biasLearningInMotion_ = false;

  Real gravityYMps2_ = 0.0f;  // low-passed specific force in the y-z plane
  Real gravityZMps2_ = 0.0f;
  Real rollNorm2_ = 0.0f;  // staged roll update: |g|^2, |g|, 1/|g|
  Real rollNorm_ = 0.0f;
  Real sinRoll_ = 1.0f;  // roll 90 deg until known
  Real cosRoll_ = 0.0f;
  uint8_t rollStage_ = 0;
  uint8_t rollCountdown_ = 0;
  uint8_t slot_ = 0;
  bool rollKnown_ = false;
  bool pitchKnown_ = false;
  bool accelOk_ = false;
  bool gyroOk_ = false;

  Real speedMps_ = 0.0f;
  Real filteredSpeedMps_ = 0.0f;
  Real wheelAccelMps2_ = 0.0f;
  Real distanceM_ = 0.0f;

  uint16_t stepsSinceImu_ = 0;
  uint16_t gateClosedSteps_ = 0;  // slots the gate has been shut
  uint8_t slipSlots_ = 0;
  uint8_t lostWheel_ = kNoWheel;
  bool contactCheckOn_ = true;
  uint8_t lostCandidate_ = kNoWheel;
  uint8_t contactSteps_ = 0;         // lost: steps in a row back in contact; else steps apart
  uint8_t againstSteps_ = 0;         // lost: steps in a row reading against the body's motion
  uint8_t againstWheel_ = kNoWheel;  // the wheel againstSteps_ counts for
  uint8_t notFreeWheel_ = kNoWheel;  // read against it while lost: not lost again until agreed
  Real slipFreeSpeedMps_ = 0.0f;
  Real corrected_[3] = {0.0f, 0.0f, 0.0f};
  Real correctedMedian_ = 0.0f;
  uint8_t correctedMiddle_ = 0;
  uint8_t health_ = observer_health::kRollUnknown;
  uint8_t sampleHealth_ = 0;
};

}  // namespace robot
