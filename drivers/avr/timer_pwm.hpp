// drivers/avr/timer_pwm.hpp — ATmega2560 16-bit timers (1, 3, 4, 5) as PWM generators.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <avr/io.h>
#include <stdint.h>

#include "drivers/avr/gpio.hpp"

namespace avr {

/// Data-space address of TCCRnA of a 16-bit timer; the other registers follow at fixed
/// offsets (datasheet "16-bit Timer/Counter (1, 3, 4, 5)" register summary).
template <uint8_t N>
struct Timer16Base;
template <>
struct Timer16Base<1> {
  static constexpr uint16_t kAddress = 0x80;
};
template <>
struct Timer16Base<3> {
  static constexpr uint16_t kAddress = 0x90;
};
template <>
struct Timer16Base<4> {
  static constexpr uint16_t kAddress = 0xA0;
};
template <>
struct Timer16Base<5> {
  static constexpr uint16_t kAddress = 0x120;
};

enum class PwmChannel : uint8_t { A, B, C };

/// Whether pin P is the output OCnX of 16-bit timer `timer` (1, 3, 4, 5) channel `channel`
/// (datasheet table 1-1, the Mega's OC pins): a board static_asserts its PWM pins against the
/// timer channels it drives them with, so a pin moved off that output fails to compile.
template <typename P>
constexpr bool isPwmOutput(uint8_t timer, PwmChannel channel) {
  return (timer == 1 && P::PortType::kPin == PortB::kPin &&
          P::kBit == 5 + static_cast<uint8_t>(channel)) ||
         (timer == 3 && P::PortType::kPin == PortE::kPin &&
          P::kBit == 3 + static_cast<uint8_t>(channel)) ||
         (timer == 4 && P::PortType::kPin == PortH::kPin &&
          P::kBit == 3 + static_cast<uint8_t>(channel)) ||
         (timer == 5 && P::PortType::kPin == PortL::kPin &&
          P::kBit == 3 + static_cast<uint8_t>(channel));
}

/// Timer N in fast PWM with TOP in ICRn (WGM mode 14), prescaler 1: the frequency is
/// F_CPU / (TOP + 1), and a channel's duty is 0..TOP counts (TOP = always high; 0 leaves a
/// one-cycle spike per period, harmless to a bridge). For the motors: TOP = 799 gives
/// 20 kHz (inaudible, the VNH5019's limit) with 800 duty steps (9.6 bits). Fast rather than
/// phase-correct PWM: twice the resolution at the same frequency, and simavr models mode 14
/// (it does not model mode 10, so the motor outputs could not be checked there).
template <uint8_t N, uint16_t Top>
class FastPwm {
  static_assert(Top >= 3, "TOP must be at least 3");

 public:
  static constexpr uint8_t kTimer = N;
  static constexpr uint16_t kTop = Top;
  static constexpr uint32_t kFrequencyHz = F_CPU / (Top + 1UL);

  /// Starts the timer with all channels at duty 0 and their outputs disconnected.
  static void initialize() {
    // Mode and clock first, then TOP and the compares: the outputs are still disconnected, so
    // nothing glitches, and simavr takes compare writes only once the mode is complete.
    reg8(kTccrA) = _BV(WGM11);
    reg8(kTccrB) = _BV(WGM13) | _BV(WGM12) | _BV(CS10);
    reg16(kIcr) = Top;
    reg16(kOcrA) = 0;
    reg16(kOcrA + 2) = 0;
    reg16(kOcrA + 4) = 0;
  }

  /// Connects channel `C` to its OCnX pin (non-inverting). The pin must be an output.
  template <PwmChannel C>
  static void connect() {
    reg8(kTccrA) |= comBit<C>();
  }
  /// Disconnects the channel: the pin returns to its PORT value (the board keeps it low).
  template <PwmChannel C>
  static void disconnect() {
    reg8(kTccrA) &= static_cast<uint8_t>(~comBit<C>());
  }

  /// Sets the duty of channel `C` in counts, clamped to 0..TOP. The 16-bit write goes through
  /// the timer's TEMP register, so it is not ISR-safe against another 16-bit timer access.
  template <PwmChannel C>
  static void setDuty(uint16_t counts) {
    reg16(kOcrA + 2 * static_cast<uint8_t>(C)) = counts > Top ? Top : counts;
  }
  template <PwmChannel C>
  static uint16_t duty() {
    return reg16(kOcrA + 2 * static_cast<uint8_t>(C));
  }

 private:
  static constexpr uint16_t kTccrA = Timer16Base<N>::kAddress;
  static constexpr uint16_t kTccrB = kTccrA + 1;
  static constexpr uint16_t kTcnt = kTccrA + 4;
  static constexpr uint16_t kIcr = kTccrA + 6;
  static constexpr uint16_t kOcrA = kTccrA + 8;

  // COMnX1 (non-inverting): bit 7 for A, 5 for B, 3 for C.
  template <PwmChannel C>
  static constexpr uint8_t comBit() {
    return static_cast<uint8_t>(0x80U >> (2U * static_cast<uint8_t>(C)));
  }
  static volatile uint8_t& reg8(uint16_t address) { return _SFR_MEM8(address); }
  static volatile uint16_t& reg16(uint16_t address) { return _SFR_MEM16(address); }
};

/// Timer N as a variable-frequency clock on channel A's pin (OCnA): fast PWM with TOP in ICRn
/// (WGM mode 14), prescaler 64, so f = 250 kHz / (TOP + 1): 100 Hz .. 125 kHz in steps fine
/// enough for the pump's 100..1200 Hz clock. The `Clock` concept of drivers/pump/micro_pump.hpp.
template <uint8_t N>
class FastPwmClock {
 public:
  static constexpr uint8_t kTimer = N;
  /// Sets TOP and the high time in timer counts (compare <= TOP). Double-buffered by the
  /// hardware at BOTTOM only for OCRnA, so a period change takes effect within one period.
  static void setPeriod(uint16_t top, uint16_t compare) {
    reg16(kIcr) = top;
    reg16(kOcrA) = compare > top ? top : compare;
  }
  /// Connects OCnA (non-inverting) and starts the timer. The pin must be an output.
  static void enable() {
    reg8(kTccrA) = static_cast<uint8_t>(_BV(COM1A1) | _BV(WGM11));
    reg8(kTccrB) = static_cast<uint8_t>(_BV(WGM13) | _BV(WGM12) | _BV(CS11) | _BV(CS10));
  }
  /// Stops the timer and disconnects the pin, which returns to its PORT level (low).
  static void disable() {
    reg8(kTccrB) = 0;
    reg8(kTccrA) = 0;
  }

 private:
  static constexpr uint16_t kTccrA = Timer16Base<N>::kAddress;
  static constexpr uint16_t kTccrB = kTccrA + 1;
  static constexpr uint16_t kIcr = kTccrA + 6;
  static constexpr uint16_t kOcrA = kTccrA + 8;
  static volatile uint8_t& reg8(uint16_t address) { return _SFR_MEM8(address); }
  static volatile uint16_t& reg16(uint16_t address) { return _SFR_MEM16(address); }
};

/// One PWM channel of a timer as a type, for device drivers (the `Pwm` concept of dc_motor.hpp).
template <typename Timer, PwmChannel C>
struct TimerPwmChannel {
  static constexpr uint16_t kTop = Timer::kTop;
  static void connect() { Timer::template connect<C>(); }
  static void setDuty(uint16_t counts) { Timer::template setDuty<C>(counts); }
  static uint16_t duty() { return Timer::template duty<C>(); }
};

}  // namespace avr
