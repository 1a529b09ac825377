// apps/robot/control/wheel_pid.cpp — wheel speed PID (docs/control.md, "Wheel PIDs").
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/control/wheel_pid.hpp"

#include "apps/robot/control/float_math.hpp"

namespace robot {

WheelPid::WheelPid(const WheelPidGains& gains, float periodS) { configure(gains, periodS); }

void WheelPid::configure(const WheelPidGains& gains, float periodS) {
  gains_ = gains;
  kiStep_ = gains.kiDutyPerRad * periodS;
  // Filtered derivative: D(k) = keep D(k-1) - (kd / tau) (y(k) - y(k-1)), the backward-Euler
  // form of kd s / (tau s + 1) on -y with the 1/dt of the difference folded into kd / tau.
  const float keep = 1.0f - periodS / gains.derivativeFilterS;
  derivativeKeep_ = keep < 0.0f ? 0.0f : keep;
  derivativeGain_ = gains.kdDutyS2PerRad / gains.derivativeFilterS;
  hasDerivative_ = gains.kdDutyS2PerRad != 0.0f;
  if (!hasDerivative_) {
    derivativeDuty_ = 0.0f;
  }
  integralLimitDuty_ = toDuty(gains.outputMaxDuty - gains.outputMinDuty);
  maxDuty_ = toDuty(gains.outputMaxDuty);
  minDuty_ = toDuty(gains.outputMinDuty);
}

void WheelPid::reset() {
  integralDuty_ = 0;
  derivativeDuty_ = 0.0f;
  hasMeasurement_ = false;
  saturated_ = false;
}

Real WheelPid::update(const PidErrorTerms& terms, Real measuredRadPerS, Real feedforwardDuty) {
  Real base = feedforwardDuty + terms.proportionalDuty;
  if (hasDerivative_) {
    if (hasMeasurement_) {
      // On the measurement, not the error: a set-point step gives no derivative kick.
      derivativeDuty_ = derivativeKeep_ * derivativeDuty_ -
                        derivativeGain_ * (measuredRadPerS - lastMeasuredRadPerS_);
    }
    base += derivativeDuty_;
  }
  lastMeasuredRadPerS_ = measuredRadPerS;
  hasMeasurement_ = true;
  const Duty duty =
      updateDuty(toDuty(base), toDuty(terms.integralStepDuty), signOf(terms.errorRadPerS));
  if (saturated_) {
    return duty == maxDuty_ ? gains_.outputMaxDuty : gains_.outputMinDuty;
  }
  return dutyToReal(duty);
}

void WheelPid::track(Real outputNowDuty, Real setpointRadPerS, Real measuredRadPerS,
                     Real feedforwardDuty) {
  const Real output = clampF(outputNowDuty, static_cast<Real>(gains_.outputMinDuty),
                             static_cast<Real>(gains_.outputMaxDuty));
  derivativeDuty_ = 0.0f;
  lastMeasuredRadPerS_ = measuredRadPerS;
  hasMeasurement_ = true;
  const Real errorRadPerS = setpointRadPerS - measuredRadPerS;
  // update() adds ki dt e before it outputs: leave that step out here.
  integralDuty_ = toDuty(output - feedforwardDuty - gains_.kpDutyPerRadPerS * errorRadPerS -
                         kiStep_ * errorRadPerS);
  saturated_ = false;
}

}  // namespace robot
