// apps/robot/sampler.hpp — part 3 of the operation (seed paper Algorithm 2): the micro-pump on,
// the sensors left to settle, the five water sensors sampled and averaged, and one measurement
// record per sensor built for the session to send; an out-of-range or saturated sensor is
// flagged in its record, never dropped.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/robot/sensor_fit.hpp"
#include "drivers/analog/sensor_channel.hpp"
#include "drivers/pump/micro_pump.hpp"

namespace robot {

/// One measurement as the data packet carries it.
struct MeasurementRecord {
  uint16_t rna;                  ///< the relay node it was taken under
  uint16_t sampleCounter;        ///< counts stops with samples since boot (wraps at 65535)
  uint8_t sensorId;              ///< robot::WaterSensor
  drivers::SensorStatus status;  ///< Ok, or the worst status seen in the sampling window
  float value;                   ///< mean analyte value in the sensor's unit (see below)
};

struct SamplerConfig {
  uint16_t pumpFrequencyHz = 100;   ///< within PumpSequencer's 25..300 Hz
  uint16_t pumpAmplitudeVpp = 200;  ///< within 80..250 Vpp
  uint32_t pumpMs = 10000;          ///< the pump's run: the chamber is exchanged several times
  /// From the pump's start to the first sample (the paper's one minute, V-B-3).
  uint32_t settleMs = 60000;
  uint8_t samples = 10;  ///< sensor samples averaged per record (one per call), >= 1
};

enum class SamplerState : uint8_t {
  Idle = 0,
  Settling = 1,  ///< the pump runs, then the sensors settle
  Sampling = 2,
  Done = 3,    ///< records() holds kWaterSensorCount records
  Failed = 4,  ///< the pump refused the run (its status in pumpStatus())
};

/// Driven by one step() per sensor period (after the SensorChannels' update()).
class Sampler {
 public:
  explicit Sampler(const SamplerConfig& config = SamplerConfig()) : config_(config) {}

  /// Starts a sample under node `rna` at `nowMs`: asks `pump` for its run. Returns false (state
  /// Failed) when the pump refuses it.
  bool start(drivers::PumpSequencer& pump, uint16_t rna, uint32_t nowMs);
  /// Starts with the pump run request left to the caller (the board's MicroPump::start with
  /// pumpFrequencyHz, pumpAmplitudeVpp, pumpMs); `pumpStatus` is what it returned.
  bool start(drivers::PumpSequencer::Status pumpStatus, uint16_t rna, uint32_t nowMs);
  /// One step: the sensors as they are now (their latest status and filtered value).
  void step(const drivers::SensorChannel* sensors, uint32_t nowMs);
  void reset() { state_ = SamplerState::Idle; }

  SamplerState state() const { return state_; }
  bool isDone() const { return state_ == SamplerState::Done; }
  const MeasurementRecord* records() const { return records_; }
  static constexpr uint8_t recordCount() { return kWaterSensorCount; }
  drivers::PumpSequencer::Status pumpStatus() const { return pumpStatus_; }
  const SamplerConfig& config() const { return config_; }

 private:
  SamplerConfig config_;
  SamplerState state_ = SamplerState::Idle;
  drivers::PumpSequencer::Status pumpStatus_ = drivers::PumpSequencer::Status::Ok;
  uint32_t startMs_ = 0;
  uint16_t rna_ = 0;
  uint16_t counter_ = 0;
  uint8_t taken_ = 0;
  float sum_[kWaterSensorCount] = {};
  uint8_t ok_[kWaterSensorCount] = {};
  drivers::SensorStatus worst_[kWaterSensorCount] = {};
  MeasurementRecord records_[kWaterSensorCount] = {};
};

}  // namespace robot
