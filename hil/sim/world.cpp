// hil/sim/world.cpp — the world facade: stepping, sensors, radio, ground truth.
// SPDX-License-Identifier: Apache-2.0
#include "hil/sim/world.hpp"

#include <algorithm>
#include <cmath>

namespace hil::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravityMps2 = 9.80665;
constexpr double kMovingMps = 0.02;
constexpr double kStoppedMps = 0.005;
constexpr double kStopHoldS = 0.2;
// In a tee or wye the route turns into, a robot goes straight on along the run unless it
// steers into the branch before the fitting's shorter way ends: its body turns toward the
// branch at 0.15 rad/s or more for 50 ms (a turn's feed-forward gets there within 0.2 s of its
// start; a wheel dropping over the opening's edge rocks a passing body faster, but for less),
// or it has turned 6 deg toward the branch. Measurements and the alternatives tried:
// docs/world-model.md, "The way through a tee or wye the route turns into".
constexpr double kSteeredIntoBranchRad = 6.0 * kPi / 180.0;
constexpr double kSteeringIntoBranchRadps = 0.15;
constexpr double kSteeringForS = 0.05;

// The session's packets as the world carries them (FIFO bytes: the length byte, then the
// packet; docs/radio-session.md): what the wrongRna and rogue faults read and write.
constexpr std::size_t kTypeByte = 1;    // high nibble version, low nibble type
constexpr std::size_t kSourceByte = 2;  // u16 little-endian
constexpr std::size_t kDestinationByte = 4;
constexpr std::size_t kSequenceByte = 6;
constexpr std::size_t kBodyByte = 8;
constexpr uint8_t kAdvertisementType = 1;
constexpr uint8_t kDoneType = 4;
constexpr uint8_t kCommandType = 5;
constexpr std::size_t kDoneFifoBytes = 12;
constexpr std::size_t kCommandFifoBytes = 29;
constexpr std::size_t kCommandAzimuthByte = kBodyByte + 4 + 4;  // after the counter, phase..angle
constexpr std::size_t kCommandTagByte = kBodyByte + 4 + 9;
constexpr std::size_t kTagBytes = 8;

uint8_t packetType(const std::vector<uint8_t>& bytes) {
  return bytes.size() > kTypeByte ? static_cast<uint8_t>(bytes[kTypeByte] & 0x0F) : 0;
}

uint16_t load16(const std::vector<uint8_t>& bytes, std::size_t at) {
  return static_cast<uint16_t>(bytes[at] | (bytes[at + 1] << 8));
}

void store16(std::vector<uint8_t>& bytes, std::size_t at, uint16_t value) {
  bytes[at] = static_cast<uint8_t>(value & 0xFF);
  bytes[at + 1] = static_cast<uint8_t>(value >> 8);
}

std::vector<RadioEndpoint> relayEndpoints(const PipeNetwork& network) {
  std::vector<RadioEndpoint> out{World::robotRadio(), World::rogue()};
  for (const Fitting& f : network.fittings()) {
    if (f.relay) {
      out.push_back(World::advertiser(f.relay->rna));
      out.push_back(World::exchanger(f.relay->rna));
    }
  }
  return out;
}

}  // namespace

const char* toString(TurnOutcome outcome) {
  switch (outcome) {
    case TurnOutcome::InProgress:
      return "inProgress";
    case TurnOutcome::Succeeded:
      return "succeeded";
    case TurnOutcome::Jammed:
      return "jammed";
    case TurnOutcome::LostWallContact:
      return "lostWallContact";
    case TurnOutcome::Misaligned:
      return "misaligned";
    case TurnOutcome::BackedOut:
      return "backedOut";
    case TurnOutcome::TookRun:
      return "tookRun";
  }
  return "?";
}

World::World(const Scenario& scenario) : World(scenario, scenario.seed) {}

World::World(const Scenario& scenario, uint64_t seed)
    : scenario_(scenario),
      stepS_(scenario.robot.physicsStepS),
      plant_(scenario_.robot),
      battery_(scenario_.robot.battery),
      imu_(scenario_.robot.imu, seed),
      water_(scenario_.robot.waterSensors, scenario_.robot.physicsStepS),
      channel_(scenario_.robot.radio),
      radio_(std::make_unique<RadioMedium>(channel_, relayEndpoints(scenario_.network), seed)),
      adcNoise_(seed, NoiseStream::Adc),
      rangeNoise_(seed, NoiseStream::Rangefinder),
      faultNoise_(seed, NoiseStream::Fault),
      imuFaultNoise_(seed, NoiseStream::ImuFault) {
  for (const FaultSpec& fault : scenario_.faults) {
    addFault(fault);
  }
  rollRad_ = scenario_.start.rollRad;
  cosRoll_ = std::cos(rollRad_);
  sinRoll_ = std::sin(rollRad_);
  routeDistanceM_ = std::clamp(scenario_.start.routeOffsetM, 0.0, scenario_.network.routeLengthM());
  leg_ = scenario_.network.legAt(routeDistanceM_, 0);
  plant_.setTilt(scenario_.start.psiRad, scenario_.start.phiRad);
  plant_.setSpeed(scenario_.start.speedMps);
  enterLeg(leg_, false);
  updateEnvironment();
}

