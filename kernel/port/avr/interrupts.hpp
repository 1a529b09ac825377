// kernel/port/avr/interrupts.hpp — inline interrupt lock for the AVR port (SREG save/restore).
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <avr/interrupt.h>
#include <avr/io.h>

namespace kernel {
namespace port {

inline uint8_t lockInterrupts() {
  const uint8_t state = SREG;
  cli();  // cli() carries a memory clobber, so no access moves above it
  return state;
}

inline void restoreInterrupts(uint8_t state) {
  __asm__ __volatile__("" ::: "memory");
  SREG = state;
}

__attribute__((always_inline)) inline uint16_t cycles16() {
  const uint8_t state = lockInterrupts();  // TCNT1's two bytes go through the shared TEMP
  const uint16_t low = TCNT1;
  restoreInterrupts(state);
  return low;
}

__attribute__((always_inline)) inline uint32_t cycles() {
  const uint8_t state = lockInterrupts();
  const uint16_t low = TCNT1;
  uint16_t high = detail::cycleCounterHigh;
  // An overflow that happened after cli() but before the TCNT1 read is still pending.
  if ((TIFR1 & _BV(TOV1)) != 0 && low < 0x8000U) {
    ++high;
  }
  restoreInterrupts(state);
  return (static_cast<uint32_t>(high) << 16) | low;
}

}  // namespace port
}  // namespace kernel
