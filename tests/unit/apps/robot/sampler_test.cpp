// tests/unit/apps/robot/sampler_test.cpp — the sampling sequence of Algorithm 2: the pump's run,
// nothing sampled before the settling time, the average of the configured samples, a saturated
// or out-of-range sensor flagged in its record and never dropped, a refused pump run.
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/sampler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using drivers::SensorChannel;
using drivers::SensorStatus;

constexpr uint16_t kFullScale = 1023 * 16;

struct Sensors {
  std::vector<SensorChannel> channels;
  Sensors() {
    for (uint8_t i = 0; i < robot::kWaterSensorCount; ++i) {
      channels.emplace_back(robot::waterSensorCalibration(i));
    }
  }
  void feed(const uint16_t raw[robot::kWaterSensorCount]) {
    for (uint8_t i = 0; i < robot::kWaterSensorCount; ++i) {
      channels[i].update(raw[i], kFullScale, 0.1f);
    }
  }
};

robot::SamplerConfig quick() {
  robot::SamplerConfig c;
  c.settleMs = 60000;
  c.samples = 4;
  return c;
}

TEST(SamplerTest, PumpsSettlesThenAveragesIntoRecords) {
  drivers::PumpSequencer pump;
  robot::Sampler sampler(quick());
  Sensors sensors;
  ASSERT_TRUE(sampler.start(pump, 7, 1000));
  EXPECT_TRUE(pump.isRunning());
  EXPECT_EQ(sampler.state(), robot::SamplerState::Settling);
  const uint16_t raw[robot::kWaterSensorCount] = {8000, 6000, 5000, 7000, 9000};
  uint32_t t = 1000;
  for (; t < 1000 + 60000; t += 100) {
    sensors.feed(raw);
    sampler.step(sensors.channels.data(), t);
    ASSERT_EQ(sampler.state(), robot::SamplerState::Settling) << t;  // the minute is not over
  }
  for (int i = 0; i < 3; ++i, t += 100) {
    sensors.feed(raw);
    sampler.step(sensors.channels.data(), t);
    EXPECT_EQ(sampler.state(), robot::SamplerState::Sampling);
  }
  sensors.feed(raw);
  sampler.step(sensors.channels.data(), t);
  ASSERT_TRUE(sampler.isDone());
  for (uint8_t i = 0; i < robot::kWaterSensorCount; ++i) {
    const robot::MeasurementRecord& r = sampler.records()[i];
    EXPECT_EQ(r.rna, 7);
    EXPECT_EQ(r.sensorId, i);
    EXPECT_EQ(r.sampleCounter, 1);
    const SensorChannel& c = sensors.channels[i];
    EXPECT_EQ(r.status, c.status());
    // Steady input: the mean is the channel's value (filtered when Ok, converted when flagged).
    const float expected = c.status() == SensorStatus::Ok ? c.value() : c.rawValue();
    EXPECT_NEAR(r.value, expected, 1e-3f * (1.0f + std::fabs(expected))) << int(i);
  }
  // A second stop counts on.
  ASSERT_TRUE(sampler.start(pump, 8, t));
  t += 60000;
  for (int i = 0; i < 4; ++i, t += 100) {
    sampler.step(sensors.channels.data(), t);
  }
  ASSERT_TRUE(sampler.isDone());
  EXPECT_EQ(sampler.records()[0].sampleCounter, 2);
  EXPECT_EQ(sampler.records()[0].rna, 8);
}