bool World::setMotorDuty(int wheel, double duty) {
  // std::clamp passes a NaN through, and one NaN duty makes every state it touches NaN.
  if (wheel < 0 || wheel >= kWheels || !std::isfinite(duty)) {
    return false;
  }
  duty_[static_cast<std::size_t>(wheel)] = std::clamp(duty, -1.0, 1.0);
  return true;
}

bool World::setMotorDuties(const std::array<double, kWheels>& duties) {
  for (const double duty : duties) {
    if (!std::isfinite(duty)) {
      return false;
    }
  }
  for (int i = 0; i < kWheels; ++i) {
    setMotorDuty(i, duties[static_cast<std::size_t>(i)]);
  }
  return true;
}

void World::updateEnvironment() {
  const RobotParams& p = scenario_.robot;
  const RouteLeg& leg = currentLeg();
  const double offsetM = routeDistanceM_ - leg.startM;
  PlantEnvironment& env = environment_;
  env.contactRadiusM = 0.5 * leg.diameterM;
  env.preloadNormalForceN = wallPreloadN(p, leg.diameterM);
  env.fluidDensityKgPerM3 = leg.filled ? p.flow.waterDensityKgPerM3 : p.flow.airDensityKgPerM3;
  env.waterSpeedMps = leg.filled ? leg.flowAlongMps * flowFactor() : 0.0;
  if (leg.isTurning()) {
    pipeFrame_ = leg.frameAt(offsetM);
    const double sideB = leg.turnDirectionRad - rollRad_;
    env.pipeRateYPerM = -leg.curvaturePerM * std::sin(sideB);
    env.pipeRateZPerM = leg.curvaturePerM * std::cos(sideB);
  } else {
    pipeFrame_ = leg.entryFrame;
    env.pipeRateYPerM = 0.0;
    env.pipeRateZPerM = 0.0;
  }
  // Gravity in the pipe frame, then rolled into the wheel frame B.
  const Eigen::Vector3d gPipe = pipeFrame_.transpose() * Eigen::Vector3d(0.0, 0.0, -kGravityMps2);
  env.gravityMps2 = Eigen::Vector3d(gPipe(0), cosRoll_ * gPipe(1) + sinRoll_ * gPipe(2),
                                    -sinRoll_ * gPipe(1) + cosRoll_ * gPipe(2));

  // Branch openings under the wheels, which sit l ahead of the CoM.
  env.overOpening = {false, false, false};
  const double contactM = routeDistanceM_ + p.body.wheelAxialOffsetM;
  const int contactLeg = PipeNetwork::legAt(path(), contactM, leg_);
  const RouteLeg& cl = path()[static_cast<std::size_t>(contactLeg)];
  if (cl.hasOpening) {
    const double u = (contactM - cl.startM - cl.openingCentreM) * cl.openingStretch;
    const double radiusM = 0.5 * cl.diameterM;
    const double holeRadiusM = 0.5 * cl.openingDiameterM;
    for (int i = 0; i < kWheels; ++i) {
      const double angle = 2.0 * kPi * i / kWheels + rollRad_ - cl.turnDirectionRad;
      const double lateralM = radiusM * std::sin(angle);
      env.overOpening[static_cast<std::size_t>(i)] =
          std::cos(angle) > 0.0 && u * u + lateralM * lateralM < holeRadiusM * holeRadiusM;
    }
  }
  const double endM = PipeNetwork::pathLengthM(path());
  env.blockForward = routeDistanceM_ >= endM - 1e-9;
  env.blockBackward = routeDistanceM_ <= 1e-9;
  env.jammed = jammed_;
  for (int i = 0; i < kWheels; ++i) {
    const auto w = static_cast<std::size_t>(i);
    env.wheelHeld[w] = false;
    env.torqueFactor[w] = 1.0;
  }
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultSpec& f = faults_[i];
    if ((f.kind != FaultKind::MotorStalled && f.kind != FaultKind::MotorWeak) ||
        !isFaultActive(i)) {
      continue;
    }
    const auto w = static_cast<std::size_t>(f.wheel);
    if (f.kind == FaultKind::MotorStalled) {
      env.wheelHeld[w] = true;
    } else {
      env.torqueFactor[w] *= f.value;
    }
  }
}

