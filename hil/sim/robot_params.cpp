// hil/sim/robot_params.cpp — loading hil/sim/params/robot.yaml and deriving the calibrations.
// SPDX-License-Identifier: Apache-2.0
#include "hil/sim/robot_params.hpp"

#include <cmath>

#include "hil/sim/yaml_fields.hpp"

#ifndef PIPENAV_SOURCE_DIR
#error "PIPENAV_SOURCE_DIR must name the source tree (set by hil/sim/CMakeLists.txt)"
#endif

namespace hil::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMetresPerInch = 0.0254;

void readMotor(const YamlFields& f, const YAML::Node& root, MotorParams& m) {
  const std::string p = "motor";
  const YAML::Node n = f.required(root, "", "motor");
  m.resistanceOhm = f.parameter(n, p, "resistanceOhm", 1e-3, 1e3);
  m.inductanceH = f.parameter(n, p, "inductanceH", 1e-6, 1.0);
  m.backEmfConstantVsPerRad = f.parameter(n, p, "backEmfConstantVsPerRad", 1e-5, 10.0);
  m.gearRatio = f.parameter(n, p, "gearRatio", 1.0, 1e4);
  m.gearEfficiency = f.parameter(n, p, "gearEfficiency", 0.05, 1.0);
  m.rotorInertiaKgM2 = f.parameter(n, p, "rotorInertiaKgM2", 1e-9, 1.0);
  m.viscousFrictionNmsPerRad = f.parameter(n, p, "viscousFrictionNmsPerRad", 0.0, 1.0);
  m.encoderCountsPerMotorRev =
      static_cast<int>(f.parameter(n, p, "encoderCountsPerMotorRev", 1, 1e5));
}

void readBody(const YamlFields& f, const YAML::Node& root, BodyParams& b) {
  const std::string p = "body";
  const YAML::Node n = f.required(root, "", "body");
  b.wheelRadiusM = f.parameter(n, p, "wheelRadiusM", 0.005, 0.2);
  b.wheelInertiaKgM2 = f.parameter(n, p, "wheelInertiaKgM2", 1e-8, 1.0);
  b.massKg = f.parameter(n, p, "massKg", 0.1, 100.0);
  b.displacedVolumeM3 = f.parameter(n, p, "displacedVolumeM3", 0.0, 0.1);
  b.tiltInertiaKgM2 = f.parameter(n, p, "tiltInertiaKgM2", 1e-5, 10.0);
  b.tiltDampingNmsPerRad = f.parameter(n, p, "tiltDampingNmsPerRad", 0.0, 100.0);
  b.wheelAxialOffsetM = f.parameter(n, p, "wheelAxialOffsetM", 0.0, 0.5);
  b.jamTiltRad = f.parameter(n, p, "jamTiltDeg", 1.0, 89.0) * kPi / 180.0;
}

void readContact(const YamlFields& f, const YAML::Node& root, ContactParams& c) {
  const std::string p = "contact";
  const YAML::Node n = f.required(root, "", "contact");
  c.frictionCoefficient = f.parameter(n, p, "frictionCoefficient", 0.01, 2.0);
  c.springRateNPerM = f.parameter(n, p, "springRateNPerM", 1.0, 1e6);
  c.armLeverRatio = f.parameter(n, p, "armLeverRatio", 0.01, 10.0);
  c.designNormalForceN = f.parameter(n, p, "designNormalForceN", 0.1, 1e4);
  c.designDiameterM = f.parameter(n, p, "designDiameterIn", 9.0, 22.0) * kMetresPerInch;
}

