// tests/unit/drivers/micro_pump_test.cpp — pump requests, driver settings, timed runs.
// SPDX-License-Identifier: Apache-2.0
#include "drivers/pump/micro_pump.hpp"

#include <gtest/gtest.h>

#include "drivers/host/fake_io.hpp"
#include "drivers/pump/pwm_dac.hpp"

namespace {

using Status = drivers::PumpSequencer::Status;

TEST(PumpSequencerTest, RefusesOutOfRangeRequestsAndChangesNothing) {
  drivers::PumpSequencer pump;
  EXPECT_EQ(pump.start(24, 150, 1000, 0), Status::FrequencyOutOfRange);
  EXPECT_EQ(pump.start(301, 150, 1000, 0), Status::FrequencyOutOfRange);
  EXPECT_EQ(pump.start(100, 79, 1000, 0), Status::AmplitudeOutOfRange);
  EXPECT_EQ(pump.start(100, 251, 1000, 0), Status::AmplitudeOutOfRange);
  EXPECT_EQ(pump.start(100, 150, 0, 0), Status::ZeroDuration);
  EXPECT_FALSE(pump.isRunning());
}

TEST(PumpSequencerTest, ClockIsFourTimesThePumpFrequency) {
  // 100 Hz pump -> 400 Hz clock -> 250 kHz / 400 = 625 counts, TOP 624.
  const drivers::PumpSettings s = drivers::PumpSequencer::settingsFor(100, 80);
  EXPECT_EQ(s.clockTop, 624);
  EXPECT_EQ(s.clockCompare, 312);
  EXPECT_EQ(drivers::PumpSequencer::settingsFor(25, 80).clockTop, 2499);
  EXPECT_EQ(drivers::PumpSequencer::settingsFor(300, 80).clockTop, 207);
}

TEST(PumpSequencerTest, AmplitudeMapsToTheDriverInputVoltage) {
  // 80 Vpp -> 0.35 V, 250 Vpp -> 1.30 V, on a 12-bit DAC at 5 V.
  EXPECT_EQ(drivers::PumpSequencer::settingsFor(100, 80).dacCode, 287);
  EXPECT_EQ(drivers::PumpSequencer::settingsFor(100, 250).dacCode, 1065);
  const uint16_t mid = drivers::PumpSequencer::settingsFor(100, 165).dacCode;
  EXPECT_NEAR(mid, (287 + 1065) / 2, 1);
}

TEST(PumpSequencerTest, RunsForItsDurationAndCountsPumpedTime) {
  drivers::PumpSequencer pump;
  ASSERT_EQ(pump.start(100, 200, 60000, 1000), Status::Ok);
  EXPECT_TRUE(pump.update(1000));
  EXPECT_TRUE(pump.update(30000));
  EXPECT_TRUE(pump.update(60999));
  EXPECT_FALSE(pump.update(61000));
  EXPECT_FALSE(pump.isRunning());
  EXPECT_EQ(pump.pumpedMs(), 60000U);
  EXPECT_FALSE(pump.update(70000));
  EXPECT_EQ(pump.pumpedMs(), 60000U);
}

TEST(MicroPumpTest, DrivesEnableClockAndDac) {
  using Clock = host::FakeClockOutput<1>;
  using Enable = host::FakePin<30>;
  using Dac = host::FakeDac<1>;
  drivers::MicroPump<Clock, Enable, Dac> pump;
  pump.initialize();
  EXPECT_TRUE(Enable::isOutput());
  EXPECT_FALSE(Enable::level());
  ASSERT_EQ(pump.start(100, 250, 500, 0), Status::Ok);
  pump.update(0);
  EXPECT_TRUE(Enable::level());
  EXPECT_TRUE(Clock::isEnabled());
  EXPECT_EQ(Clock::top(), 624);
  EXPECT_EQ(Dac::code(), 1065);
  pump.update(500);
  EXPECT_FALSE(Enable::level());
  EXPECT_FALSE(Clock::isEnabled());
}

TEST(PwmDacTest, ScalesTwelveBitCodesToThePwmRangeAndClamps) {
  using Pwm = host::FakePwmChannel<9, 1023>;
  using Dac = drivers::PwmDac<Pwm>;
  Dac::initialize();
  EXPECT_TRUE(Pwm::isConnected());
  EXPECT_EQ(Pwm::dutyCounts(), 0);
  Dac::setCode(4095);
  EXPECT_EQ(Pwm::dutyCounts(), 1023);
  Dac::setCode(2048);
  EXPECT_EQ(Pwm::dutyCounts(), 512);
  Dac::setCode(287);  // 0.35 V: the pump's 80 Vpp
  EXPECT_EQ(Pwm::dutyCounts(), 72);
  Dac::setCode(60000);
  EXPECT_EQ(Pwm::dutyCounts(), 1023);
}

}  // namespace