void World::step() {
  updateEnvironment();
  const double batteryV = battery_.isEmpty() ? 0.0 : busVoltageV();
  const std::array<double, kWheels> volts{duty_[0] * batteryV, duty_[1] * batteryV,
                                          duty_[2] * batteryV};
  plant_.step(volts, environment_);

  const double nextM =
      std::clamp(routeDistanceM_ + plant_.stepDistanceM(), 0.0, PipeNetwork::pathLengthM(path()));
  for (int nextLeg = PipeNetwork::legAt(path(), nextM, leg_); nextLeg != leg_;
       nextLeg = PipeNetwork::legAt(path(), nextM, leg_)) {
    const bool forward = nextLeg > leg_;
    leaveLeg(forward);
    leg_ += forward ? 1 : -1;
    enterLeg(leg_, forward);
  }
  routeDistanceM_ = nextM;
  updateWay();
  for (int i = 0; i < kWheels; ++i) {
    slipDistanceM_[static_cast<std::size_t>(i)] += std::fabs(plant_.slipSpeedMps(i)) * stepS_;
  }

  double currentA = battery_.isEmpty() ? 0.0 : scenario_.robot.battery.electronicsCurrentA;
  if (pumpOn_ && !battery_.isEmpty()) {
    currentA += scenario_.robot.battery.pumpCurrentA;
  }
  for (int i = 0; i < kWheels; ++i) {
    // Averaged H-bridge: the battery supplies duty times the motor current.
    currentA += duty_[static_cast<std::size_t>(i)] * plant_.motor(i).meanCurrentA();
  }
  battery_.draw(currentA, stepS_);
  water_.step(pumpOn_ && !battery_.isEmpty(), currentLeg().waterQualityV);

  ++step_;
  updateFaults();
  updateTurn();
  updateStops();
  if (!roguePending_.empty()) {
    sendRogue();
  }
  if (radio_->hasPending()) {
    radio_->deliver(timeS(), [this](const RadioEndpoint& from, const RadioEndpoint& to) {
      if (from.role == RadioRole::Rogue) {
        return rogueRssiDbm_;
      }
      return rssiToRelayDbm(from.role == RadioRole::Robot ? to.rna : from.rna);
    });
  }
}

void World::run(uint64_t count) {
  for (uint64_t i = 0; i < count; ++i) {
    step();
  }
}

void World::enterLeg(int legIndex, bool forward) {
  if (detour_ != nullptr && legIndex < detour_->branchLeg) {
    detour_ = nullptr;  // back before the fitting: the legs are the route's again
  }
  if (forward && detour_ == nullptr) {
    // Into a tee or wye the route turns into: straight on along the run until the body turns
    // toward the branch (updateWay).
    detour_ = scenario_.network.runDetourAt(legIndex);
  }
  const RouteLeg& leg = scenario_.network.legs()[static_cast<std::size_t>(legIndex)];
  if (leg.kind != LegKind::Fitting) {
    activeTurn_ = -1;
    return;
  }
  TurnRecord r;
  r.fitting = leg.fitting;
  r.fittingId = scenario_.network.fittings()[static_cast<std::size_t>(leg.fitting)].id;
  r.configuration = leg.configuration;
  r.alongRun = isOffRoute();
  r.entryTimeS = timeS();
  r.targetRotationRad = leg.turnAngleRad;
  turns_.push_back(r);
  activeTurn_ = static_cast<int>(turns_.size()) - 1;
}

void World::leaveLeg(bool forward) {
  if (activeTurn_ < 0) {
    return;
  }
  TurnRecord& r = turns_[static_cast<std::size_t>(activeTurn_)];
  if (r.outcome == TurnOutcome::InProgress) {
    const double tiltRad = std::hypot(plant_.psiRad(), plant_.phiRad());
    if (!forward) {
      r.outcome = TurnOutcome::BackedOut;
    } else if (detour_ != nullptr && leg_ == detour_->branchLeg) {
      r.outcome = TurnOutcome::TookRun;
    } else {
      r.outcome = tiltRad <= scenario_.robot.turn.successToleranceRad ? TurnOutcome::Succeeded
                                                                      : TurnOutcome::Misaligned;
    }
    r.endTimeS = timeS();
  }
  activeTurn_ = -1;
}