void readFlow(const YamlFields& f, const YAML::Node& root, FlowParams& fl) {
  const std::string p = "flow";
  const YAML::Node n = f.required(root, "", "flow");
  fl.waterDensityKgPerM3 = f.parameter(n, p, "waterDensityKgPerM3", 900.0, 1100.0);
  fl.airDensityKgPerM3 = f.parameter(n, p, "airDensityKgPerM3", 0.5, 2.0);
  fl.frontalAreaM2 = f.parameter(n, p, "frontalAreaM2", 1e-4, 0.5);
  fl.cfdDragN = f.parameter(n, p, "cfdDragN", 0.01, 1e4);
  fl.cfdRobotSpeedMps = f.parameter(n, p, "cfdRobotSpeedMps", 0.0, 5.0);
  fl.cfdFlowSpeedMps = f.parameter(n, p, "cfdFlowSpeedMps", 0.0, 5.0);
  // Opposite directions: the relative speed is the sum (paper Table I).
  const double relativeMps = fl.cfdRobotSpeedMps + fl.cfdFlowSpeedMps;
  if (relativeMps <= 0.0) {
    f.fail(n, p, "the CFD point needs a non-zero relative speed");
  }
  fl.dragCoefficient =
      fl.cfdDragN / (0.5 * fl.waterDensityKgPerM3 * fl.frontalAreaM2 * relativeMps * relativeMps);
}

void readBattery(const YamlFields& f, const YAML::Node& root, BatteryParams& b) {
  const std::string p = "battery";
  const YAML::Node n = f.required(root, "", "battery");
  b.capacityAh = f.parameter(n, p, "capacityAh", 0.01, 1000.0);
  b.nominalVoltageV = f.parameter(n, p, "nominalVoltageV", 1.0, 60.0);
  b.internalResistanceOhm = f.parameter(n, p, "internalResistanceOhm", 0.0, 10.0);
  b.initialStateOfCharge = f.parameter(n, p, "initialStateOfCharge", 0.0, 1.0);
  b.electronicsCurrentA = f.parameter(n, p, "electronicsCurrentA", 0.0, 10.0);
  b.pumpCurrentA = f.parameter(n, p, "pumpCurrentA", 0.0, 10.0);
  const std::string tablePath = YamlFields::join(p, "openCircuitVoltage");
  const YAML::Node table = f.required(n, p, "openCircuitVoltage");
  f.text(table, tablePath, "source");
  const std::string pointsPath = YamlFields::join(tablePath, "points");
  const YAML::Node points = f.required(table, tablePath, "points");
  f.requireSequence(points, pointsPath);
  if (points.size() < 2) {
    f.fail(points, pointsPath, "needs at least two points");
  }
  b.openCircuitVoltage.clear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string itemPath = YamlFields::index(pointsPath, i);
    const YAML::Node item = points[i];
    if (!item.IsSequence() || item.size() != 2) {
      f.fail(item, points, itemPath, "expected [stateOfCharge, volts]");
    }
    const double soc = f.scalarNumber(item[0], item, itemPath, 0.0, 1.0);
    const double volts = f.scalarNumber(item[1], item, itemPath, 0.0, 100.0);
    if (!b.openCircuitVoltage.empty() && soc <= b.openCircuitVoltage.back().first) {
      f.fail(item, points, itemPath, "states of charge must ascend");
    }
    b.openCircuitVoltage.emplace_back(soc, volts);
  }
  if (b.openCircuitVoltage.front().first != 0.0 || b.openCircuitVoltage.back().first != 1.0) {
    f.fail(points, pointsPath, "the table must span state of charge 0 to 1");
  }
}

void readImu(const YamlFields& f, const YAML::Node& root, ImuParams& m) {
  const std::string p = "imu";
  const YAML::Node n = f.required(root, "", "imu");
  m.accelRangeG = f.parameter(n, p, "accelRangeG", 2.0, 16.0);
  m.gyroRangeDps = f.parameter(n, p, "gyroRangeDps", 250.0, 2000.0);
  m.accelNoiseDensityUgPerSqrtHz = f.parameter(n, p, "accelNoiseDensityUgPerSqrtHz", 0.0, 1e4);
  m.gyroNoiseDensityDpsPerSqrtHz = f.parameter(n, p, "gyroNoiseDensityDpsPerSqrtHz", 0.0, 1.0);
  m.bandwidthHz = f.parameter(n, p, "bandwidthHz", 1.0, 1000.0);
  m.accelBiasSigmaMg = f.parameter(n, p, "accelBiasSigmaMg", 0.0, 200.0);
  m.gyroBiasSigmaDps = f.parameter(n, p, "gyroBiasSigmaDps", 0.0, 50.0);
  m.gyroBiasRandomWalkDpsPerSqrtS = f.parameter(n, p, "gyroBiasRandomWalkDpsPerSqrtS", 0.0, 1.0);
  m.temperatureC = f.parameter(n, p, "temperatureC", -40.0, 85.0);
}

