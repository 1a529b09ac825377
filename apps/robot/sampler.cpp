// apps/robot/sampler.cpp — the sampling sequence (see sampler.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/sampler.hpp"

namespace robot {
namespace {

// How bad a status is: a record keeps the worst its window saw.
uint8_t severity(drivers::SensorStatus s) {
  switch (s) {
    case drivers::SensorStatus::Ok:
      return 0;
    case drivers::SensorStatus::BelowRange:
    case drivers::SensorStatus::AboveRange:
      return 1;
    case drivers::SensorStatus::Saturated:
      return 2;
    case drivers::SensorStatus::NoSample:
      return 3;
    case drivers::SensorStatus::BadCalibration:
      return 4;
  }
  return 4;
}

}  // namespace

bool Sampler::start(drivers::PumpSequencer& pump, uint16_t rna, uint32_t nowMs) {
  return start(pump.start(config_.pumpFrequencyHz, config_.pumpAmplitudeVpp, config_.pumpMs, nowMs),
               rna, nowMs);
}

bool Sampler::start(drivers::PumpSequencer::Status pumpStatus, uint16_t rna, uint32_t nowMs) {
  pumpStatus_ = pumpStatus;
  if (pumpStatus != drivers::PumpSequencer::Status::Ok) {
    state_ = SamplerState::Failed;
    return false;
  }
  rna_ = rna;
  startMs_ = nowMs;
  taken_ = 0;
  for (uint8_t i = 0; i < kWaterSensorCount; ++i) {
    sum_[i] = 0.0f;
    ok_[i] = 0;
    worst_[i] = drivers::SensorStatus::Ok;
  }
  state_ = SamplerState::Settling;
  return true;
}

void Sampler::step(const drivers::SensorChannel* sensors, uint32_t nowMs) {
  if (state_ == SamplerState::Settling && nowMs - startMs_ >= config_.settleMs) {
    state_ = SamplerState::Sampling;
  }
  if (state_ != SamplerState::Sampling) {
    return;
  }
  for (uint8_t i = 0; i < kWaterSensorCount; ++i) {
    const drivers::SensorChannel& s = sensors[i];
    const drivers::SensorStatus status = s.status();
    if (severity(status) > severity(worst_[i])) {
      worst_[i] = status;
    }
    // The channel converts raw -> voltage -> current -> analyte and low-passes it. An
    // out-of-range sample keeps its converted value (flagged); a saturated one its bound.
    float value = 0.0f;
    switch (status) {
      case drivers::SensorStatus::Ok:
        value = s.value();
        break;
      case drivers::SensorStatus::BelowRange:
      case drivers::SensorStatus::AboveRange:
      case drivers::SensorStatus::Saturated:
        value = s.rawValue();
        break;
      case drivers::SensorStatus::NoSample:
      case drivers::SensorStatus::BadCalibration:
        continue;  // no value at all: the status says so
    }
    sum_[i] += value;
    ++ok_[i];
  }
  const uint8_t wanted = config_.samples == 0 ? 1 : config_.samples;
  if (++taken_ < wanted) {
    return;
  }
  ++counter_;
  for (uint8_t i = 0; i < kWaterSensorCount; ++i) {
    MeasurementRecord& r = records_[i];
    r.rna = rna_;
    r.sampleCounter = counter_;
    r.sensorId = i;
    r.status = worst_[i];
    r.value = ok_[i] == 0 ? 0.0f : sum_[i] / static_cast<float>(ok_[i]);
  }
  state_ = SamplerState::Done;
}

}  // namespace robot
