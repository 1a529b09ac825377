// hil/sim/plant.hpp — the robot plant: axial motion from three wheel tractions limited by Coulomb
// friction, the under-actuated tilt states (psi about y, phi about z), three gear motors.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Dense>
#include <array>

#include "hil/sim/gear_motor.hpp"
#include "hil/sim/robot_params.hpp"

namespace hil::sim {

constexpr int kWheels = 3;

/// What the pipe around the robot imposes during one step (computed by World from the route).
/// All vectors are in the robot's wheel frame B: x along the pipe, y through wheel 1, wheel i at
/// gamma_i = (i-1) * 120 deg about x.
struct PlantEnvironment {
  double contactRadiusM = 0.0;       ///< R_c, wheel contact radius (inner pipe radius)
  double preloadNormalForceN = 0.0;  ///< spring preload of each wheel at this diameter
  Eigen::Vector3d gravityMps2 = Eigen::Vector3d(0.0, 0.0, -9.81);  ///< in B
  double fluidDensityKgPerM3 = 0.0;  ///< water or air (buoyancy and drag)
  double waterSpeedMps = 0.0;        ///< along the direction of travel
  /// Angular rate of the pipe frame per metre travelled, about y and z of B, rad/m (a bend:
  /// curvature times the bend axis).
  double pipeRateYPerM = 0.0;
  double pipeRateZPerM = 0.0;
  std::array<bool, kWheels> overOpening{};  ///< the wheel is over a branch opening: no contact
  bool blockForward = false;                ///< a wall ahead stops forward motion
  bool blockBackward = false;
  bool jammed = false;  ///< the body is wedged: no axial motion at all
  /// Wheel faults (the world's motorStalled, motorWeak): a held wheel does not turn (its motor
  /// stalls, the wall slides under it once the traction exceeds friction); the share of its
  /// motor's torque each gearbox passes (GearMotor::prepare).
  std::array<bool, kWheels> wheelHeld{};
  std::array<double, kWheels> torqueFactor{1.0, 1.0, 1.0};
};

/// Spring preload of each wheel against the wall of a pipe of `diameterM`, N: the top wheel
/// carries F'_N (designNormalForceN) at the design diameter with the full weight m g on the
/// wheels, as paper III-C-1 eq. (4) counts it, so N0 = F'_N + (2/3) m g there; smaller pipes
/// compress the springs more, by the radial stiffness times the extra travel.
double wallPreloadN(const RobotParams& params, double diameterM);

/// Generalised velocities u = (v, omega_y, omega_z): v the axial speed (m/s), omega the body's
/// absolute angular rates about y and z of B (rad/s). Tilt (psi, phi) is relative to the local
/// pipe axis, so in a bend d(psi)/dt = omega_y - pipeRateY * v.
///
/// Wheel i contacts the wall at p_i = (l, R_c cos gamma_i, R_c sin gamma_i); its axial traction
/// F_i (on the body) gives F_x = sum F_i, M_y = R_c sum sin(gamma_i) F_i = R_c sqrt(3)/2 (F2 - F3),
/// M_z = -R_c sum cos(gamma_i) F_i = -R_c (F1 - (F2 + F3)/2) (robot-model.md 3.3). The contact
/// point's axial speed is G_i u with G_i = (1, R_c sin gamma_i, -R_c cos gamma_i); rolling means
/// r_w omega_wheel,i = G_i u.
///
/// Normal force of wheel i: N_i = N0 + (2/3) P . n_i + k_r l (phi cos gamma_i - psi sin gamma_i),
/// where P is the transverse load the walls carry (weight less buoyancy, centrifugal force) and
/// k_r the radial wheel stiffness; N_i = 0 when this is not positive (arm at its stop) or the
/// wheel is over a branch opening. The body's transverse displacement is neglected (paper
/// III-B-1), so the moments about the CoM are the spring changes of the wheels in contact,
/// M_y = l sum k_r l (...) sin gamma_i, M_z = -l sum k_r l (...) cos gamma_i (restoring:
/// -1.5 k_r l^2 psi and -1.5 k_r l^2 phi with all three), plus the pendulum moment of the load
/// carried at the contact station l ahead of the CoM: M_y += l P_z, M_z -= l P_y.
///
/// Step (semi-implicit Euler, h = physicsStepS): velocities first, with the contact forces found
/// so that every sticking wheel rolls at the end of the step and every slipping wheel carries
/// mu N_i against its slip (an active-set solve of the 3x3 system); then positions with the new
/// velocities.
class RobotPlant {
 public:
  explicit RobotPlant(const RobotParams& params);

