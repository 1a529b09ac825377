// drivers/avr/twi.hpp — ATmega2560 TWI (I2C) master: interrupt-driven transactions with a
// task-side timeout that resets the peripheral, a model of drivers::TwiMasterArchetype.
// SPDX-License-Identifier: Apache-2.0
//
// The status-code handling is the plain avr::TwiEngine (drivers/avr/twi_engine.hpp, tested on
// the host); this shell owns the registers. Use PN_AVR_TWI_ISR(TwiType) once in the board's .cpp
// to route TWI_vect. Pins: SCL = PD0 (D21), SDA = PD1 (D20), so INT0/INT1 are not available.
#pragma once

#include <avr/interrupt.h>
#include <avr/io.h>
#include <stdint.h>
#include <util/delay.h>

#include "drivers/avr/gpio.hpp"
#include "drivers/avr/twi_engine.hpp"
#include "drivers/bus/twi.hpp"
#include "kernel/critical_section.hpp"
#include "kernel/port.hpp"

namespace avr {

static_assert(twcr::kTwint == _BV(TWINT) && twcr::kTwea == _BV(TWEA) &&
                  twcr::kTwsta == _BV(TWSTA) && twcr::kTwsto == _BV(TWSTO) &&
                  twcr::kTwwc == _BV(TWWC) && twcr::kTwen == _BV(TWEN) && twcr::kTwie == _BV(TWIE),
              "TWCR bit masks of twi_engine.hpp differ from avr/io.h");

/// Default completion hook: nothing. A board passes a type whose static onTwiFinished() signals
/// the task that owns the bus (scheduler.signal(i)), so it runs as soon as a transaction ends.
struct NoTwiNotify {
  static void onTwiFinished() {}
};

/// The TWI peripheral as the only master on its bus.
/// @tparam SclHz  SCL frequency, at most 400 kHz; TWBR = (F_CPU / SclHz - 16) / 2 with TWPS = 0
///                (hardware.md 3.3): 72 for 100 kHz, 12 for 400 kHz at 16 MHz, both exact.
/// @tparam Notify type with `static void onTwiFinished()`, called in the TWI interrupt when a
///                transaction ends (Done or an error; not on Timeout, which poll() detects).
/// External pull-ups are assumed (the sensor breakout's, to its 3.3 V supply): the AVR's
/// internal 20-50 kOhm ones are too weak for 400 kHz and would pull the bus to 5 V.
template <uint32_t SclHz, typename Notify = NoTwiNotify>
class TwiMaster {
  static_assert(SclHz <= 400000UL, "the ATmega2560 TWI and the MPU-6050 stop at 400 kHz");
  static_assert(F_CPU / SclHz > 16UL && (F_CPU / SclHz - 16UL) / 2UL <= 255UL,
                "SCL out of TWBR range with TWPS = 0");

 public:
  using Scl = Pin<PortD, 0>;
  using Sda = Pin<PortD, 1>;

  /// SCL frequency in Hz as requested.
  static constexpr uint32_t kClockHz = SclHz;
  /// Bit-rate register value (TWPS = 0).
  static constexpr uint8_t kTwbr = static_cast<uint8_t>((F_CPU / SclHz - 16UL) / 2UL);
  /// SCL frequency the hardware makes of kTwbr: F_CPU / (16 + 2 TWBR).
  static constexpr uint32_t kActualClockHz = F_CPU / (16UL + 2UL * kTwbr);

  /// Peripheral off (ending any transaction), pull-ups off, TWPS = 0, TWBR = kTwbr, TWEN on,
  /// interrupt off until a transaction starts. Idempotent; task context.
  static void initialize() {
    TWCR = 0;
    engine_.clear();
    releaseLines();
    TWSR = 0;  // TWPS1:0 = 0: prescaler 1
    TWBR = kTwbr;
    TWCR = _BV(TWEN);
  }

  /// Starts a transaction (drivers::TwiMasterArchetype::start). Never blocks, except that a
  /// STOP the hardware is still sending (one bit time, TWSTO set) is waited for, at most about
  /// 50 us, after which the peripheral is reset. Not ISR-safe.
  static bool start(uint8_t address, const uint8_t* tx, uint8_t txLength, uint8_t* rx,
                    uint8_t rxLength) {
    if (engine_.status() == drivers::TwiStatus::Busy) {
      return false;
    }
    if (!waitForStop()) {
      TWCR = 0;
      resetPeripheral();
    }
    const uint8_t control = engine_.begin(address, tx, txLength, rx, rxLength);
    if (control == 0U) {
      return false;
    }
    startCycles_ = kernel::port::cycles();
    timeoutCycles_ = drivers::twiTimeoutCycles(txLength, rxLength, SclHz);
    TWCR = control;
    return true;
  }

