// hil/sim/gear_motor.hpp — one wheel's drive train: the gear motor of paper eq. (4) with its
// gearbox and the wheel inertia, stepped with an exact current update and an implicit back-EMF.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "hil/sim/robot_params.hpp"

namespace hil::sim {

/// Gear motor + gearbox + wheel.
///
/// Electrical (eq. (4)): L di/dt = V - R i - k_v N omega_w. Over one step of h seconds with the
/// wheel speed held, the current follows the exact exponential
///   i(h) = i_ss + (i0 - i_ss) e^(-h/tau_e),  i_ss = (V - k_v N omega)/R,  tau_e = L/R,
/// and its mean over the step is i_ss + (i0 - i_ss) beta, beta = (tau_e/h)(1 - e^(-h/tau_e)).
/// So L/R needs no electrical sub-steps, and the charge per step is exact for a held speed.
/// Mechanical: the wheel torque eta N k_v i_mean - N^2 b omega is taken at the end-of-step wheel
/// speed (linearly implicit), which makes it tau0 - c omega_next; the plant then solves the
/// contact forces with the effective inertia J' = J_w + h c.
class GearMotor {
 public:
  GearMotor(const MotorParams& motor, const BodyParams& body, double stepS);

  /// First half of a step: the torque model for terminal voltage `voltageV` (V, any sign).
  /// After this, wheelTorqueNm(omega) = freeTorqueNm() - torqueSlopeNmsPerRad() * omega.
  /// `torqueFactor` (0..1) scales what the gearbox passes of the motor's torque, both ways (a
  /// worn or slipping gearbox: the world's motorWeak fault); the current is the motor's own.
  void prepare(double voltageV, double torqueFactor = 1.0);
  double freeTorqueNm() const { return freeTorqueNm_; }
  double torqueSlopeNmsPerRad() const { return torqueSlopeNmsPerRad_; }
  /// J_w + h c, kg m^2: the inertia the contact solver uses.
  double effectiveInertiaKgM2() const { return effectiveInertiaKgM2_; }
  /// Wheel inertia including the reflected rotor, kg m^2.
  double wheelInertiaKgM2() const { return wheelInertiaKgM2_; }

  /// Second half: the wheel speed at the end of the step (rad/s, positive drives forward)
  /// is known; updates current and wheel angle.
  void finish(double wheelSpeedNextRadps);

  /// Sets the wheel speed (rad/s) without changing the current: initial conditions only.
  void setWheelSpeedRadps(double wheelSpeedRadps) { wheelSpeedRadps_ = wheelSpeedRadps; }

  /// A step with no wall contact (the wheel spins freely): prepare, solve, finish.
  void stepUnloaded(double voltageV);

  double currentA() const { return currentA_; }
  /// Mean current over the last step, A (what the battery supplies through the H-bridge).
  double meanCurrentA() const { return meanCurrentA_; }
  double wheelSpeedRadps() const { return wheelSpeedRadps_; }
  /// Integrated wheel angle, rad (what the encoder counts).
  double wheelAngleRad() const { return wheelAngleRad_; }
  /// Mean wheel torque of the last step, N m.
  double wheelTorqueNm() const { return wheelTorqueNm_; }

  /// Steady no-load wheel speed at `voltageV`, rad/s (for checks and docs).
  double noLoadWheelSpeedRadps(double voltageV) const;

 private:
  double stepS_;
  double resistanceOhm_;
  double torqueConstant_;  // k_v = k_t
  double gearRatio_;
  double efficiency_;
  double frictionAtWheelNmsPerRad_;
  double wheelInertiaKgM2_;
  double decay_;  // e^(-h/tau_e)
  double beta_;   // mean-value factor of the exponential

  double voltageV_ = 0.0;
  double freeTorqueNm_ = 0.0;
  double torqueSlopeNmsPerRad_ = 0.0;
  double effectiveInertiaKgM2_ = 0.0;

  double currentA_ = 0.0;
  double meanCurrentA_ = 0.0;
  double wheelSpeedRadps_ = 0.0;
  double wheelAngleRad_ = 0.0;
  double wheelTorqueNm_ = 0.0;
};

}  // namespace hil::sim