void World::updateWay() {
  if (detour_ == nullptr || leg_ != detour_->branchLeg) {
    return;
  }
  const RouteLeg& branch = scenario_.network.legs()[static_cast<std::size_t>(leg_)];
  const RouteLeg& run = currentLeg();
  const double offsetM = routeDistanceM_ - branch.startM;
  if (offsetM >= std::min(branch.lengthM, run.lengthM)) {
    return;  // past the shorter way: the run's walls hold the robot
  }
  // On the run the tilt is the body's rotation away from the run's axis.
  const double sideB = branch.turnDirectionRad - rollRad_;
  const double axisY = -std::sin(sideB);
  const double axisZ = std::cos(sideB);
  const double towardBranchRad = axisY * plant_.psiRad() + axisZ * plant_.phiRad();
  const double towardBranchRadps = axisY * plant_.rateYRadps() + axisZ * plant_.rateZRadps();
  if (towardBranchRadps < kSteeringIntoBranchRadps) {
    steeringSinceS_.reset();
  } else if (!steeringSinceS_) {
    steeringSinceS_ = timeS();
    steeringFromM_ = offsetM;
  }
  const bool steering = steeringSinceS_ && timeS() - *steeringSinceS_ >= kSteeringForS - 1e-9;
  if (towardBranchRad < kSteeredIntoBranchRad && !steering) {
    return;
  }
  // Steered into the branch: from here its walls guide the robot. The branch centreline is taken
  // to begin where the robot began to steer (or, turned without steering, where its heading is
  // the body's): a turn begun late, the robot stopped inside the fitting, starts where it
  // begins, at the cost of that many centimetres of bookkeeping along the route.
  const double joinM = steering ? offsetM - steeringFromM_
                                : std::clamp(towardBranchRad / branch.curvaturePerM, 0.0, offsetM);
  const double joinRad = joinM * branch.curvaturePerM;
  detour_ = nullptr;
  steeringSinceS_.reset();
  routeDistanceM_ = branch.startM + joinM;
  plant_.setTilt(plant_.psiRad() - joinRad * axisY, plant_.phiRad() - joinRad * axisZ);
  if (activeTurn_ >= 0) {
    turns_[static_cast<std::size_t>(activeTurn_)].alongRun = false;
  }
}

void World::updateTurn() {
  const double tiltRad = std::hypot(plant_.psiRad(), plant_.phiRad());
  if (tiltRad >= scenario_.robot.body.jamTiltRad) {
    jammed_ = true;
  }
  if (activeTurn_ < 0) {
    return;
  }
  TurnRecord& r = turns_[static_cast<std::size_t>(activeTurn_)];
  r.maxTiltRad = std::max(r.maxTiltRad, tiltRad);
  const RouteLeg& leg = currentLeg();
  const double sideB = leg.turnDirectionRad - rollRad_;
  r.rotationAchievedRad +=
      stepS_ * (-std::sin(sideB) * plant_.rateYRadps() + std::cos(sideB) * plant_.rateZRadps());
  if (r.outcome != TurnOutcome::InProgress) {
    return;
  }
  if (jammed_) {
    r.outcome = TurnOutcome::Jammed;
    r.endTimeS = timeS();
    return;
  }
  // Lost wall contact: a wheel away from any opening lost its press (arm at its stop), or fewer
  // than two wheels touch (e.g. two wheels over a wide branch opening).
  int touching = 0;
  bool unloaded = false;
  for (int i = 0; i < kWheels; ++i) {
    if (plant_.normalForceN(i) > 0.0) {
      ++touching;
    } else if (!environment_.overOpening[static_cast<std::size_t>(i)]) {
      unloaded = true;
    }
  }
  if (unloaded || touching < 2) {
    r.outcome = TurnOutcome::LostWallContact;
    r.endTimeS = timeS();
  }
}

void World::updateStops() {
  const double speed = std::fabs(plant_.speedMps());
  if (speed > kMovingMps) {
    moving_ = true;
    slowSinceS_ = -1.0;
    return;
  }
  if (!moving_ || speed >= kStoppedMps) {
    slowSinceS_ = -1.0;
    return;
  }
  if (slowSinceS_ < 0.0) {
    slowSinceS_ = timeS();
  } else if (timeS() - slowSinceS_ >= kStopHoldS) {
    stops_.push_back({slowSinceS_, scenario_.network.positionAt(detour_, routeDistanceM_, leg_)});
    moving_ = false;
    slowSinceS_ = -1.0;
  }
}

std::size_t World::addFault(const FaultSpec& fault) {
  faults_.push_back(fault);
  faultStartS_.emplace_back();
  updateFaults();
  return faults_.size() - 1;
}

void World::updateFaults() {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultSpec& f = faults_[i];
    if (faultStartS_[i]) {
      continue;
    }
    if ((f.atS && timeS() >= *f.atS - 1e-9) || (f.atRouteM && routeDistanceM_ >= *f.atRouteM)) {
      faultStartS_[i] = timeS();
    }
  }
}

bool World::isFaultActive(std::size_t index) const {
  if (index >= faults_.size() || !faultStartS_[index]) {
    return false;
  }
  const std::optional<double>& duration = faults_[index].durationS;
  return !duration || timeS() < *faultStartS_[index] + *duration - 1e-9;
}

