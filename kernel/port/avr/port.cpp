// kernel/port/avr/port.cpp — ATmega2560 port: Timer0 tick, Timer1 cycle counter, idle sleep,
// watchdog and reset cause.
// SPDX-License-Identifier: Apache-2.0
#include "kernel/port.hpp"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <avr/wdt.h>
#include <util/delay.h>

#include "kernel/port/avr/boot.hpp"
#include "kernel/progmem.hpp"

uint8_t pnSavedResetFlags __attribute__((section(".noinit")));

namespace kernel {
namespace port {
namespace {

// Timer0 in CTC mode, clk/64, OCR0A = 249: 16 MHz / 64 / 250 = 1000 Hz exactly.
constexpr uint8_t kTickPrescalerBits = _BV(CS01) | _BV(CS00);
constexpr uint8_t kTickCompare = static_cast<uint8_t>(F_CPU / 64UL / 1000UL - 1UL);
static_assert(F_CPU / 64UL % 1000UL == 0, "the tick must divide the CPU clock exactly");
static_assert(kCyclesPerSecond == F_CPU, "the cycle counter runs at clk/1 (the board's f_cpu_hz)");

TickHandler tickHandler = nullptr;

}  // namespace

namespace detail {
volatile uint16_t cycleCounterHigh = 0;
}  // namespace detail
using detail::cycleCounterHigh;

void startTick(TickHandler handler) {
  tickHandler = handler;  // Timer1, the cycle counter, runs since boot (boot.S)

  TCCR0A = _BV(WGM01);
  TCNT0 = 0;
  TCCR0B = kTickPrescalerBits;
  OCR0A = kTickCompare;  // after the mode is complete; TCNT0 is still 0 (it counts at clk/64)
  TIFR0 = _BV(OCF0A);
  TIMSK0 |= _BV(OCIE0A);

  set_sleep_mode(SLEEP_MODE_IDLE);  // idle keeps the timers, USARTs, SPI and TWI running
  sei();
}

void sleepUntilInterrupt() {
  sleep_enable();
  // sei takes effect after the next instruction, so no interrupt slips in between.
  __asm__ __volatile__("sei\n\tsleep" ::: "memory");
  sleep_disable();
}

void delayUs(uint16_t microseconds) {
  while (microseconds >= 10) {
    _delay_us(10);
    microseconds = static_cast<uint16_t>(microseconds - 10);
  }
  while (microseconds-- != 0) {
    _delay_us(1);
  }
}

void watchdogStart(uint16_t timeoutMs) {
  // WDTO_ codes 0..9 select 15 ms * 2^code (nominal; 8 s for code 9).
  static const uint16_t kTimeoutsMs[] PN_PROGMEM = {15, 30, 60, 120, 250, 500, 1000, 2000, 4000};
  uint8_t code = 0;
  while (code < sizeof kTimeoutsMs / sizeof kTimeoutsMs[0] &&
         timeoutMs >= kernel::progmemRead(&kTimeoutsMs[code]) * 2U) {
    ++code;
  }
  wdt_enable(code);
}

void watchdogFeed() { wdt_reset(); }

uint8_t resetFlags() { return pnSavedResetFlags; }

void resetNow() {
  cli();
  wdt_enable(WDTO_15MS);
  wdt_reset();  // restart the count so the short timeout applies from now, not after the old one
  for (;;) {
  }
}

}  // namespace port
}  // namespace kernel

ISR(TIMER0_COMPA_vect) { kernel::port::tickHandler(); }

ISR(TIMER1_OVF_vect) {
  kernel::port::detail::cycleCounterHigh =
      static_cast<uint16_t>(kernel::port::detail::cycleCounterHigh + 1);
}
