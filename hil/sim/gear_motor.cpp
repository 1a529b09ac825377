// hil/sim/gear_motor.cpp — gear motor + wheel drive train (paper eq. (4)).
// SPDX-License-Identifier: Apache-2.0
#include "hil/sim/gear_motor.hpp"

#include <cmath>

namespace hil::sim {

GearMotor::GearMotor(const MotorParams& motor, const BodyParams& body, double stepS)
    : stepS_(stepS),
      resistanceOhm_(motor.resistanceOhm),
      torqueConstant_(motor.backEmfConstantVsPerRad),
      gearRatio_(motor.gearRatio),
      efficiency_(motor.gearEfficiency),
      frictionAtWheelNmsPerRad_(motor.viscousFrictionNmsPerRad * motor.gearRatio * motor.gearRatio),
      wheelInertiaKgM2_(body.wheelInertiaKgM2 +
                        motor.rotorInertiaKgM2 * motor.gearRatio * motor.gearRatio) {
  const double tauS = motor.inductanceH / motor.resistanceOhm;
  decay_ = std::exp(-stepS / tauS);
  beta_ = (tauS / stepS) * (1.0 - decay_);
  prepare(0.0);
}

void GearMotor::prepare(double voltageV, double torqueFactor) {
  voltageV_ = voltageV;
  // i_mean = (1 - beta) (V - k N omega') / R + beta i0, torque = eta N k i_mean - N^2 b omega'.
  const double gain = efficiency_ * torqueFactor * gearRatio_ * torqueConstant_;
  freeTorqueNm_ = gain * ((1.0 - beta_) * voltageV / resistanceOhm_ + beta_ * currentA_);
  torqueSlopeNmsPerRad_ = gain * (1.0 - beta_) * torqueConstant_ * gearRatio_ / resistanceOhm_ +
                          frictionAtWheelNmsPerRad_;
  effectiveInertiaKgM2_ = wheelInertiaKgM2_ + stepS_ * torqueSlopeNmsPerRad_;
}

void GearMotor::finish(double wheelSpeedNextRadps) {
  const double steadyA =
      (voltageV_ - torqueConstant_ * gearRatio_ * wheelSpeedNextRadps) / resistanceOhm_;
  meanCurrentA_ = steadyA + (currentA_ - steadyA) * beta_;
  currentA_ = steadyA + (currentA_ - steadyA) * decay_;
  wheelTorqueNm_ = freeTorqueNm_ - torqueSlopeNmsPerRad_ * wheelSpeedNextRadps;
  wheelAngleRad_ += stepS_ * wheelSpeedNextRadps;
  wheelSpeedRadps_ = wheelSpeedNextRadps;
}

void GearMotor::stepUnloaded(double voltageV) {
  prepare(voltageV);
  const double next =
      (wheelInertiaKgM2_ * wheelSpeedRadps_ + stepS_ * freeTorqueNm_) / effectiveInertiaKgM2_;
  finish(next);
}

double GearMotor::noLoadWheelSpeedRadps(double voltageV) const {
  // eta N k (V - k N w)/R = N^2 b w  ->  w = eta N k V / (eta N^2 k^2 + R N^2 b).
  const double n = gearRatio_;
  const double k = torqueConstant_;
  return efficiency_ * n * k * voltageV /
         (efficiency_ * n * n * k * k + resistanceOhm_ * frictionAtWheelNmsPerRad_);
}

}  // namespace hil::sim
