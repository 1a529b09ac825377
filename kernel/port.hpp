// kernel/port.hpp — the link seam between the portable kernel and one MCU (or the host).
// SPDX-License-Identifier: Apache-2.0
//
// One header, two implementations: kernel/port/avr (ATmega2560) and kernel/port/host (Linux,
// virtual clock). Exactly one is linked into an image. The interrupt-lock functions are inline
// because they sit on every critical path.
#pragma once

#include <stdint.h>

namespace kernel {
namespace port {

/// CPU cycles per second of the clock that cycles() counts.
constexpr uint32_t kCyclesPerSecond = 16000000UL;
/// Length of one kernel tick.
constexpr uint32_t kTickUs = 1000UL;
constexpr uint32_t kCyclesPerTick = kCyclesPerSecond / 1000000UL * kTickUs;

using TickHandler = void (*)();

/// Starts the periodic 1 ms tick; `handler` runs in interrupt context on every tick.
void startTick(TickHandler handler);

/// Free-running cycle counter (62.5 ns per count at 16 MHz), running from reset (before the
/// tick starts), wraps after 2^32 cycles (268 s).
/// Differences of two readings are exact while they are shorter than that. ISR-safe.
/// Inline on the AVR (kernel/port/avr/interrupts.hpp): the dispatcher reads it four times a
/// pass, and a call would cost as much as the read.
#if defined(__AVR__)
inline uint32_t cycles();
/// The low 16 bits of cycles(), for intervals known to be shorter than 65536 cycles (4.096 ms):
/// a third of the cost (no overflow check). ISR-safe.
inline uint16_t cycles16();
#else
uint32_t cycles();
inline uint16_t cycles16() { return static_cast<uint16_t>(cycles()); }
#endif

/// Cycle-counter windows of 65536 cycles (4.096 ms at 16 MHz) since reset, modulo 256: bits
/// 16..23 of cycles(), read in one byte without a lock, so cheap enough for every edge of an
/// interrupt source that limits its own rate (drivers/encoder/edge_guard.hpp). It advances in
/// the cycle counter's overflow interrupt on the AVR: an ISR that runs back to back with
/// higher priority can hold it still, which only makes a rate limit trip sooner. ISR-safe.
#if defined(__AVR__)
namespace detail {
extern volatile uint16_t cycleCounterHigh;  // bits 16..31 of cycles(), Timer1's overflows
}  // namespace detail
inline uint8_t cycleWindow() { return static_cast<uint8_t>(detail::cycleCounterHigh); }
#else
uint8_t cycleWindow();
#endif

/// Disables interrupts and returns the previous state for restoreInterrupts(). ISR-safe.
uint8_t lockInterrupts();
/// Restores the interrupt state returned by lockInterrupts(). ISR-safe.
void restoreInterrupts(uint8_t state);

/// Called with interrupts disabled and no kernel work pending: enables interrupts and sleeps
/// atomically until the next interrupt (AVR: `sei` directly before `sleep`, so a wake-up cannot
/// be lost). Returns with interrupts enabled. On the host it advances the virtual clock.
void sleepUntilInterrupt();

/// Busy-waits `microseconds` (AVR: calibrated loops, interrupts keep running and are not
/// counted; host: advances the virtual clock, running the ticks that fall in it). For boot and
/// recovery sequences only: a task must never wait like this.
void delayUs(uint16_t microseconds);

/// False on the target; on the host true once the virtual clock driver wants run() to return.
#if defined(__AVR__)
inline bool stopRequested() { return false; }
#else
bool stopRequested();
#endif

/// Arms the watchdog with the given timeout in milliseconds (rounded down to what the hardware
/// offers; AVR: 15, 30, 60, 120, 250, 500, 1000, 2000, 4000, 8000).
void watchdogStart(uint16_t timeoutMs);
/// Restarts the watchdog period. ISR-safe.
void watchdogFeed();

/// Reset-cause flags as read at boot (AVR: MCUSR, saved before anything else runs).
uint8_t resetFlags();

/// Makes the MCU reset now (AVR: shortest watchdog timeout and wait). Does not return.
[[noreturn]] void resetNow();

}  // namespace port
}  // namespace kernel

#if defined(__AVR__)
#include "kernel/port/avr/interrupts.hpp"
#endif