void readAdc(const YamlFields& f, const YAML::Node& root, AdcParams& a) {
  const std::string p = "adc";
  const YAML::Node n = f.required(root, "", "adc");
  a.referenceV = f.parameter(n, p, "referenceV", 0.5, 6.0);
  a.bits = static_cast<int>(f.parameter(n, p, "bits", 8, 16));
  a.noiseLsb = f.parameter(n, p, "noiseLsb", 0.0, 100.0);
  a.batteryDividerRatio = f.parameter(n, p, "batteryDividerRatio", 0.01, 1.0);
}

void readRangefinder(const YamlFields& f, const YAML::Node& root, RangefinderParams& r) {
  const std::string p = "rangefinder";
  const YAML::Node n = f.required(root, "", "rangefinder");
  r.maxRangeM = f.parameter(n, p, "maxRangeM", 0.05, 60.0);
  r.noiseSigmaM = f.parameter(n, p, "noiseSigmaM", 0.0, 1.0);
  r.noiseFraction = f.parameter(n, p, "noiseFraction", 0.0, 0.5);
}

void readWaterSensors(const YamlFields& f, const YAML::Node& root, WaterSensorParams& w) {
  const std::string p = "waterSensors";
  const YAML::Node n = f.required(root, "", "waterSensors");
  w.sensorTimeConstantS = f.parameter(n, p, "sensorTimeConstantS", 0.01, 3600.0);
  w.chamberFlushTimeConstantS = f.parameter(n, p, "chamberFlushTimeConstantS", 0.01, 3600.0);
  w.initialVoltageV = f.parameter(n, p, "initialVoltageV", 0.0, 5.0);
}

void readRadio(const YamlFields& f, const YAML::Node& root, RadioParams& r) {
  const std::string p = "radio";
  const YAML::Node n = f.required(root, "", "radio");
  r.txPowerDbm = f.parameter(n, p, "txPowerDbm", -40.0, 20.0);
  r.waterReferenceDepthM = f.parameter(n, p, "waterReferenceDepthM", 1e-3, 1.0);
  r.calibrationDepthM[0] = f.parameter(n, p, "calibrationDepth1M", 0.0, 10.0);
  r.calibrationRssiDbm[0] = f.parameter(n, p, "calibrationRssi1Dbm", -150.0, 20.0);
  r.calibrationDepthM[1] = f.parameter(n, p, "calibrationDepth2M", 0.0, 10.0);
  r.calibrationRssiDbm[1] = f.parameter(n, p, "calibrationRssi2Dbm", -150.0, 20.0);
  r.sensitivityDbm = f.parameter(n, p, "sensitivityDbm", -150.0, 0.0);
  r.readRangeM = f.parameter(n, p, "readRangeM", 0.0, 10.0);
  r.readRangePacketErrorRate = f.parameter(n, p, "readRangePacketErrorRate", 1e-4, 0.49);
  r.referencePacketBytes = f.parameter(n, p, "referencePacketBytes", 1.0, 255.0);
  r.soilAttenuationDbPerM = f.parameter(n, p, "soilAttenuationDbPerM", 0.0, 1000.0);
  r.airAttenuationDbPerM = f.parameter(n, p, "airAttenuationDbPerM", 0.0, 100.0);
  r.pipeWallLossDb = f.parameter(n, p, "pipeWallLossDb", 0.0, 100.0);
  r.detectionFloorDbm = f.parameter(n, p, "detectionFloorDbm", -200.0, 0.0);
  r.captureThresholdDb = f.parameter(n, p, "captureThresholdDb", 0.0, 60.0);
  r.bitRateBps = f.parameter(n, p, "bitRateBps", 100.0, 1e7);
  r.overheadBytes = static_cast<int>(f.parameter(n, p, "overheadBytes", 0, 64));
  r.fifoBytes = static_cast<int>(f.parameter(n, p, "fifoBytes", 1, 4096));
  r.relayAntennaHeightM = f.parameter(n, p, "relayAntennaHeightM", 0.0, 20.0);

  // Two calibration points fix the exponent and the coupling loss of the water term.
  const double d0 = r.waterReferenceDepthM;
  const double log1 = std::log10(1.0 + r.calibrationDepthM[0] / d0);
  const double log2 = std::log10(1.0 + r.calibrationDepthM[1] / d0);
  if (log2 <= log1 || r.calibrationRssiDbm[1] >= r.calibrationRssiDbm[0]) {
    f.fail(n, p, "calibration point 2 must be deeper and weaker than point 1");
  }
  r.waterExponent = (r.calibrationRssiDbm[0] - r.calibrationRssiDbm[1]) / (10.0 * (log2 - log1));
  const double rssiAtZeroDbm = r.calibrationRssiDbm[0] + 10.0 * r.waterExponent * log1;
  r.couplingLossDb = r.txPowerDbm - rssiAtZeroDbm;
  // PER(m) = 1 / (1 + exp(m / w)) with m the margin above sensitivity: PER(readRange) = given.
  const double marginAtReadRangeDb = rssiAtZeroDbm -
                                     10.0 * r.waterExponent * std::log10(1.0 + r.readRangeM / d0) -
                                     r.sensitivityDbm;
  if (marginAtReadRangeDb <= 0.0) {
    f.fail(n, p, "the read range must lie above the sensitivity for the calibration given");
  }
  r.perWidthDb = marginAtReadRangeDb / std::log(1.0 / r.readRangePacketErrorRate - 1.0);
}