  /// Advances one step with terminal voltages `motorVoltageV` (V, signed) under `environment`.
  void step(const std::array<double, kWheels>& motorVoltageV, const PlantEnvironment& environment);

  double speedMps() const { return velocity_(0); }
  double accelerationMps2() const { return accelerationMps2_; }
  /// Absolute body rates about y and z of B, rad/s.
  double rateYRadps() const { return velocity_(1); }
  double rateZRadps() const { return velocity_(2); }
  /// Tilt relative to the pipe axis, rad.
  double psiRad() const { return psiRad_; }
  double phiRad() const { return phiRad_; }
  /// Tilt rates relative to the pipe axis (last step), rad/s.
  double psiRateRadps() const { return psiRateRadps_; }
  double phiRateRadps() const { return phiRateRadps_; }
  void setTilt(double psiRad, double phiRad);
  void setSpeed(double speedMps);

  const GearMotor& motor(int wheel) const { return motors_[static_cast<std::size_t>(wheel)]; }
  double tractionN(int wheel) const { return tractionN_[static_cast<std::size_t>(wheel)]; }
  double normalForceN(int wheel) const { return normalForceN_[static_cast<std::size_t>(wheel)]; }
  bool isSlipping(int wheel) const { return slipping_[static_cast<std::size_t>(wheel)]; }
  /// Wheel surface speed minus contact speed after the step, m/s.
  double slipSpeedMps(int wheel) const { return slipSpeedMps_[static_cast<std::size_t>(wheel)]; }
  double dragN() const { return dragN_; }
  /// Distance travelled in the last step, m.
  double stepDistanceM() const { return stepDistanceM_; }

 private:
  void solveContacts(const Eigen::Vector3d& freeVelocity, const Eigen::Vector3d& inverseMass,
                     const std::array<double, kWheels>& freeWheelSpeed);

  double stepS_;
  double wheelRadiusM_;
  double massKg_;
  double displacedVolumeM3_;
  double tiltInertiaKgM2_;
  double tiltDampingNmsPerRad_;
  double axialOffsetM_;
  double radialStiffnessNPerM_;
  double frictionCoefficient_;
  FlowParams flow_;
  std::array<double, kWheels> cosGamma_{};
  std::array<double, kWheels> sinGamma_{};

  std::array<GearMotor, kWheels> motors_;
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  double psiRad_ = 0.0;
  double phiRad_ = 0.0;
  double psiRateRadps_ = 0.0;
  double phiRateRadps_ = 0.0;
  double accelerationMps2_ = 0.0;
  double dragN_ = 0.0;
  double stepDistanceM_ = 0.0;
  double contactRadiusM_ = 0.0;
  std::array<double, kWheels> tractionN_{};
  std::array<double, kWheels> normalForceN_{};
  std::array<bool, kWheels> slipping_{};
  std::array<double, kWheels> slipSpeedMps_{};
  Eigen::Matrix3d contactJacobian_ = Eigen::Matrix3d::Zero();  // rows G_i
  Eigen::Vector3d nextVelocity_ = Eigen::Vector3d::Zero();
  std::array<double, kWheels> nextWheelSpeed_{};
  std::array<bool, kWheels> wheelHeld_{};
};

}  // namespace hil::sim
