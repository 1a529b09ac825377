// drivers/encoder/quadrature.hpp — quadrature encoder: 4x decoding in the ISR, signed counts,
// invalid-transition counter, and wheel speed from counts over time.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "kernel/critical_section.hpp"

namespace drivers {

/// 4x quadrature decoding: every edge of A or B is a count, the direction from which channel
/// leads. A transition that changes both channels at once (a missed edge, noise, or a speed
/// beyond what the ISR can follow) is counted as invalid and not guessed at.
class QuadratureDecoder {
 public:
  /// Feeds the channel levels after an edge. ISR context. Inline so that the ISR calls no
  /// function and saves only the registers it uses.
  __attribute__((always_inline)) void onEdge(bool channelA, bool channelB) {
    // Steps between positions on the Gray cycle 00 -> 10 -> 11 -> 01 (A leading B): 1 is a
    // forward edge, 3 a backward one, 2 a jump over a lost edge, 0 no change. The position is
    // kept, not the levels: one conversion per edge.
    const uint8_t next = cyclePosition(channelA, channelB);
    const uint8_t steps = static_cast<uint8_t>((next - position_) & 3U);
    position_ = next;
    if (steps == 1) {
      ++count_;
    } else if (steps == 3) {
      --count_;
    } else if (steps == 2 && invalid_ != UINT16_MAX) {
      ++invalid_;
    }
  }
  /// Sets the levels at start-up without counting.
  void reset(bool channelA, bool channelB);

  /// Signed count since reset (+ = A leads B). Call inside a critical section on the AVR, or
  /// use the QuadratureEncoder shell, which does.
  int32_t count() const { return count_; }
  uint16_t invalidTransitions() const { return invalid_; }

 private:
  /// Position 0..3 of the levels (A, B) on the forward cycle 00, 10, 11, 01: the Gray code
  /// (B, A) to binary, that is (B << 1) | (A xor B).
  __attribute__((always_inline)) static uint8_t cyclePosition(bool channelA, bool channelB) {
    return static_cast<uint8_t>((channelB ? 2U : 0U) | (channelA != channelB ? 1U : 0U));
  }

  int32_t count_ = 0;
  uint16_t invalid_ = 0;
  uint8_t position_ = 0;  // of the latest levels on the forward cycle
};

/// Wheel speeds of `kWheels` encoders sampled together, from two count samples each: counts per
/// wheel revolution (after 4x decoding and the gearbox) and the common sample spacing. The
/// interval is shared, so one update costs one float division for all the wheels (a division is
/// ~490 cycles on the AVR, a multiply ~130).
template <uint8_t kWheels>
class EncoderSpeeds {
 public:
  /// @param countsPerWheelRev counts per wheel revolution, > 0 (see the board)
  /// @param clockHz rate of the free-running 32-bit clock update() is given, e.g. the kernel's
  ///        cycle counter (kernel::port::kCyclesPerSecond)
  EncoderSpeeds(float countsPerWheelRev, float clockHz)
      : radPerCount_(6.2831853f / countsPerWheelRev), radTicksPerCountS_(radPerCount_ * clockHz) {}

  /// Takes the counts read at `now` (the clock's 32-bit count) and writes each wheel's speed in
  /// rad/s over the interval since the previous call (0 for the first call). The unsigned
  /// difference survives the clock wrapping, as long as calls are less than 2^32 ticks apart.
  void update(const int32_t counts[kWheels], uint32_t now, float speedsRadPerS[kWheels]) {
    float radPerCount = 0.0f;  // per count over this interval, rad/s
    if (hasSample_ && now != lastTicks_) {
      radPerCount = radTicksPerCountS_ / static_cast<float>(now - lastTicks_);
    }
    for (uint8_t i = 0; i < kWheels; ++i) {
      speedsRadPerS[i] = static_cast<float>(counts[i] - lastCount_[i]) * radPerCount;
      lastCount_[i] = counts[i];
    }
    lastTicks_ = now;
    hasSample_ = true;
  }

  /// Wheel `wheel`'s angle in rad of the latest count.
  float angleRad(uint8_t wheel) const {
    return static_cast<float>(lastCount_[wheel]) * radPerCount_;
  }

 private:
  float radPerCount_;
  float radTicksPerCountS_;  // radPerCount_ * clockHz
  int32_t lastCount_[kWheels] = {};
  uint32_t lastTicks_ = 0;
  bool hasSample_ = false;
};

/// One encoder on two pins. The board routes the edge interrupts of both pins to onEdgeIsr().
/// @tparam PinA, PinB pin types (drivers/bus/spi.hpp PinArchetype: static read())
template <typename PinA, typename PinB>
class QuadratureEncoder {
 public:
  /// Configures both pins as inputs with pull-ups and takes their levels.
  static void initialize() {
    PinA::setInputPullUp();
    PinB::setInputPullUp();
    decoder_.reset(PinA::read(), PinB::read());
  }
  /// Edge ISR body for either channel. ISR context only; always inlined into the vector, which
  /// then saves only the registers it uses.
  __attribute__((always_inline)) static void onEdgeIsr() {
    decoder_.onEdge(PinA::read(), PinB::read());
  }
  /// Count since start, read atomically. Task context.
  static int32_t count() {
    kernel::CriticalSection lock;
    return decoder_.count();
  }
  static uint16_t invalidTransitions() {
    kernel::CriticalSection lock;
    return decoder_.invalidTransitions();
  }

 private:
  static QuadratureDecoder decoder_;
};

template <typename PinA, typename PinB>
QuadratureDecoder QuadratureEncoder<PinA, PinB>::decoder_;

}  // namespace drivers