std::optional<double> World::faultStartS(std::size_t index) const {
  return index < faultStartS_.size() ? faultStartS_[index] : std::nullopt;
}

bool World::isActive(FaultKind kind, int wheel) const {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (faults_[i].kind == kind && (wheel < 0 || faults_[i].wheel == wheel) && isFaultActive(i)) {
      return true;
    }
  }
  return false;
}

double World::busVoltageV() const {
  double sagV = 0.0;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (faults_[i].kind == FaultKind::BatterySag && isFaultActive(i)) {
      sagV += faults_[i].value;
    }
  }
  return std::max(0.0, battery_.terminalVoltageV() - sagV);
}

double World::flowFactor() const {
  double factor = 1.0;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (faults_[i].kind == FaultKind::FlowSurge && isFaultActive(i)) {
      factor *= faults_[i].value;
    }
  }
  return factor;
}

bool World::isRelayDown(uint16_t rna) const {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (faults_[i].kind == FaultKind::RelayDown && faults_[i].rna == rna && isFaultActive(i)) {
      return true;
    }
  }
  return false;
}

ImuSample World::readImu() {
  ImuSample sample = readImuModel();
  if (hasLastImu_ && isActive(FaultKind::ImuStuck)) {
    return lastImu_;  // the model still runs, so its noise stream stays the same with or without
  }
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (faults_[i].kind == FaultKind::ImuBias && isFaultActive(i)) {
      int16_t& axis = sample.gyroLsb[static_cast<std::size_t>(faults_[i].axis)];
      const double lsb = static_cast<double>(axis) + faults_[i].value * 131.0;
      axis = static_cast<int16_t>(std::clamp(std::nearbyint(lsb), -32768.0, 32767.0));
    }
    if (faults_[i].kind == FaultKind::ImuNoisy && isFaultActive(i)) {
      const double gyroLsbPerDegps = 32768.0 / scenario_.robot.imu.gyroRangeDps;
      const double accelLsbPerMps2 = 32768.0 / (scenario_.robot.imu.accelRangeG * 9.80665);
      for (std::size_t a = 0; a < 3; ++a) {
        const double gyro =
            sample.gyroLsb[a] + imuFaultNoise_.gaussian(faults_[i].value) * gyroLsbPerDegps;
        const double accel = sample.accelLsb[a] +
                             imuFaultNoise_.gaussian(faults_[i].accelNoiseMps2) * accelLsbPerMps2;
        sample.gyroLsb[a] =
            static_cast<int16_t>(std::clamp(std::nearbyint(gyro), -32768.0, 32767.0));
        sample.accelLsb[a] =
            static_cast<int16_t>(std::clamp(std::nearbyint(accel), -32768.0, 32767.0));
      }
    }
  }
  lastImu_ = sample;
  hasLastImu_ = true;
  return sample;
}

ImuSample World::readImuModel() {
  const double v = plant_.speedMps();
  // Acceleration of the CoM in B: along the pipe, plus centripetal in a bend.
  const Eigen::Vector3d accelB(plant_.accelerationMps2(), v * v * environment_.pipeRateZPerM,
                               -v * v * environment_.pipeRateYPerM);
  const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(plant_.psiRad(), Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(plant_.phiRad(), Eigen::Vector3d::UnitZ()))
                                   .toRotationMatrix();
  const Eigen::Vector3d specificForce = tilt.transpose() * (accelB - environment_.gravityMps2);
  const Eigen::Vector3d rate =
      tilt.transpose() * Eigen::Vector3d(0.0, plant_.rateYRadps(), plant_.rateZRadps());
  return imu_.sample(specificForce, rate, timeS());
}

EncoderSample World::readEncoders() const {
  const double countsPerWheelRev =
      scenario_.robot.motor.encoderCountsPerMotorRev * scenario_.robot.motor.gearRatio;
  EncoderSample s;
  for (int i = 0; i < kWheels; ++i) {
    const auto w = static_cast<std::size_t>(i);
    const double revolutions = plant_.motor(i).wheelAngleRad() / (2.0 * kPi);
    const auto trueCount = static_cast<int32_t>(std::floor(revolutions * countsPerWheelRev));
    if (!hasEncoderCounts_) {
      reportedCounts_[w] = trueCount;
      trueCounts_[w] = trueCount;
    }
    const int32_t delta = trueCount - trueCounts_[w];
    trueCounts_[w] = trueCount;
    if (isActive(FaultKind::EncoderStuck, i)) {
      // held
    } else if (isActive(FaultKind::EncoderReversed, i)) {
      reportedCounts_[w] -= delta;
    } else {
      reportedCounts_[w] += delta;
    }
    s.counts[w] = reportedCounts_[w];
  }
  hasEncoderCounts_ = true;
  return s;
}

