// hil/sim/plant.cpp — the robot plant step: motors, normal forces, friction-limited contacts.
// SPDX-License-Identifier: Apache-2.0
#include "hil/sim/plant.hpp"

#include <cmath>

#include "hil/sim/flow.hpp"

namespace hil::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kActiveSetIterations = 8;

}  // namespace

double wallPreloadN(const RobotParams& params, double diameterM) {
  const double weightN = params.body.massKg * 9.80665;
  return params.contact.designNormalForceN + (2.0 / 3.0) * weightN +
         params.contact.radialStiffnessNPerM() * 0.5 * (params.contact.designDiameterM - diameterM);
}

RobotPlant::RobotPlant(const RobotParams& params)
    : stepS_(params.physicsStepS),
      wheelRadiusM_(params.body.wheelRadiusM),
      massKg_(params.body.massKg),
      displacedVolumeM3_(params.body.displacedVolumeM3),
      tiltInertiaKgM2_(params.body.tiltInertiaKgM2),
      tiltDampingNmsPerRad_(params.body.tiltDampingNmsPerRad),
      axialOffsetM_(params.body.wheelAxialOffsetM),
      radialStiffnessNPerM_(params.contact.radialStiffnessNPerM()),
      frictionCoefficient_(params.contact.frictionCoefficient),
      flow_(params.flow),
      motors_{GearMotor(params.motor, params.body, params.physicsStepS),
              GearMotor(params.motor, params.body, params.physicsStepS),
              GearMotor(params.motor, params.body, params.physicsStepS)} {
  for (int i = 0; i < kWheels; ++i) {
    const double gammaRad = 2.0 * kPi * i / kWheels;
    cosGamma_[static_cast<std::size_t>(i)] = std::cos(gammaRad);
    sinGamma_[static_cast<std::size_t>(i)] = std::sin(gammaRad);
  }
}

void RobotPlant::setTilt(double psiRad, double phiRad) {
  psiRad_ = psiRad;
  phiRad_ = phiRad;
}

void RobotPlant::setSpeed(double speedMps) {
  velocity_(0) = speedMps;
  // Start rolling: the wheels turn with the body; the motor currents start at zero.
  for (auto& m : motors_) {
    m.setWheelSpeedRadps(speedMps / wheelRadiusM_);
  }
}

void RobotPlant::step(const std::array<double, kWheels>& motorVoltageV,
                      const PlantEnvironment& env) {
  const double h = stepS_;
  const double radiusM = env.contactRadiusM;
  contactRadiusM_ = radiusM;
  for (int i = 0; i < kWheels; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    motors_[k].prepare(motorVoltageV[k], env.torqueFactor[k]);
    wheelHeld_[k] = env.wheelHeld[k];
    contactJacobian_(i, 0) = 1.0;
    contactJacobian_(i, 1) = radiusM * sinGamma_[k];
    contactJacobian_(i, 2) = -radiusM * cosGamma_[k];
  }

  const double speed = velocity_(0);
  const double netMassKg = massKg_ - env.fluidDensityKgPerM3 * displacedVolumeM3_;
  // Transverse load on the walls: net weight plus the centrifugal force in a bend
  // (centripetal acceleration v^2 kappa d, with kappa d = (0, rateZ, -rateY)).
  const double loadY = netMassKg * env.gravityMps2(1) - massKg_ * speed * speed * env.pipeRateZPerM;
  const double loadZ = netMassKg * env.gravityMps2(2) + massKg_ * speed * speed * env.pipeRateYPerM;
  const double tiltGainNPerRad = radialStiffnessNPerM_ * axialOffsetM_;
  // The weight carried at the contact station, l ahead of the CoM: the pendulum moment.
  double momentY = axialOffsetM_ * loadZ;
  double momentZ = -axialOffsetM_ * loadY;
  for (int i = 0; i < kWheels; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    // Tilting moves the contact radially by l (phi cos - psi sin): the arm spring's change.
    const double tiltN = tiltGainNPerRad * (phiRad_ * cosGamma_[k] - psiRad_ * sinGamma_[k]);
    double normalN = env.preloadNormalForceN +
                     (2.0 / 3.0) * (loadY * cosGamma_[k] + loadZ * sinGamma_[k]) + tiltN;
    if (normalN <= 0.0 || env.overOpening[k]) {
      // The arm is at its stop (or reaches into an opening): no wall force, no spring moment;
      // the symmetric preload of the others is carried by the arms, not as a body moment.
      normalN = 0.0;
    } else {
      momentY += axialOffsetM_ * tiltN * sinGamma_[k];
      momentZ -= axialOffsetM_ * tiltN * cosGamma_[k];
    }
    normalForceN_[k] = normalN;
  }

  dragN_ = dragForceN(flow_, env.fluidDensityKgPerM3, env.waterSpeedMps, speed);
  const double psiRate = velocity_(1) - env.pipeRateYPerM * speed;
  const double phiRate = velocity_(2) - env.pipeRateZPerM * speed;
  const Eigen::Vector3d generalisedForce(dragN_ + netMassKg * env.gravityMps2(0),
                                         momentY - tiltDampingNmsPerRad_ * psiRate,
                                         momentZ - tiltDampingNmsPerRad_ * phiRate);
  Eigen::Vector3d inverseMass(1.0 / massKg_, 1.0 / tiltInertiaKgM2_, 1.0 / tiltInertiaKgM2_);
  if (env.jammed) {
    inverseMass(0) = 0.0;
    velocity_(0) = 0.0;
  }
  Eigen::Vector3d freeVelocity = velocity_ + h * inverseMass.cwiseProduct(generalisedForce);
  std::array<double, kWheels> freeWheelSpeed{};
  for (int i = 0; i < kWheels; ++i) {
    const GearMotor& m = motors_[static_cast<std::size_t>(i)];
    freeWheelSpeed[static_cast<std::size_t>(i)] =
        wheelHeld_[static_cast<std::size_t>(i)]
            ? 0.0
            : (m.wheelInertiaKgM2() * m.wheelSpeedRadps() + h * m.freeTorqueNm()) /
                  m.effectiveInertiaKgM2();
  }
  solveContacts(freeVelocity, inverseMass, freeWheelSpeed);
  if ((env.blockForward && nextVelocity_(0) > 0.0) ||
      (env.blockBackward && nextVelocity_(0) < 0.0)) {
    // A wall: the axial motion stops inelastically and the wheels must slip against it.
    inverseMass(0) = 0.0;
    freeVelocity(0) = 0.0;
    velocity_(0) = 0.0;
    solveContacts(freeVelocity, inverseMass, freeWheelSpeed);
  }

  accelerationMps2_ = (nextVelocity_(0) - speed) / h;
  velocity_ = nextVelocity_;
  psiRateRadps_ = velocity_(1) - env.pipeRateYPerM * velocity_(0);
  phiRateRadps_ = velocity_(2) - env.pipeRateZPerM * velocity_(0);
  psiRad_ += h * psiRateRadps_;
  phiRad_ += h * phiRateRadps_;
  stepDistanceM_ = h * velocity_(0);
  for (int i = 0; i < kWheels; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    motors_[k].finish(nextWheelSpeed_[k]);
    slipSpeedMps_[k] = wheelRadiusM_ * nextWheelSpeed_[k] - contactJacobian_.row(i).dot(velocity_);
  }
}

