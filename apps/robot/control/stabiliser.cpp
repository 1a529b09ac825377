// apps/robot/control/stabiliser.cpp — u = -K x, limits and the force-to-duty conversion.
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/control/stabiliser.hpp"

#include "apps/robot/control/float_math.hpp"
#include "kernel/progmem.hpp"

namespace robot {

namespace {

bool near(Real a, Real b, Real tolerance) { return absF(a - b) <= tolerance; }

}  // namespace

Stabiliser::Stabiliser() {
  Real largest = 0.0f;
  for (uint8_t i = 0; i < kLqrInputCount; ++i) {
    for (uint8_t j = 0; j < kLqrStateCount; ++j) {
      gain_[i][j] = kernel::progmemRead(&kLqrGain[i][j]);
      largest = absF(gain_[i][j]) > largest ? absF(gain_[i][j]) : largest;
    }
  }
  // The wheel geometry (sum of the columns zero, sin 0 = 0) gives this structure; the generated
  // gains are rounded to six digits, hence the tolerance.
  const Real tolerance = 1e-5f * largest;
  const Real(&k)[kLqrInputCount][kLqrStateCount] = gain_;
  structured_ =
      near(k[0][1], 0.0f, tolerance) && near(k[0][3], 0.0f, tolerance) &&
      near(k[1][0], -0.5f * k[0][0], tolerance) && near(k[2][0], -0.5f * k[0][0], tolerance) &&
      near(k[1][2], -0.5f * k[0][2], tolerance) && near(k[2][2], -0.5f * k[0][2], tolerance) &&
      near(k[2][1], -k[1][1], tolerance) && near(k[2][3], -k[1][3], tolerance);
  setBatteryVoltage(12.0f);
}

void Stabiliser::updateBattery() {
  // One stage per allowed call, so that no control step carries more than two float
  // operations of it: the clamp and the change, the new force per duty, the new band, two
  // Newton steps in two stages each, the limit, the gains in duty in two.
  switch (stage_) {
    case 1: {
      // Integer compares on the order keys (a NaN reading is clamped to the lower limit).
      const auto key = orderKey(newBatteryV_);
      Real volts = newBatteryV_;
      if (!(key > orderKey(static_cast<Real>(kMinBatteryV))) || nonFinite(newBatteryV_)) {
        volts = kMinBatteryV;
      } else if (key > orderKey(static_cast<Real>(kMaxBatteryV))) {
        volts = kMaxBatteryV;
      }
      const auto voltsKey = orderKey(volts);
      if (haveScale_ && voltsKey > bandLowKey_ && voltsKey < bandHighKey_) {
        stage_ = 0;  // outside the band only before the clamp
        break;
      }
      const Real changeV = volts - batteryV_;
      batteryV_ = volts;
      if (!haveScale_ || !absBelow(changeV, static_cast<Real>(kNewtonRangeV))) {
        // A jump (or the first reading): by division, at once.
        newForcePerDuty_ = kLqrDriveForcePerVoltNPerV * batteryV_;
        dutyPerN_ = 1.0f / newForcePerDuty_;
        haveScale_ = true;
        updateDutyGains();
        setBand();
        stage_ = 0;
        break;
      }
      // Two Newton steps y (2 - a y) from the previous reciprocal instead of a division: the
      // relative error e = 1 - a y0 is below 0.5 V / 9 V, e^4 below 1e-5.
      newDutyPerN_ = dutyPerN_;
      stage_ = 2;
      break;
    }
    case 2:
      newForcePerDuty_ = kLqrDriveForcePerVoltNPerV * batteryV_;
      stage_ = 3;
      break;
    case 3:
      setBand();
      stage_ = 4;
      break;
    case 4:
    case 6:
      newtonFactor_ = 2.0f - newForcePerDuty_ * newDutyPerN_;
      ++stage_;
      break;
    case 5:
      newDutyPerN_ = newDutyPerN_ * newtonFactor_;
      stage_ = 6;
      break;
    case 7:
      dutyPerN_ = newDutyPerN_ * newtonFactor_;
      stage_ = 8;
      break;
    case 8:
      limitDuty_ = toDuty(kLqrCorrectionMaxN * dutyPerN_);
      if (!structured_) {
        updateDutyGains();
        stage_ = 0;
        break;
      }
      stage_ = 9;
      break;
    case 9:
      dutyGain_[0][0] = gain_[0][0] * dutyPerN_;
      dutyGain_[0][2] = gain_[0][2] * dutyPerN_;
      stage_ = 10;
      break;
    default:
      dutyGain_[1][1] = gain_[1][1] * dutyPerN_;
      dutyGain_[1][3] = gain_[1][3] * dutyPerN_;
      stage_ = 0;
      break;
  }
}

void Stabiliser::setBand() {
  bandLowKey_ = orderKey(batteryV_ - kVoltageHysteresisV);
  bandHighKey_ = orderKey(batteryV_ + kVoltageHysteresisV);
}

void Stabiliser::updateDutyGains() {
  limitDuty_ = toDuty(kLqrCorrectionMaxN * dutyPerN_);
  if (structured_) {
    dutyGain_[0][0] = gain_[0][0] * dutyPerN_;
    dutyGain_[0][2] = gain_[0][2] * dutyPerN_;
    dutyGain_[1][1] = gain_[1][1] * dutyPerN_;
    dutyGain_[1][3] = gain_[1][3] * dutyPerN_;
    return;
  }
  for (uint8_t i = 0; i < kLqrInputCount; ++i) {
    for (uint8_t j = 0; j < kLqrStateCount; ++j) {
      dutyGain_[i][j] = gain_[i][j] * dutyPerN_;
    }
  }
}

void Stabiliser::compute(const Real x[kLqrStateCount], Real dutyCorrection[kLqrInputCount]) {
  Duty d[kLqrInputCount];
  computeDuty(x, d);
  for (uint8_t i = 0; i < kLqrInputCount; ++i) {
    dutyCorrection[i] = dutyToReal(d[i]);
  }
}

}  // namespace robot
