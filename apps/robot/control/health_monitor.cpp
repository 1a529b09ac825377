// apps/robot/control/health_monitor.cpp — the failsafe checks (docs/control.md, "Failsafes").
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/control/health_monitor.hpp"

#include "apps/robot/control/float_math.hpp"

namespace robot {

using health_detail::increment;
using health_detail::kStoppedRadPerS;

namespace {

/// 5 deg/s over the standstill window, as a sum of rates.
constexpr Real kGyroImplausibleSumRadPerS =
    health_detail::kGyroImplausibleRadPerS * static_cast<float>(HealthMonitor::kGyroWindowSlots);

}  // namespace

void HealthMonitor::checkRest(const float wheelRadPerS[3], Real phiRateRadPerS, Real psiRateRadPerS,
                              float batteryReadingV) {
  checkGyro(wheelRadPerS, phiRateRadPerS, psiRateRadPerS);
  checkBattery(batteryReadingV);
}

inline void HealthMonitor::checkGyro(const float wheelRadPerS[3], Real phiRateRadPerS,
                                     Real psiRateRadPerS) {
  // With every wheel stopped the body cannot turn (its tilt rolls the wheels on the wall; a
  // rate below the stopped threshold is 0.05-0.1 rad/s and swings through zero): the mean
  // bias-corrected rate over the window is the bias the calibration could not take out.
  const bool stopped = absBelow(static_cast<Real>(wheelRadPerS[0]), kStoppedRadPerS) &&
                       absBelow(static_cast<Real>(wheelRadPerS[1]), kStoppedRadPerS) &&
                       absBelow(static_cast<Real>(wheelRadPerS[2]), kStoppedRadPerS);
  if (!stopped) {
    gyroSlots_ = 0;
    gyroSumPhi_ = 0.0f;
    gyroSumPsi_ = 0.0f;
    return;
  }
  gyroSumPhi_ += phiRateRadPerS;
  gyroSumPsi_ += psiRateRadPerS;
  if (++gyroSlots_ < kGyroWindowSlots) {
    return;
  }
  gyroImplausible_ = !absBelow(gyroSumPhi_, kGyroImplausibleSumRadPerS) ||
                     !absBelow(gyroSumPsi_, kGyroImplausibleSumRadPerS);
  gyroSlots_ = 0;
  gyroSumPhi_ = 0.0f;
  gyroSumPsi_ = 0.0f;
}

inline void HealthMonitor::checkBattery(float readingV) {
  if (orderKey(readingV) < 0) {
    batterySlots_ = 0;  // no reading: no verdict either way
    batteryBelow_ = false;
    return;
  }
  batteryBelow_ = lessF(readingV, kBatteryLowV);
  const bool beyond = batteryLow_ ? !lessF(readingV, kBatteryRecoverV)  // good again
                                  : lessF(readingV, kBatteryLowV);      // low
  batterySlots_ = beyond ? increment(batterySlots_) : 0;
  if (batterySlots_ >= kBatteryConfirmSlots) {
    batteryLow_ = !batteryLow_;
    batterySlots_ = 0;
  }
}

}  // namespace robot
