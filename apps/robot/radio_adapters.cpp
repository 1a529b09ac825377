// apps/robot/radio_adapters.cpp — records to measurements, commands to ways (radio_adapters.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/radio_adapters.hpp"

namespace robot {

session::Measurement measurementFrom(const MeasurementRecord* records, uint8_t count,
                                     uint32_t takenMs) {
  session::Measurement m = {};
  m.takenMs = takenMs;
  for (uint8_t i = 0; i < count && i < session::kSensorCount; ++i) {
    const float milli = records[i].value * 1000.0f;
    // NaN fails both compares and stays 0, flagged below (a sensor without a value).
    int32_t value = 0;
    if (milli >= 2147483520.0f) {
      value = INT32_MAX;
    } else if (milli <= -2147483520.0f) {
      value = INT32_MIN;
    } else if (milli == milli) {
      value = static_cast<int32_t>(milli + (milli >= 0.0f ? 0.5f : -0.5f));
    }
    m.values[i] = value;
    if (records[i].status != drivers::SensorStatus::Ok || milli != milli) {
      m.flags = static_cast<uint8_t>(m.flags | (1U << i));
    }
  }
  return m;
}

bool relayCommandFrom(const session::MotionCommandBody& body, uint16_t rna,
                      ConfigurationType mapped, RelayCommand& command) {
  command.rna = rna;
  command.turnAzimuthDeg = body.turnAzimuthDeg;
  command.turnSpeedMmps = 0;
  switch (body.phase) {
    case 3:  // Turn: the fitting's own angle is its turning way
      if (configurationTurnDeg(mapped) == 0 || body.turnAngleDeg != configurationTurnDeg(mapped)) {
        return false;
      }
      command.kind = mapped;
      command.turnSpeedMmps = static_cast<uint16_t>(body.speedMmps < 0 ? 0 : body.speedMmps);
      return true;
    case 1:  // TrackSpeed: straight through a junction's run
      if (mapped == ConfigurationType::TeeRun || mapped == ConfigurationType::TeeBranch) {
        command.kind = ConfigurationType::TeeRun;
        return true;
      }
      if (mapped == ConfigurationType::WyeRun || mapped == ConfigurationType::WyeBranch) {
        command.kind = ConfigurationType::WyeRun;
        return true;
      }
      return false;
    case 2:  // HoldStill: the mission ends here
      if (mapped != ConfigurationType::End) {
        return false;
      }
      command.kind = ConfigurationType::End;
      return true;
    default:
      return false;
  }
}

}  // namespace robot