uint16_t World::readBatteryAdc() {
  return adcCounts(busVoltageV() * scenario_.robot.adc.batteryDividerRatio, scenario_.robot.adc,
                   adcNoise_);
}

std::optional<RangeSample> World::readRangefinder() {
  if (!scenario_.start.rangefinderFitted) {
    return std::nullopt;
  }
  const RangefinderParams& rp = scenario_.robot.rangefinder;
  const double trueM = PipeNetwork::straightAheadM(
      path(), routeDistanceM_ + scenario_.robot.body.wheelAxialOffsetM, leg_, 2.0 * rp.maxRangeM);
  RangeSample s;
  const double measuredM = trueM + rangeNoise_.gaussian(rp.noiseSigmaM + rp.noiseFraction * trueM);
  if (trueM > rp.maxRangeM || measuredM > rp.maxRangeM) {
    return s;
  }
  s.valid = true;
  s.distanceMm =
      static_cast<uint16_t>(std::clamp(std::nearbyint(measuredM * 1000.0), 0.0, 65535.0));
  return s;
}

std::array<uint16_t, kWaterChannels> World::readWaterQualityAdc() {
  std::array<uint16_t, kWaterChannels> out{};
  std::array<double, kWaterChannels> inputV = water_.outputV();
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultSpec& f = faults_[i];
    if ((f.kind == FaultKind::WaterSensorOpen || f.kind == FaultKind::WaterSensorShort) &&
        isFaultActive(i)) {
      // The ADC input itself: an open line pulled to ground, or shorted to the reference.
      inputV[static_cast<std::size_t>(f.channel)] =
          f.kind == FaultKind::WaterSensorOpen ? 0.0 : scenario_.robot.adc.referenceV;
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    // Every channel draws its noise, faulty or not, so the other channels' draws are unchanged.
    out[i] = adcCounts(inputV[i], scenario_.robot.adc, adcNoise_);
  }
  return out;
}

TransmitStatus World::transmit(const RadioEndpoint& from, const std::vector<uint8_t>& fifoBytes) {
  if ((from.role == RadioRole::Aat || from.role == RadioRole::Det) && isRelayDown(from.rna)) {
    ++faultCounters_.packetsSilenced;
    return TransmitStatus::Silenced;
  }
  std::vector<uint8_t> bytes = fifoBytes;
  if (from.role == RadioRole::Aat && packetType(bytes) == kAdvertisementType &&
      bytes.size() >= kSourceByte + 2) {
    for (std::size_t i = 0; i < faults_.size(); ++i) {
      if (faults_[i].kind == FaultKind::WrongRna && faults_[i].rna == from.rna &&
          isFaultActive(i)) {
        store16(bytes, kSourceByte, faults_[i].claimedRna);
        ++faultCounters_.advertsRewritten;
        break;
      }
    }
  }
  const TransmitStatus status = radio_->transmit(from, bytes, timeS());
  if (status == TransmitStatus::Queued && from.role != RadioRole::Rogue) {
    overhear(from, bytes);
  }
  return status;
}

void World::overhear(const RadioEndpoint& from, const std::vector<uint8_t>& bytes) {
  const uint8_t type = packetType(bytes);
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultSpec& f = faults_[i];
    if ((f.kind != FaultKind::RogueReplay && f.kind != FaultKind::RogueForge) ||
        !isFaultActive(i)) {
      continue;
    }
    const bool isCommand =
        from.role == RadioRole::Det && type == kCommandType && bytes.size() == kCommandFifoBytes;
    std::vector<uint8_t> out;
    if (f.kind == FaultKind::RogueReplay && isCommand) {
      out = bytes;  // verbatim: its tag is good, its counter is not fresh any more
    } else if (f.kind == FaultKind::RogueForge && f.forgery == Forgery::Fields && isCommand) {
      // The genuine command with the way changed (the azimuth a quarter turn on), its tag kept.
      out = bytes;
      const auto azimuth = static_cast<int16_t>(load16(out, kCommandAzimuthByte));
      const int changed = (azimuth + 180 + 90) % 360 - 180;
      store16(out, kCommandAzimuthByte, static_cast<uint16_t>(static_cast<int16_t>(changed)));
    } else if (f.kind == FaultKind::RogueForge && f.forgery == Forgery::Mac &&
               from.role == RadioRole::Robot && type == kDoneType &&
               bytes.size() == kDoneFifoBytes) {
      // A turn command answering the robot's challenge (counter = boot << 16 | Done's sequence)
      // in the name of the node it asked, with a tag made up without the key.
      out.assign(kCommandFifoBytes, 0);
      out[0] = static_cast<uint8_t>(kCommandFifoBytes - 1);
      out[kTypeByte] = static_cast<uint8_t>(0x10 | kCommandType);
      store16(out, kSourceByte, load16(bytes, kDestinationByte));
      store16(out, kDestinationByte, 0);
      store16(out, kSequenceByte, static_cast<uint16_t>(faultNoise_.uniform() * 65535.0));
      store16(out, kBodyByte, load16(bytes, kSequenceByte));  // counter, low half
      store16(out, kBodyByte + 2, load16(bytes, kBodyByte));  // counter, high half: the boot
      const std::size_t body = kBodyByte + 4;
      out[body] = 3;                // phase: turn
      store16(out, body + 1, 0);    // speed: the default
      out[body + 3] = 90;           // angle, deg
      store16(out, body + 4, 90);   // azimuth: right
      store16(out, body + 6, 356);  // diameter, mm
      out[body + 8] = 12;           // radius: 1.5 D
      for (std::size_t b = 0; b < kTagBytes; ++b) {
        out[kCommandTagByte + b] = static_cast<uint8_t>(faultNoise_.uniform() * 256.0);
      }
    }
    if (out.empty()) {
      continue;
    }
    const double dueS = timeS() + f.delayS;
    auto at = std::upper_bound(roguePending_.begin(), roguePending_.end(), dueS,
                               [](double t, const RoguePacket& p) { return t < p.dueS; });
    roguePending_.insert(at, RoguePacket{dueS, f.rssiDbm, std::move(out)});
    ++faultCounters_.rogueOverheard;
  }
}