TEST(SamplerTest, SaturatedSensorIsFlaggedNotDropped) {
  drivers::PumpSequencer pump;
  robot::Sampler sampler(quick());
  Sensors sensors;
  ASSERT_TRUE(sampler.start(pump, 3, 0));
  // Sensor 2 (turbidity) reads full scale: the ADC rail.
  const uint16_t raw[robot::kWaterSensorCount] = {8000, 6000, kFullScale, 7000, 9000};
  uint32_t t = 60000;
  for (int i = 0; i < 4; ++i, t += 100) {
    sensors.feed(raw);
    sampler.step(sensors.channels.data(), t);
  }
  ASSERT_TRUE(sampler.isDone());
  ASSERT_EQ(sensors.channels[2].status(), SensorStatus::Saturated);
  EXPECT_EQ(robot::Sampler::recordCount(), 5);
  EXPECT_EQ(sampler.records()[2].status, SensorStatus::Saturated);
  EXPECT_FLOAT_EQ(sampler.records()[2].value, sensors.channels[2].rawValue());  // the bound
  EXPECT_EQ(sampler.records()[2].sensorId, 2);
  EXPECT_EQ(sampler.records()[1].status, sensors.channels[1].status());
}

TEST(SamplerTest, OneBadSampleInTheWindowFlagsTheRecord) {
  drivers::PumpSequencer pump;
  robot::Sampler sampler(quick());
  Sensors sensors;
  ASSERT_TRUE(sampler.start(pump, 3, 0));
  const uint16_t good[robot::kWaterSensorCount] = {8000, 6000, 5000, 7000, 9000};
  uint16_t bad[robot::kWaterSensorCount] = {8000, 6000, 5000, 7000, 0};  // sensor 4 at 0
  uint32_t t = 60000;
  sensors.feed(good);
  sampler.step(sensors.channels.data(), t);
  sensors.feed(bad);
  ASSERT_EQ(sensors.channels[4].status(), SensorStatus::Saturated);
  sampler.step(sensors.channels.data(), t + 100);
  sensors.feed(good);
  sampler.step(sensors.channels.data(), t + 200);
  sensors.feed(good);
  sampler.step(sensors.channels.data(), t + 300);
  ASSERT_TRUE(sampler.isDone());
  EXPECT_EQ(sampler.records()[4].status, SensorStatus::Saturated);
  EXPECT_EQ(sampler.records()[0].status, sensors.channels[0].status());
}

TEST(SamplerTest, NoSampleIsReportedAsSuch) {
  drivers::PumpSequencer pump;
  robot::Sampler sampler(quick());
  Sensors sensors;  // never fed
  ASSERT_TRUE(sampler.start(pump, 3, 0));
  for (uint32_t t = 60000; !sampler.isDone() && t < 61000; t += 100) {
    sampler.step(sensors.channels.data(), t);
  }
  ASSERT_TRUE(sampler.isDone());
  EXPECT_EQ(sampler.records()[0].status, SensorStatus::NoSample);
  EXPECT_FLOAT_EQ(sampler.records()[0].value, 0.0f);
}

TEST(SamplerTest, ARefusedPumpRunFailsTheSample) {
  drivers::PumpSequencer pump;
  robot::SamplerConfig c = quick();
  c.pumpFrequencyHz = 400;  // beyond the mp-Driver's 300 Hz
  robot::Sampler sampler(c);
  EXPECT_FALSE(sampler.start(pump, 3, 0));
  EXPECT_EQ(sampler.state(), robot::SamplerState::Failed);
  EXPECT_EQ(sampler.pumpStatus(), drivers::PumpSequencer::Status::FrequencyOutOfRange);
  EXPECT_FALSE(pump.isRunning());
  Sensors sensors;
  sampler.step(sensors.channels.data(), 100000);
  EXPECT_EQ(sampler.state(), robot::SamplerState::Failed);
}

TEST(SamplerTest, SettlingTimeIsConfigurable) {
  drivers::PumpSequencer pump;
  robot::SamplerConfig c = quick();
  c.settleMs = 5000;
  c.samples = 1;
  robot::Sampler sampler(c);
  Sensors sensors;
  ASSERT_TRUE(sampler.start(pump, 3, 0));
  sampler.step(sensors.channels.data(), 4999);
  EXPECT_FALSE(sampler.isDone());
  sampler.step(sensors.channels.data(), 5000);
  EXPECT_TRUE(sampler.isDone());
}

}  // namespace