void RobotPlant::solveContacts(const Eigen::Vector3d& freeVelocity,
                               const Eigen::Vector3d& inverseMass,
                               const std::array<double, kWheels>& freeWheelSpeed) {
  const double h = stepS_;
  const double r = wheelRadiusM_;
  // Slip after the step: s = b - A F, A = h (G M^-1 G^T + diag(r^2 / J'_i)).
  Eigen::Matrix3d a =
      h * contactJacobian_ * inverseMass.asDiagonal() * contactJacobian_.transpose();
  Eigen::Vector3d b;
  std::array<double, kWheels> limitN{};
  for (int i = 0; i < kWheels; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    // A held wheel has no give of its own (infinite inertia): its contact sticks or slides.
    a(i, i) += wheelHeld_[k] ? 0.0 : h * r * r / motors_[k].effectiveInertiaKgM2();
    b(i) = r * freeWheelSpeed[k] - contactJacobian_.row(i).dot(freeVelocity);
    limitN[k] = frictionCoefficient_ * normalForceN_[k];
  }

  std::array<bool, kWheels> clamped{};
  Eigen::Vector3d clampValue = Eigen::Vector3d::Zero();
  for (int i = 0; i < kWheels; ++i) {
    if (limitN[static_cast<std::size_t>(i)] <= 0.0) {
      clamped[static_cast<std::size_t>(i)] = true;
    }
  }
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  for (int iteration = 0; iteration < kActiveSetIterations; ++iteration) {
    Eigen::Matrix3d system = a;
    Eigen::Vector3d rhs = b;
    bool anyFree = false;
    for (int i = 0; i < kWheels; ++i) {
      if (clamped[static_cast<std::size_t>(i)]) {
        system.row(i).setZero();
        system(i, i) = 1.0;
        rhs(i) = clampValue(i);
      } else {
        anyFree = true;
      }
    }
    force = anyFree ? Eigen::Vector3d(system.partialPivLu().solve(rhs)) : rhs;
    bool changed = false;
    const Eigen::Vector3d slip = b - a * force;
    for (int i = 0; i < kWheels; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      if (!clamped[k]) {
        if (std::fabs(force(i)) > limitN[k]) {
          clamped[k] = true;
          clampValue(i) = std::copysign(limitN[k], force(i));
          changed = true;
        }
      } else if (limitN[k] > 0.0 && clampValue(i) * slip(i) < 0.0) {
        // Kinetic friction must oppose the slip; otherwise the wheel sticks again.
        clamped[k] = false;
        changed = true;
      }
    }
    if (!changed) {
      break;
    }
  }

  nextVelocity_ = freeVelocity + h * inverseMass.cwiseProduct(contactJacobian_.transpose() * force);
  for (int i = 0; i < kWheels; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    tractionN_[k] = force(i);
    slipping_[k] = clamped[k];
    nextWheelSpeed_[k] =
        wheelHeld_[k] ? 0.0
                      : freeWheelSpeed[k] - h * r * force(i) / motors_[k].effectiveInertiaKgM2();
  }
}

}  // namespace hil::sim