void World::sendRogue() {
  // One packet at a time (the rogue is one transceiver): the next waits while it is busy.
  if (roguePending_.front().dueS > timeS() + 1e-9) {
    return;
  }
  rogueRssiDbm_ = roguePending_.front().rssiDbm;
  const TransmitStatus status = radio_->transmit(rogue(), roguePending_.front().bytes, timeS());
  if (status == TransmitStatus::Busy) {
    return;
  }
  if (status == TransmitStatus::Queued) {
    ++faultCounters_.rogueSent;
  }
  roguePending_.erase(roguePending_.begin());
}

std::vector<ReceivedPacket> World::takePackets(const RadioEndpoint& to) {
  std::vector<ReceivedPacket> packets = radio_->take(to);
  if (faults_.empty() || (packets.empty() && delayed_.empty())) {
    return packets;
  }
  // Delayed packets due for this receiver arrive first: they were on the air before these.
  std::vector<ReceivedPacket> due;
  for (auto it = delayed_.begin(); it != delayed_.end();) {
    if (it->to == to && it->dueS <= timeS() + 1e-9) {
      due.push_back(std::move(it->packet));
      it = delayed_.erase(it);
    } else {
      ++it;
    }
  }
  if (to.role != RadioRole::Robot && isRelayDown(to.rna)) {
    faultCounters_.packetsSilenced += packets.size() + due.size();
    return {};
  }
  applyRadioFaults(to, packets);
  if (due.empty()) {
    return packets;
  }
  for (ReceivedPacket& p : packets) {
    due.push_back(std::move(p));
  }
  return due;
}

void World::applyRadioFaults(const RadioEndpoint& to, std::vector<ReceivedPacket>& packets) {
  const bool isRobot = to.role == RadioRole::Robot;
  std::vector<ReceivedPacket> kept;
  for (ReceivedPacket& packet : packets) {
    bool isLost = false;
    bool isCorrupted = false;
    bool isDuplicated = false;
    double delayS = 0.0;
    for (std::size_t i = 0; i < faults_.size(); ++i) {
      const FaultSpec& f = faults_[i];
      if ((f.kind != FaultKind::RadioLoss && f.kind != FaultKind::RadioCorruption &&
           f.kind != FaultKind::RadioDuplication && f.kind != FaultKind::RadioDelay) ||
          !isFaultActive(i)) {
        continue;
      }
      const bool isDirection = f.direction == RadioDirection::Both ||
                               (f.direction == RadioDirection::ToRobot) == isRobot;
      const uint16_t node = isRobot ? packet.from.rna : to.rna;
      if (!isDirection || (f.rna != 0 && f.rna != node)) {
        continue;
      }
      if (f.kind == FaultKind::RadioLoss && faultNoise_.uniform() < f.value) {
        isLost = true;
      }
      if (f.kind == FaultKind::RadioDuplication && faultNoise_.uniform() < f.value) {
        isDuplicated = true;
      }
      if (f.kind == FaultKind::RadioDelay && faultNoise_.uniform() < f.value) {
        delayS = std::max(delayS, f.delayS);
      }
      if (f.kind == FaultKind::RadioCorruption) {
        // Bit errors after the length byte (a corrupt length is the packet engine's to refuse);
        // the receiver's CRC then fails.
        for (std::size_t b = 1; b < packet.bytes.size(); ++b) {
          for (int bit = 0; bit < 8; ++bit) {
            if (faultNoise_.uniform() < f.value) {
              packet.bytes[b] = static_cast<uint8_t>(packet.bytes[b] ^ (1U << bit));
              packet.crcOk = false;
              isCorrupted = true;
            }
          }
        }
      }
    }
    if (isLost) {
      ++faultCounters_.packetsLost;
      continue;
    }
    faultCounters_.packetsCorrupted += isCorrupted ? 1 : 0;
    // A duplicate is the same frame received again right after it (a repeater's echo, a
    // retransmission whose ack was lost): the receiver takes both.
    const int copies = isDuplicated ? 2 : 1;
    faultCounters_.packetsDuplicated += isDuplicated ? 1 : 0;
    for (int c = 0; c < copies; ++c) {
      ReceivedPacket copy = c + 1 < copies ? packet : std::move(packet);
      if (delayS > 0.0) {
        ++faultCounters_.packetsDelayed;
        delayed_.push_back({to, timeS() + delayS, std::move(copy)});
      } else {
        kept.push_back(std::move(copy));
      }
    }
  }
  packets.swap(kept);
}

