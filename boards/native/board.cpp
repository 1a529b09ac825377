// boards/native/board.cpp — command line, console and device fakes of the native (Linux) board.
// SPDX-License-Identifier: Apache-2.0
#include "board.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "kernel/port.hpp"
#include "kernel/port/host/virtual_clock.hpp"
#include "link_transport.hpp"

namespace board {
namespace {

constexpr uint8_t kRadioSlots = 2;

struct RadioSlot {
  host::Cc1200Fake chip;
  void (*handler)() = nullptr;
  bool isEnabled = false;
};

struct ImuSlot {
  host::TwiBus bus{400000UL};
  host::Mpu6050Fake chip;
  void (*handler)() = nullptr;
  bool isEnabled = false;
  uint32_t ticksSinceSample = 0;
};

ImuSlot& imu() {
  static ImuSlot slot;
  return slot;
}

RadioSlot& slot(uint8_t index) {
  static RadioSlot slots[kRadioSlots];
  return slots[index < kRadioSlots ? index : 0];
}

// A falling edge of GPIO0 (packet received or sent) is the radio's interrupt.
void listenToGpio0(uint8_t index) {
  slot(index).chip.setGpio0Listener([index](bool isHigh) {
    RadioSlot& radio = slot(index);
    if (!isHigh && radio.isEnabled && radio.handler != nullptr) {
      radio.handler();
    }
  });
}

// Every millisecond of virtual time: without a world around the process nobody is on the air,
// so a transmission ends within a millisecond; the IMU samples at its configured rate (a robot
// at rest, level, at 25 degC).
void (*rigClock)() = nullptr;

void runDevices() {
  if (rigClock != nullptr) {
    rigClock();
  }
  for (uint8_t i = 0; i < kRadioSlots; ++i) {
    slot(i).chip.completeTransmission();
  }
  ImuSlot& sensor = imu();
  const uint16_t rateHz = sensor.chip.sampleRateHz();
  if (rateHz != 0 && ++sensor.ticksSinceSample >= 1000U / rateHz) {
    sensor.ticksSinceSample = 0;
    sensor.chip.produceSample();
  }
}

/// --seconds range other than 0 (no limit): a tick (a shorter limit would round to 0 cycles,
/// which means no limit) to a simulated day.
constexpr double kMinSeconds = 0.001;
constexpr double kMaxSeconds = 86400.0;

[[noreturn]] void usage(const char* program, const char* problem) {
  std::fprintf(stderr, "%s: %s\nusage: %s [--seconds S] [--link SPEC]\n", program, problem,
               program);
  std::exit(2);
}

}  // namespace

host::Cc1200Fake& radioChip(uint8_t index) { return slot(index).chip; }

void setRigClock(void (*clock)()) { rigClock = clock; }

host::Mpu6050Fake& imuChip() { return imu().chip; }

bool registerImuInterrupt(void (*handler)()) {
  imu().handler = handler;
  return true;
}

void enableImuInterrupt() { imu().isEnabled = true; }

bool registerRadioInterrupt(uint8_t index, void (*handler)()) {
  slot(index).handler = handler;
  return true;
}

void enableRadioInterrupt() { slot(0).isEnabled = true; }
void enableAatInterrupt() { slot(0).isEnabled = true; }
void enableDetInterrupt() { slot(1).isEnabled = true; }

void initialize(int argc, char** argv) {
  double seconds = 10.0;
  const char* linkSpec = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--seconds") == 0 && i + 1 < argc) {
      const char* text = argv[++i];
      char* end = nullptr;
      errno = 0;
      seconds = std::strtod(text, &end);
      // Finite and at most a simulated day (0 = until stopped): "nan", "inf" or "1e30" would
      // run forever or overflow the cycle count.
      if (end == text || *end != '\0' ||
          std::strspn(text, "0123456789+-.eE") != std::strlen(text) || errno == ERANGE ||
          !std::isfinite(seconds) || (seconds != 0.0 && seconds < kMinSeconds) || seconds < 0.0 ||
          seconds > kMaxSeconds) {
        usage(argv[0], "--seconds needs 0 (no limit) or a number of seconds in [0.001, 86400]");
      }
    } else if (std::strcmp(argv[i], "--link") == 0 && i + 1 < argc) {
      linkSpec = argv[++i];
    } else {
      usage(argv[0], "unknown argument");
    }
  }
  kernel::port::host::setStopAtCycles(
      static_cast<uint64_t>(seconds * kernel::port::kCyclesPerSecond));
  kernel::port::host::setDeviceClock(&runDevices);
  host::attachCc1200Fake<0>(&slot(0).chip);
  host::attachCc1200Fake<1>(&slot(1).chip);
  for (uint8_t i = 0; i < kRadioSlots; ++i) {
    listenToGpio0(i);
  }
  ImuSlot& sensor = imu();
  sensor.bus.attach(drivers::mpu6050::kAddressAd0Low, &sensor.chip);
  host::attachTwiBus<0>(&sensor.bus);
  sensor.chip.setAccelerationMps2(0.0f, 0.0f, 9.81f);
  sensor.chip.setAngularRateRadPerS(0.0f, 0.0f, 0.0f);
  sensor.chip.setTemperatureDegC(25.0f);
  sensor.chip.setNoiseLsb(3);  // a real part at rest is never bit-for-bit quiet
  sensor.chip.setIntListener([](bool isHigh) {
    ImuInt::level = isHigh;
    ImuSlot& s = imu();
    if (s.isEnabled && s.handler != nullptr) {
      s.handler();
    }
  });
  // A battery at 12.0 V (3.0 V at the divider) and mid-scale sensors until a world drives them.
  for (uint8_t i = 0; i < 6; ++i) {
    Adc::setResult(i, static_cast<uint16_t>(Adc::kFullScale / 2));
  }
  Adc::setResult(kBatteryAdcIndex,
                 static_cast<uint16_t>(3.0 / 5.0 * 1024.0 * Adc::kSamplesPerResult));
  if (linkSpec != nullptr) {
    std::string error;
    std::unique_ptr<link::Transport> transport = link::openTransport(linkSpec, error);
    if (!transport) {
      std::fprintf(stderr, "%s: --link %s: %s\n", argv[0], linkSpec, error.c_str());
      std::exit(4);
    }
    link::runOverTransport(std::move(transport));
  }
}

uint8_t consoleWrite(const char* data, uint8_t length) {
  std::fwrite(data, 1, length, stdout);
  return length;
}

}  // namespace board
