// boards/native/board.cpp — command line, console and device fakes of the native (Linux) board.
// SPDX-License-Identifier: Apache-2.0
#include "board.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "devices.hpp"
#include "kernel/port.hpp"
#include "kernel/port/host/virtual_clock.hpp"
#include "link_transport.hpp"

namespace board {
namespace {

Instance* activeInstance = nullptr;

// With no board active (before the first board call, or after the active one went) the
// process's own takes over.
Instance& activeBoard() {
  if (activeInstance == nullptr) {
    Instance::process().activate();
  }
  return *activeInstance;
}

// Every millisecond of the active board's virtual time: without a world around the process
// nobody is on the air, so a transmission ends within a millisecond; the IMU samples at its
// configured rate (a robot at rest, level, at 25 degC).
void runDevices() {
  Instance::Devices& d = activeDevices();
  if (d.rigClock != nullptr) {
    d.rigClock(d.rigContext);
  }
  for (RadioSlot& radio : d.radios) {
    radio.chip.completeTransmission();
  }
  ImuSlot& sensor = d.imu;
  const uint16_t rateHz = sensor.chip.sampleRateHz();
  if (rateHz != 0 && ++sensor.ticksSinceSample >= 1000U / rateHz) {
    sensor.ticksSinceSample = 0;
    sensor.chip.produceSample();
  }
}

// Powers the active board's devices up: fakes on their buses, interrupt lines wired, a robot at
// rest, a battery at 12.0 V (3.0 V at the divider) and mid-scale sensors until a world drives them.
void powerUp(Instance::Devices& d) {
  kernel::port::host::setDeviceClock(&runDevices);
  for (RadioSlot& radio : d.radios) {
    radio.chip.setGpio0Listener([&radio](bool isHigh) {
      // A falling edge of GPIO0 (packet received or sent) is the radio's interrupt.
      if (!isHigh && radio.isEnabled) {
        radio.handler();
      }
    });
  }
  ImuSlot& sensor = d.imu;
  sensor.bus.attach(drivers::mpu6050::kAddressAd0Low, &sensor.chip);
  sensor.chip.setAccelerationMps2(0.0f, 0.0f, 9.81f);
  sensor.chip.setAngularRateRadPerS(0.0f, 0.0f, 0.0f);
  sensor.chip.setTemperatureDegC(25.0f);
  sensor.chip.setNoiseLsb(3);  // a real part at rest is never bit-for-bit quiet
  sensor.chip.setIntListener([&sensor](bool isHigh) {
    ImuInt::level() = isHigh;
    if (sensor.isEnabled) {
      sensor.handler();
    }
  });
  for (uint8_t i = 0; i < 6; ++i) {
    Adc::setResult(i, static_cast<uint16_t>(Adc::kFullScale / 2));
  }
  Adc::setResult(kBatteryAdcIndex,
                 static_cast<uint16_t>(3.0 / 5.0 * 1024.0 * Adc::kSamplesPerResult));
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

Instance::Instance() : devices_(new Devices) {
  Instance* const previous = activeInstance;
  activate();
  powerUp(*devices_);
  if (previous != nullptr) {
    previous->activate();
  }
}

Instance::~Instance() {
  if (isActive()) {
    activeInstance = nullptr;  // the process's board again (its machine and bank take over below)
    host::setIoBank(nullptr);
    host::attachCc1200Fake<0>(nullptr);
    host::attachCc1200Fake<1>(nullptr);
    host::attachTwiBus<0>(nullptr);
  }
}

// The kernel machine, the I/O bank and the static fake bus types all point at this board.
void Instance::activate() {
  activeInstance = this;
  machine_.makeCurrent();
  host::setIoBank(&io_);
  host::attachCc1200Fake<0>(&devices_->radios[0].chip);
  host::attachCc1200Fake<1>(&devices_->radios[1].chip);
  host::attachTwiBus<0>(&devices_->imu.bus);
}

bool Instance::isActive() const { return activeInstance == this; }

Instance& Instance::process() {
  static Instance board;  // made (and activated) by the first board call
  return board;
}

Instance& Instance::active() { return activeBoard(); }

Instance::Devices& activeDevices() { return activeBoard().devices(); }

host::Cc1200Fake& radioChip(uint8_t index) {
  return activeDevices().radios[index < Instance::Devices::kRadioSlots ? index : 0].chip;
}

void setRigClock(void (*clock)(void*), void* context) {
  activeDevices().rigClock = clock;
  activeDevices().rigContext = context;
}

host::Mpu6050Fake& imuChip() { return activeDevices().imu.chip; }

void attachImuInterrupt(void (*isr)(void*), void* context) {
  activeDevices().imu.handler = {isr, context};
}

void enableImuInterrupt() { activeDevices().imu.isEnabled = true; }

void attachRadioInterrupt(void (*isr)(void*), void* context) {
  activeDevices().radios[0].handler = {isr, context};
}
void attachAatInterrupt(void (*isr)(void*), void* context) { attachRadioInterrupt(isr, context); }
void attachDetInterrupt(void (*isr)(void*), void* context) {
  activeDevices().radios[1].handler = {isr, context};
}

void enableRadioInterrupt() { activeDevices().radios[0].isEnabled = true; }
void enableAatInterrupt() { activeDevices().radios[0].isEnabled = true; }
void enableDetInterrupt() { activeDevices().radios[1].isEnabled = true; }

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
  Instance::process().activate();
  kernel::port::host::setStopAtCycles(
      static_cast<uint64_t>(seconds * kernel::port::kCyclesPerSecond));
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
  const Instance::Devices& d = activeDevices();
  if (d.consoleOutput != nullptr) {
    d.consoleOutput(d.consoleContext, data, length);
  } else {
    std::fwrite(data, 1, length, stdout);
  }
  return length;
}

void setConsoleOutput(void (*output)(void*, const char*, uint8_t), void* context) {
  activeDevices().consoleOutput = output;
  activeDevices().consoleContext = context;
}

}  // namespace board
