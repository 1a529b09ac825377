// kernel/critical_section.hpp — scoped interrupt lock: SREG save, cli, restore on AVR.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "kernel/port.hpp"

namespace kernel {

/// Disables interrupts for its lifetime and restores the previous state (nesting is safe).
/// Use it to read or write multi-byte data shared with an ISR. Keep the scope short: every
/// cycle inside delays the tick and the radio interrupt. ISR-safe.
class CriticalSection {
 public:
  // Always inlined: -Os would otherwise make the constructor a call (and an ISR that calls a
  // function saves every call-clobbered register).
  __attribute__((always_inline)) CriticalSection() : saved_(port::lockInterrupts()) {}
  __attribute__((always_inline)) ~CriticalSection() { port::restoreInterrupts(saved_); }
  CriticalSection(const CriticalSection&) = delete;
  CriticalSection& operator=(const CriticalSection&) = delete;

 private:
  uint8_t saved_;
};

}  // namespace kernel
