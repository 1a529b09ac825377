// boards/robot_mega2560_hil/board.hpp — the robot's Mega 2560 as a HIL target: the same apps,
// with IMU, encoders and ADC replaced by sources the rig feeds over SLCAN on UART0 (1 Mbaud),
// the motors and pump reported as frames, and the kernel tick paced by the rig's TimeSync
// frames (lock-step). Design: docs/hil-rig.md, "The AVR HIL image".
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "drivers/avr/eeprom.hpp"
#include "drivers/avr/ext_interrupt.hpp"
#include "drivers/avr/gpio.hpp"
#include "drivers/avr/spi.hpp"
#include "drivers/avr/timer_pwm.hpp"
#include "drivers/cc1200/cc1200.hpp"
#include "drivers/encoder/quadrature.hpp"
#include "drivers/motor/dc_motor.hpp"
#include "drivers/mpu6050/mpu6050_regs.hpp"
#include "drivers/pump/micro_pump.hpp"
#include "drivers/pump/pwm_dac.hpp"
#include "drivers/rangefinder/analog_rangefinder.hpp"
#include "link/frames.hpp"

namespace board {

constexpr const char* kName = "robot_mega2560_hil";
constexpr uint32_t kCpuHz = 16000000UL;
/// UART0 (the Mega's USB serial) carries the SLCAN link: 1 Mbaud exactly at 16 MHz (U2X,
/// UBRR 1), 100,000 bytes/s, so about 4,500 frames/s of the typical 22-byte line each way.
constexpr uint32_t kLinkBaud = 1000000UL;

using StatusLed = avr::Pin<avr::PortB, 7>;  // D13

// ---- The radio: the real CC1200 driver on its pins (in simavr nothing answers: radio=absent).
using RadioMiso = avr::Pin<avr::PortB, 3>;
using RadioCs = avr::Pin<avr::PortB, 0>;
using RadioIrq = avr::Pin<avr::PortD, 2>;
using RadioReset = avr::Pin<avr::PortL, 0>;
using RadioSpi = avr::SpiMaster<4>;
using Radio = drivers::Cc1200<RadioSpi, RadioCs, RadioMiso>;
/// The app's radio interrupt body, run as `isr(context)` from INT2 once enabled.
void attachRadioInterrupt(void (*isr)(void*), void* context);
void enableRadioInterrupt();

// ---- The IMU, fed by the rig's ImuAccel/ImuGyro frames --------------------------------------
/// The MPU-6050 driver's interface (apps/robot/main.cpp uses it), over the latest sample pair the
/// link received. Health is Starting for the driver's start-up time (kImuStartupMs of the rig's
/// world), then Ok once a pair came.
class Imu {
 public:
  void start() {}
  /// Before the kernel ticks (the app's boot loop calls it once a millisecond): one millisecond
  /// of the rig's world passes, as the native board's boot does (board.cpp, "Boot"); then
  /// nothing.
  void update();
  void notifyDataReady() {}
  bool takeSample(drivers::mpu6050::ImuSample& sample);
  drivers::mpu6050::Health health() const;
  uint8_t lastBusError() const { return 0; }
};
/// The app's data-ready body: the link runs `isr(context)` when a new sample pair has been taken.
void attachImuInterrupt(void (*isr)(void*), void* context);
struct ImuInt {
  static bool read() { return true; }  // every notification is a new sample
};
inline void enableImuInterrupt() {}

// ---- Encoders, fed by EncoderCounts ----------------------------------------------------------
template <uint8_t Wheel>
struct Encoder {
  static int32_t count();
  static uint16_t invalidTransitions() { return 0; }
};
using Encoder1 = Encoder<0>;
using Encoder2 = Encoder<1>;
using Encoder3 = Encoder<2>;
constexpr float kEncoderCountsPerWheelRev = 64.0f * 19.0f;
/// The link-fed encoders have no edge interrupts, so no storm to guard against (the robot
/// board's encoder guards: boards/robot_mega2560/board.hpp); the same four sources are reported.
constexpr uint8_t kEncoderEdgeSources = 4;
inline bool serviceEncoderGuards() { return false; }
inline uint8_t encoderStorms(uint8_t) { return 0; }

// ---- Motors and pump: the real outputs, reported to the rig as frames -----------------------
using Motor1InA = avr::Pin<avr::PortA, 0>;
using Motor1InB = avr::Pin<avr::PortA, 1>;
using Motor2InA = avr::Pin<avr::PortA, 2>;
using Motor2InB = avr::Pin<avr::PortA, 3>;
using Motor3InA = avr::Pin<avr::PortA, 4>;
using Motor3InB = avr::Pin<avr::PortA, 5>;
using MotorEnable = avr::Pin<avr::PortA, 6>;
using MotorTimer = avr::FastPwm<4, 799>;
using Motor1 =
    drivers::DcMotor<avr::TimerPwmChannel<MotorTimer, avr::PwmChannel::A>, Motor1InA, Motor1InB>;
using Motor2 =
    drivers::DcMotor<avr::TimerPwmChannel<MotorTimer, avr::PwmChannel::B>, Motor2InA, Motor2InB>;
using Motor3 =
    drivers::DcMotor<avr::TimerPwmChannel<MotorTimer, avr::PwmChannel::C>, Motor3InA, Motor3InB>;
using Motors = drivers::MotorEnable<MotorEnable>;

using PumpEnable = avr::Pin<avr::PortA, 7>;
using PumpAmplitudeTimer = avr::FastPwm<3, 1023>;
using PumpDac = drivers::PwmDac<avr::TimerPwmChannel<PumpAmplitudeTimer, avr::PwmChannel::A>>;
using Pump = drivers::MicroPump<avr::FastPwmClock<5>, PumpEnable, PumpDac>;

// ---- ADC, fed by AdcBattery and Rangefinder --------------------------------------------------
/// ScanningAdc's interface over the rig's values (16 conversions per result, as on the robot).
struct Adc {
  static constexpr uint8_t kSamplesPerResult = 16;
  static constexpr uint16_t kFullScale = 1023U * kSamplesPerResult;
  static void startSweep() {}
  static uint16_t result(uint8_t index);
};
constexpr uint8_t kBatteryAdcIndex = 5;
constexpr uint8_t kRangefinderAdcIndex = 6;
/// A result is the value of the rig's latest frame (no sweep in between).
constexpr bool kAdcResultsAreOfLastSweep = false;

/// The forward rangefinder (the robot board's HRLV-MaxSonar curve), its output made from the
/// rig's Rangefinder frames: valid -> its distance, no target -> the no-target code, sensor
/// fault -> 0 V. Fitted once the rig has sent one; until then its entry reads 0 V (a fault).
constexpr drivers::RangefinderCurve kRangefinderCurve = drivers::kHrlvMaxSonarCurve;
bool rangefinderFitted();

/// Motion commands from the rig's ControlCommand frames, oldest first (a queue of 4).
using ControlCommandFrame = hil::protocol::ControlCommand;
bool takeControlCommand(ControlCommandFrame& command);

/// The MCU's 4 KiB EEPROM (configuration kept over resets: the mission map, the relay's
/// junction command and key).
using Eeprom = avr::Eeprom;

/// Pins in their safe state, UART0 at kLinkBaud with the SLCAN link, the lock-step gate on
/// Timer0/Timer1; enables interrupts. Call first in main().
void initialize(int argc, char** argv);

/// The console has no wire of its own here (UART0 is the link): output is dropped, counted.
uint8_t consoleWrite(const char* data, uint8_t length);
inline bool consoleRead(uint8_t&) { return false; }
inline uint16_t consoleInputLost() { return 0; }

}  // namespace board
