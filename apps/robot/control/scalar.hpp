// apps/robot/control/scalar.hpp — the controller's number types: Real for the observer and the
// multiplies (float; double in the host's double-precision reference build), Duty for the sums,
// limits and integrators of the LQR and the wheel PIDs (Q5.26 fixed point; double in the
// reference). docs/control.md, "AVR cost".
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

namespace robot {

#if defined(PIPENAV_CONTROL_DOUBLE_REFERENCE)

// The reference build (tests/target/host): the same sources in double, no fixed point.
using Real = double;
using Duty = double;
using Fraction = double;

inline Duty toDuty(Real x) { return x; }
inline Real dutyToReal(Duty d) { return d; }
inline float dutyToFloat(Duty d) { return static_cast<float>(d); }
inline Duty halfDuty(Duty d) { return 0.5 * d; }
inline Fraction toFraction(uint32_t q32) { return static_cast<double>(q32) / 4294967296.0; }

/// A per-step increment: the reference holds it whole.
struct DutyStep {
  Duty whole = 0.0;
  uint16_t fraction = 0;
};
inline DutyStep toDutyStep(Real x) {
  DutyStep step;
  step.whole = x;
  return step;
}
/// The next increment of `step`: always its whole value here.
inline Duty nextIncrement(const DutyStep& step, uint16_t& /*carry*/) { return step.whole; }
inline Duty scaledDuty(Duty d, Fraction f) { return d * f; }

#else

using Real = float;

/// A duty (or a term of one) in Q5.26: 1.0 is 2^26, the resolution 1.5e-8 (finer than a
/// float's ulp above 0.25), the range +-32. Additions and compares are integer operations
/// (a few cycles on the AVR against ~120 for a float add or compare call).
using Duty = int32_t;
/// A weight 0..1 in Q0.16 (0..65535): the hand-over blend.
using Fraction = uint16_t;

constexpr uint8_t kDutyFractionBits = 26;
/// Conversions saturate at +-kDutyConvertLimit: sums of a few terms stay far inside the range.
constexpr Duty kDutyConvertLimit = static_cast<Duty>(8L << kDutyFractionBits);

/// x as Duty, rounded to nearest (ties away from zero), saturated at +-8; NaN gives +-8 by its
/// sign. Integer operations on the IEEE bits only, so the AVR and the host agree bit for bit.
inline Duty toDuty(float x) {
  union {
    float value;
    uint32_t bits;
  } v;
  v.value = x;
  // The biased exponent from the top two bytes (byte moves; a shift by 23 is a loop on the AVR).
  const uint8_t top = static_cast<uint8_t>(v.bits >> 24);
  const uint8_t next = static_cast<uint8_t>(v.bits >> 16);
  const uint8_t exponent = static_cast<uint8_t>(static_cast<uint8_t>(top << 1) | (next >> 7));
  // |x| = m 2^(exponent - 150) with the 24-bit m; in Q26 that is m 2^(exponent - 124).
  Duty magnitude;
  if (exponent >= 130) {
    magnitude = kDutyConvertLimit;  // |x| >= 8, inf, NaN
  } else if (exponent < 99) {
    magnitude = 0;  // |x| < 2^-28: below half the resolution
  } else {
    uint32_t m = (v.bits & 0x007FFFFFUL) | 0x00800000UL;
    if (exponent >= 124) {
      m <<= static_cast<uint8_t>(exponent - 124);
    } else {
      // One bit more than needed, then round. Whole bytes first: the AVR shifts a 32-bit
      // value one bit per loop pass, but moves bytes for shifts by 8 and 16.
      uint8_t shift = static_cast<uint8_t>(123 - exponent);
      if (shift >= 16) {
        m >>= 16;
        shift = static_cast<uint8_t>(shift - 16);
      }
      if (shift >= 8) {
        m >>= 8;
        shift = static_cast<uint8_t>(shift - 8);
      }
      m >>= shift;
      m = (m + 1U) >> 1;
    }
    magnitude = static_cast<Duty>(m);
  }
  return (v.bits & 0x80000000UL) != 0 ? -magnitude : magnitude;
}

/// d as float: the int-to-float conversion (rounds to nearest) and the exponent less 26 (exact).
inline float dutyToFloat(Duty d) {
  union {
    float value;
    uint32_t bits;
  } v;
  v.value = static_cast<float>(d);
  if (d != 0) {
    v.bits -= static_cast<uint32_t>(kDutyFractionBits) << 23;
  }
  return v.value;
}
inline Real dutyToReal(Duty d) { return dutyToFloat(d); }

/// d / 2, rounded toward -inf (an arithmetic shift).
inline Duty halfDuty(Duty d) { return d >> 1; }

/// A weight q32 2^-32 (0..1) as a Fraction, rounded to 1/65536 (the top half of the word).
inline Fraction toFraction(uint32_t q32) {
  return q32 >= 0xFFFF8000UL ? static_cast<Fraction>(0xFFFFU)
                             : static_cast<Fraction>((q32 + 0x8000UL) >> 16);
}

/// A per-step increment in Duty with its remainder below the resolution in 1/65536 of it, so
/// that a sum of many increments stays exact to 2^-42 (the speed ramp: 0.001 m/s is not a whole
/// number of 2^-26).
struct DutyStep {
  Duty whole = 0;
  uint16_t fraction = 0;
};
/// x >= 0 as a DutyStep (float arithmetic: for set-up, not the 200 Hz path).
inline DutyStep toDutyStep(float x) {
  DutyStep step;
  const float scaled = x * 67108864.0f;  // exact: x 2^26
  step.whole = static_cast<Duty>(scaled);
  step.fraction =
      static_cast<uint16_t>((scaled - static_cast<float>(step.whole)) * 65536.0f + 0.5f);
  return step;
}
/// The next increment of `step`: its whole part, one more when the remainders carry over.
inline Duty nextIncrement(const DutyStep& step, uint16_t& carry) {
  const uint16_t before = carry;
  carry = static_cast<uint16_t>(carry + step.fraction);
  return carry < before ? step.whole + 1 : step.whole;
}

/// d f, the magnitude rounded down: two unsigned 16 x 16-bit multiplies (the AVR's MUL), no
/// 64-bit arithmetic.
inline Duty scaledDuty(Duty d, Fraction f) {
  const uint32_t magnitude = static_cast<uint32_t>(d < 0 ? -d : d);
  uint16_t high = static_cast<uint16_t>(magnitude >> 16);
  uint16_t low = static_cast<uint16_t>(magnitude);
#if defined(__AVR__)
  // Opaque 16-bit values to the optimiser: avr-gcc 5.4 otherwise folds the casts away and calls
  // the 32 x 32-bit __mulsi3 instead of the 16 x 16-bit one.
  asm("" : "+r"(high), "+r"(low));
#endif
  const uint32_t product = static_cast<uint32_t>(high) * static_cast<uint32_t>(f) +
                           ((static_cast<uint32_t>(low) * static_cast<uint32_t>(f)) >> 16);
  return d < 0 ? -static_cast<Duty>(product) : static_cast<Duty>(product);
}

#endif

/// lo <= d <= hi (lo <= hi).
inline Duty clampDuty(Duty d, Duty lo, Duty hi) { return d < lo ? lo : (d > hi ? hi : d); }

}  // namespace robot
