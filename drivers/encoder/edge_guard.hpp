// drivers/encoder/edge_guard.hpp — interrupt-storm protection for an edge interrupt source: more
// edges in a cycle-counter window than the hardware can physically make masks the source,
// counts a trip, and the source is retried after a hold-off. Rule: docs/kernel.md, "Interrupt
// storms".
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

namespace drivers {

/// Counts the edges of one interrupt source per window of kernel::port::cycleWindow() (4.096
/// ms). The ISR calls admit() on every edge and masks its source when it returns false; task
/// code calls retry() periodically, which says when to unmask it again. Everything the ISR
/// touches is one byte, so task reads need no lock.
class EdgeRateGuard {
 public:
  /// @param maxEdgesPerWindow edges per 4.096-ms window above which the source is a storm
  /// @param holdOffWindows windows a tripped source stays masked before it is retried
  constexpr EdgeRateGuard(uint8_t maxEdgesPerWindow, uint8_t holdOffWindows)
      : maxEdges_(maxEdgesPerWindow), holdOff_(holdOffWindows) {}

  /// ISR: one edge in window `window`. False: the rate is beyond the physical limit, so the
  /// caller masks the source now (the guard is tripped and counts it).
  /// Always inlined: an ISR that calls a function saves every call-clobbered register.
  __attribute__((always_inline)) bool admit(uint8_t window) {
    if (window != window_) {
      window_ = window;
      edges_ = 0;
    }
    if (++edges_ <= maxEdges_) {
      return true;
    }
    isTripped_ = true;
    trippedAt_ = window;
    if (trips_ != UINT8_MAX) {
      ++trips_;
    }
    return false;
  }

  /// Task context: true once a tripped source has been masked for the hold-off; the guard is
  /// re-armed and the caller unmasks the source (clearing a stale flag first).
  bool retry(uint8_t window) {
    if (!isTripped_ || static_cast<uint8_t>(window - trippedAt_) < holdOff_) {
      return false;
    }
    window_ = window;
    edges_ = 0;
    isTripped_ = false;
    return true;
  }

  bool isTripped() const { return isTripped_; }
  /// Storms seen since start (saturates at 255).
  uint8_t trips() const { return trips_; }

 private:
  uint8_t maxEdges_;
  uint8_t holdOff_;
  volatile uint8_t window_ = 0;
  volatile uint8_t edges_ = 0;
  volatile uint8_t trippedAt_ = 0;
  volatile uint8_t trips_ = 0;
  volatile bool isTripped_ = false;
};

}  // namespace drivers