void readTurn(const YamlFields& f, const YAML::Node& root, TurnParams& t) {
  const std::string p = "turn";
  const YAML::Node n = f.required(root, "", "turn");
  t.teeBranchRadiusDiameters = f.parameter(n, p, "teeBranchRadiusDiameters", 0.5, 5.0);
  t.wyeBranchRadiusDiameters = f.parameter(n, p, "wyeBranchRadiusDiameters", 0.5, 5.0);
  t.successToleranceRad = f.parameter(n, p, "successToleranceDeg", 0.1, 45.0) * kPi / 180.0;
}

}  // namespace

std::string defaultRobotParamsPath() {
  return std::string(PIPENAV_SOURCE_DIR) + "/hil/sim/params/robot.yaml";
}

LoadResult<RobotParams> loadRobotParams(const std::string& path) {
  const YamlFields f(path);
  try {
    const YAML::Node root = f.loadDocument(nullptr);
    f.requireMap(root, "");
    RobotParams params;
    params.physicsStepS = f.parameter(root, "", "physicsStepS", 1e-5, 1e-3);
    readMotor(f, root, params.motor);
    readBody(f, root, params.body);
    readContact(f, root, params.contact);
    readFlow(f, root, params.flow);
    readBattery(f, root, params.battery);
    readImu(f, root, params.imu);
    readAdc(f, root, params.adc);
    readRangefinder(f, root, params.rangefinder);
    readWaterSensors(f, root, params.waterSensors);
    readRadio(f, root, params.radio);
    readTurn(f, root, params.turn);
    f.requireAllKeysRead(root);
    return LoadResult<RobotParams>::success(std::move(params));
  } catch (const ConfigError& e) {
    return LoadResult<RobotParams>::failure(e);
  } catch (const YAML::Exception& e) {
    return LoadResult<RobotParams>::failure(
        ConfigError(path, e.mark.line + 1, e.mark.column + 1, "(yaml)", e.msg));
  } catch (const std::exception& e) {  // e.g. std::ios_failure, std::bad_alloc
    return LoadResult<RobotParams>::failure(ConfigError(path, 0, 0, "(file)", e.what()));
  }
}

}  // namespace hil::sim
