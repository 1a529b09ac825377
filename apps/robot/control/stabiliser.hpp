// apps/robot/control/stabiliser.hpp — the tilt LQR (seed paper Fig. 18, the high-level
// stabiliser): u = -K x with the gains of apps/robot/lqr_gains.hpp, limited per wheel and turned
// into duty corrections with the battery voltage (docs/control-design.md).
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/robot/control/float_math.hpp"
#include "apps/robot/control/scalar.hpp"
#include "apps/robot/lqr_gains.hpp"

namespace robot {

/// u = -K x, u_i clamped to +-kLqrCorrectionMaxN, duty_i = u_i / (kLqrDriveForcePerVoltNPerV V).
/// K is copied out of flash once. The duty scale 1 / (2.358 N/V * V) is folded into the gains
/// when the battery voltage moves by more than kVoltageHysteresisV (one division, 5 multiplies),
/// so compute() works in duty. When K has the structure of the 0/120/240-deg wheel geometry
/// (wheel 1 without psi terms, wheels 2 and 3 sharing -1/2 of wheel 1's phi terms and opposite
/// psi terms; the generated gains do), compute() takes 5 multiplies and 4 additions, else the
/// general 12 + 9; the limits are integer compares.
class Stabiliser {
 public:
  /// Lowest and highest battery voltage the duty scale is computed for, V (a reading outside
  /// is clamped: a dead ADC must not turn 1 N into a full duty).
  static constexpr float kMinBatteryV = 9.0f;
  static constexpr float kMaxBatteryV = 14.0f;
  /// Change of the battery reading that recomputes the duty scale, V.
  static constexpr float kVoltageHysteresisV = 0.05f;
  /// Changes smaller than this update the duty scale by Newton steps instead of a division, V.
  static constexpr float kNewtonRangeV = 0.5f;

  /// Copies K from PROGMEM; duty scale for 12 V until setBatteryVoltage().
  Stabiliser();

  /// Battery terminal voltage, V (clamped to kMinBatteryV..kMaxBatteryV), looked at every
  /// call with two integer compares against the hysteresis band. A reading outside it is
  /// latched and applied in ten stages, one per call with `stepAllowed`, so that the caller can
  /// put them where a step has time to spare: the clamp and the change, the new force per duty,
  /// the new band, two Newton steps in two stages each (the last publishes the duty scale), the
  /// limit, the gains in duty in two; readings are not looked at meanwhile. A jump beyond
  /// kNewtonRangeV (and the first reading) is applied in the first stage (one division).
  void setBatteryVoltage(float batteryV, bool stepAllowed = true) {
    // The common cases inline: nothing staged and the reading inside the band (two compares);
    // a reading outside latched; a change staged that waits for an allowed call.
    if (stage_ == 0) {
      if (haveScale_) {
        const auto key = orderKey(static_cast<Real>(batteryV));
        if (key > bandLowKey_ && key < bandHighKey_) {
          return;
        }
      }
      newBatteryV_ = batteryV;
      stage_ = 1;
      if (!haveScale_) {
        stepAllowed = true;  // the first reading: at once
      }
    }
    if (stepAllowed) {
      updateBattery();
    }
  }

  /// x = [phi rad, psi rad, phi_dot rad/s, psi_dot rad/s] -> per-wheel duty corrections.
  void compute(const Real x[kLqrStateCount], Real dutyCorrection[kLqrInputCount]);
  /// The same in Duty, for the wheel PIDs' fixed-point sums.
  void computeDuty(const Real x[kLqrStateCount], Duty dutyCorrection[kLqrInputCount]);

  /// The latest clamped force corrections u_i, N (one division: not for the 200 Hz path).
  Real forceN(uint8_t wheel) const { return dutyToReal(dutyCorrection_[wheel]) / dutyPerN_; }
  /// True when K has the wheel-geometry structure and compute() takes the short form.
  bool structured() const { return structured_; }
  /// Gain K[wheel][state] as copied from flash.
  Real gain(uint8_t wheel, uint8_t state) const { return gain_[wheel][state]; }
  /// Duty per N at the current battery voltage.
  Real dutyPerN() const { return dutyPerN_; }
  /// True when a wheel's correction was clamped in the latest compute().
  bool limited() const { return limited_; }

 private:
  void updateBattery();
  void updateDutyGains();
  void setBand();

  Real gain_[kLqrInputCount][kLqrStateCount];      // N/rad, N s/rad
  Real dutyGain_[kLqrInputCount][kLqrStateCount];  // gain_ * dutyPerN_
  Duty dutyCorrection_[kLqrInputCount] = {0, 0, 0};
  Duty limitDuty_ = 0;  // kLqrCorrectionMaxN * dutyPerN_
  Real batteryV_ = 0.0f;
  Real dutyPerN_ = 0.0f;
  bool structured_ = false;
  bool haveScale_ = false;
  Real newBatteryV_ = 0.0f;                    // the latched reading while a change is staged
  Real newDutyPerN_ = 0.0f;                    // the Newton iterate
  Real newForcePerDuty_ = 0.0f;                // kLqrDriveForcePerVoltNPerV * the new voltage
  decltype(orderKey(Real())) bandLowKey_ = 0;  // the hysteresis band around batteryV_
  decltype(orderKey(Real())) bandHighKey_ = 0;
  Real newtonFactor_ = 0.0f;  // 2 - a y of the Newton step under way
  uint8_t stage_ = 0;         // 0 idle; 1 change; 2 force; 3 band; 4..7 Newton; 8..10 limit, gains
  bool limited_ = false;
};

inline void Stabiliser::computeDuty(const Real x[kLqrStateCount],
                                    Duty dutyCorrection[kLqrInputCount]) {
  Duty u[kLqrInputCount];
  if (structured_) {
    // u1 = -a, u2 = a/2 - b, u3 = a/2 + b with a = K11 phi + K13 phi_dot, b = K22 psi + K24
    // psi_dot (1-based indices as in docs/control-design.md).
    const Duty a = toDuty(dutyGain_[0][0] * x[0] + dutyGain_[0][2] * x[2]);
    const Duty b = toDuty(dutyGain_[1][1] * x[1] + dutyGain_[1][3] * x[3]);
    const Duty half = halfDuty(a);
    u[0] = -a;
    u[1] = half - b;
    u[2] = half + b;
  } else {
    for (uint8_t i = 0; i < kLqrInputCount; ++i) {
      const Real* k = dutyGain_[i];
      u[i] = toDuty(-(k[0] * x[0] + k[1] * x[1] + k[2] * x[2] + k[3] * x[3]));
    }
  }
  bool limited = false;
  for (uint8_t i = 0; i < kLqrInputCount; ++i) {
    Duty d = u[i];
    if (d > limitDuty_ || d < -limitDuty_) {
      limited = true;
      d = clampDuty(d, -limitDuty_, limitDuty_);
    }
    dutyCorrection_[i] = d;
    dutyCorrection[i] = d;
  }
  limited_ = limited;
}

}  // namespace robot