double World::rssiToRelayDbm(uint16_t rna) const {
  const PipeNetwork& net = scenario_.network;
  int fitting = -1;
  for (std::size_t i = 0; i < net.fittings().size(); ++i) {
    if (net.fittings()[i].relay && net.fittings()[i].relay->rna == rna) {
      fitting = static_cast<int>(i);
    }
  }
  if (fitting < 0) {
    return -1000.0;
  }
  const RouteLeg& leg = currentLeg();
  const Eigen::Vector3d robotM = leg.positionAt(routeDistanceM_ - leg.startM);
  const Eigen::Vector3d antennaM =
      net.relayAntennaPositionM(fitting, scenario_.robot.radio.relayAntennaHeightM);
  const Fitting& f = net.fittings()[static_cast<std::size_t>(fitting)];
  // The straight path crosses the water (or the air of an empty pipe) inside the pipe, the soil
  // cover and the air above ground; each medium's share scales with the slant of the path.
  const double insideM = 0.5 * leg.diameterM;
  const double soilM = f.relay->burialDepthM;
  const double verticalM = antennaM(2) - robotM(2);
  const double airAboveM = std::max(0.0, verticalM - insideM - soilM);
  const double layersM = insideM + soilM + airAboveM;
  const double slant = std::max(1.0, (antennaM - robotM).norm() / layersM);
  RadioPath path;
  path.waterM = leg.filled ? insideM * slant : 0.0;
  path.soilM = soilM * slant;
  path.airM = (airAboveM + (leg.filled ? 0.0 : insideM)) * slant;
  path.throughPipeWall = true;
  return channel_.rssiDbm(path);
}

GroundTruth World::groundTruth() const {
  GroundTruth g;
  const PipeNetwork& net = scenario_.network;
  g.timeS = timeS();
  g.step = step_;
  g.position = net.positionAt(detour_, routeDistanceM_, leg_);
  const RouteLeg& leg = currentLeg();
  g.worldPositionM = leg.positionAt(routeDistanceM_ - leg.startM);
  g.speedMps = plant_.speedMps();
  g.accelerationMps2 = plant_.accelerationMps2();
  g.psiRad = plant_.psiRad();
  g.phiRad = plant_.phiRad();
  g.psiRateRadps = plant_.psiRateRadps();
  g.phiRateRadps = plant_.phiRateRadps();
  for (int i = 0; i < kWheels; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    g.wheelSpeedRadps[k] = plant_.motor(i).wheelSpeedRadps();
    g.motorCurrentA[k] = plant_.motor(i).currentA();
    g.tractionN[k] = plant_.tractionN(i);
    g.normalForceN[k] = plant_.normalForceN(i);
    g.slipping[k] = plant_.isSlipping(i);
    g.slipDistanceM[k] = slipDistanceM_[k];
  }
  g.dragN = plant_.dragN();
  g.batteryStateOfCharge = battery_.stateOfCharge();
  g.batteryVoltageV = busVoltageV();
  g.batteryCurrentA = battery_.lastCurrentA();
  g.chargeUsedMah = battery_.chargeDrawnMah();
  g.energyUsedJ = battery_.energyDrawnJ();
  g.jammed = jammed_;
  g.atRouteEnd = detour_ == nullptr && routeDistanceM_ >= net.routeLengthM() - 1e-9;
  g.pumpOn = pumpOn_;
  if (leg.kind == LegKind::Fitting) {
    g.fitting = leg.fitting;
  }
  g.turns = turns_;
  g.stops = stops_;
  g.waterSensorV = water_.outputV();
  g.radio = radio_->statistics();
  g.faults = faultCounters_;
  return g;
}

}  // namespace hil::sim
