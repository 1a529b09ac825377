// drivers/host/fake_io.hpp — host stand-ins for pins, PWM channels, the pump clock, a DAC and
// the ADC scan: the same static interfaces as the AVR types, backed by plain state in an I/O
// bank that tests and the world model read and set. One bank per simulated MCU: a process that
// runs several firmware instances gives each its own (setIoBank), as each board has its own pins.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

namespace host {

/// The state behind every fake pin, channel and ADC of one simulated MCU, indexed by the fakes'
/// `Id` template arguments.
struct IoBank {
  static constexpr unsigned kPins = 64;
  static constexpr unsigned kChannels = 16;
  static constexpr unsigned kAdcEntries = 16;

  bool pinLevel[kPins] = {};
  bool pinIsOutput[kPins] = {};
  uint16_t pwmDutyCounts[kChannels] = {};
  bool pwmIsConnected[kChannels] = {};
  uint16_t clockTop[kChannels] = {};
  uint16_t clockCompare[kChannels] = {};
  bool clockIsEnabled[kChannels] = {};
  uint16_t dacCode[kChannels] = {};
  uint8_t adcChannels[kAdcEntries] = {};
  uint16_t adcResults[kAdcEntries] = {};
  uint16_t adcSweeps = 0;
};

/// The bank the fakes act on now: the process's own unless setIoBank() chose another.
IoBank& ioBank();
/// Makes `bank` current (nullptr: the process's own again). The bank must outlive its use.
void setIoBank(IoBank* bank);

/// A pin (drivers/bus/spi.hpp PinArchetype). `Id` names its place in the bank.
template <unsigned Id>
struct FakePin {
  static_assert(Id < IoBank::kPins, "pin id beyond the bank");
  static void setOutput() { isOutput() = true; }
  static void setInput() { isOutput() = false; }
  static void setInputPullUp() {
    isOutput() = false;
    level() = true;
  }
  static void set() { level() = true; }
  static void reset() { level() = false; }
  static void set(bool isHigh) { level() = isHigh; }
  static void toggle() { level() = !level(); }
  static bool read() { return level(); }

  static bool& level() { return ioBank().pinLevel[Id]; }
  static bool& isOutput() { return ioBank().pinIsOutput[Id]; }
};

/// A PWM channel (the `Pwm` concept of drivers/motor/dc_motor.hpp).
template <unsigned Id, uint16_t Top>
struct FakePwmChannel {
  static_assert(Id < IoBank::kChannels, "channel id beyond the bank");
  static constexpr uint16_t kTop = Top;
  static void connect() { isConnected() = true; }
  static void setDuty(uint16_t counts) { dutyCounts() = counts > Top ? Top : counts; }
  static uint16_t duty() { return dutyCounts(); }

  static uint16_t& dutyCounts() { return ioBank().pwmDutyCounts[Id]; }
  static bool& isConnected() { return ioBank().pwmIsConnected[Id]; }
};

/// A clock output (the `Clock` concept of drivers/pump/micro_pump.hpp).
template <unsigned Id>
struct FakeClockOutput {
  static_assert(Id < IoBank::kChannels, "clock id beyond the bank");
  static void setPeriod(uint16_t newTop, uint16_t newCompare) {
    top() = newTop;
    compare() = newCompare;
  }
  static void enable() { isEnabled() = true; }
  static void disable() { isEnabled() = false; }

  static uint16_t& top() { return ioBank().clockTop[Id]; }
  static uint16_t& compare() { return ioBank().clockCompare[Id]; }
  static bool& isEnabled() { return ioBank().clockIsEnabled[Id]; }
};

/// A DAC output (the `Dac` concept of drivers/pump/micro_pump.hpp).
template <unsigned Id>
struct FakeDac {
  static_assert(Id < IoBank::kChannels, "DAC id beyond the bank");
  static void setCode(uint16_t newCode) { code() = newCode; }
  static uint16_t& code() { return ioBank().dacCode[Id]; }
};

/// The ADC scan (avr::ScanningAdc's interface): results are what the test or the world set.
/// One per bank.
template <uint8_t ChannelCount, uint8_t OversampleLog2>
struct FakeScanningAdc {
  static_assert(ChannelCount <= IoBank::kAdcEntries, "more ADC entries than the bank holds");
  static constexpr uint8_t kSamplesPerResult = 1U << OversampleLog2;
  static constexpr uint16_t kFullScale = 1023U * kSamplesPerResult;

  static void initialize(const uint8_t (&channelList)[ChannelCount]) {
    for (uint8_t i = 0; i < ChannelCount; ++i) {
      ioBank().adcChannels[i] = channelList[i];
    }
  }
  static void startSweep() {}
  static bool isSweeping() { return false; }
  static uint16_t result(uint8_t index) { return ioBank().adcResults[index]; }
  static uint16_t sweeps() { return ioBank().adcSweeps; }
  /// Sets the raw sum of entry `index` (as `1023 * samples * volts / 5 V` would be).
  static void setResult(uint8_t index, uint16_t raw) {
    ioBank().adcResults[index] = raw > kFullScale ? kFullScale : raw;
    ++ioBank().adcSweeps;
  }
};

}  // namespace host