  /// Supervises the running transaction (drivers::TwiMasterArchetype::poll): past its timeout
  /// the peripheral is switched off, SDA freed if a slave holds it low (up to nine SCL pulses
  /// and a STOP, about 100 us, blocking) and switched on again. Not ISR-safe.
  static drivers::TwiStatus poll() {
    bool hasTimedOut = false;
    {
      kernel::CriticalSection lock;
      if (engine_.status() == drivers::TwiStatus::Busy &&
          kernel::port::cycles() - startCycles_ > timeoutCycles_) {
        TWCR = 0;  // TWEN and TWIE off: this transaction gets no more interrupts
        engine_.abort(drivers::TwiStatus::Timeout);
        hasTimedOut = true;
      }
    }
    if (hasTimedOut) {
      resetPeripheral();
    }
    return status();
  }

  /// State of the current or last transaction. ISR-safe. Bytes the interrupt stored into the
  /// receive buffer are visible to code after this call (compiler barrier).
  static drivers::TwiStatus status() {
    const drivers::TwiStatus current = engine_.status();
    __atomic_signal_fence(__ATOMIC_SEQ_CST);
    return current;
  }

  /// Copy of the error counters. Not ISR-safe (takes a critical section of about 30 cycles).
  static drivers::TwiErrors errors() {
    kernel::CriticalSection lock;
    return engine_.errors();
  }

  /// Interrupts with no transaction in flight (saturating); should stay 0.
  static uint16_t spuriousInterrupts() {
    kernel::CriticalSection lock;
    return engine_.spuriousInterrupts();
  }

  /// TWI_vect body: one status code in, TWDR/TWCR out. About 60-100 cycles.
  /// Always inlined into TWI_vect: a call would make the vector save every call-clobbered register.
  __attribute__((always_inline)) static void onInterruptIsr() {
    const TwiStep next = engine_.onStatus(TWSR, TWDR);
    if (next.writesData) {
      TWDR = next.data;
    }
    TWCR = next.control;
    if (next.isFinished) {
      Notify::onTwiFinished();
    }
  }

 private:
  // TWSTO polls before giving up; each takes at least 4 cycles, so at least 50 us at 16 MHz.
  static constexpr uint16_t kStopPolls = 200;

  static bool waitForStop() {
    for (uint16_t poll = 0; poll < kStopPolls; ++poll) {
      if ((TWCR & _BV(TWSTO)) == 0) {
        return true;
      }
    }
    return false;
  }

  // Half an SCL period of the bus-clear pulses: 5 us, i.e. 100 kHz, slow enough for any device.
  static void waitHalfPeriod() { _delay_us(5); }

  static void releaseLines() {
    // Input, pull-up off: with PORT low, toggling DDR drives the line open-drain style.
    Scl::reset();
    Sda::reset();
    Scl::setInput();
    Sda::setInput();
  }

  // Called with TWEN off (the pins are plain GPIO then). I2C-bus specification UM10204 3.1.16
  // "Bus clear": a slave that lost track mid-byte holds SDA low until it has clocked out its
  // byte; up to nine SCL pulses let it finish, then a STOP puts every device back to idle.
  static void resetPeripheral() {
    releaseLines();
    bool didClearBus = false;
    for (uint8_t pulse = 0; pulse < 9U && !Sda::read(); ++pulse) {
      didClearBus = true;
      Scl::setOutput();  // low
      waitHalfPeriod();
      Scl::setInput();  // released: pulled high
      waitHalfPeriod();
    }
    if (didClearBus) {
      Sda::setOutput();  // SDA low while SCL is high ...
      waitHalfPeriod();
      Sda::setInput();  // ... then rising: STOP
      waitHalfPeriod();
    }
    {
      kernel::CriticalSection lock;
      engine_.countReset(didClearBus);
    }
    TWCR = _BV(TWEN);
  }

  static TwiEngine engine_;
  static uint32_t startCycles_;
  static uint32_t timeoutCycles_;
};

template <uint32_t S, typename N>
TwiEngine TwiMaster<S, N>::engine_;
template <uint32_t S, typename N>
uint32_t TwiMaster<S, N>::startCycles_ = 0;
template <uint32_t S, typename N>
uint32_t TwiMaster<S, N>::timeoutCycles_ = 0;

}  // namespace avr

/// Routes TWI_vect to the TwiMaster type `TwiType` (a board alias of avr::TwiMaster<...>).
#define PN_AVR_TWI_ISR(TwiType) \
  ISR(TWI_vect) { TwiType::onInterruptIsr(); }
