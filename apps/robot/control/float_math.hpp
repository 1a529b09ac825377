// apps/robot/control/float_math.hpp — the few float math functions the controller uses, typed
// float on both compilers (avr-libc maps fabsf/sqrtf/... to its double functions, which
// -Wdouble-promotion rejects; double is 32-bit there, so the casts below cost nothing).
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <math.h>
#include <stdint.h>

namespace robot {

#if !defined(PIPENAV_CONTROL_DOUBLE_REFERENCE)

/// |x| by clearing the sign bit (a NaN stays a NaN, so range tests on it still fail).
inline float absF(float x) {
  union {
    float value;
    uint32_t bits;
  } v;
  v.value = x;
  v.bits &= 0x7FFFFFFFUL;
  return v.value;
}

/// The IEEE-754 bits of x.
inline uint32_t bitsOf(float x) {
  union {
    float value;
    uint32_t bits;
  } v;
  v.value = x;
  return v.bits;
}

/// |x| < limit for a finite limit > 0, as one integer compare (a float compare is a library
/// call on the AVR). False for NaN and +-inf.
inline bool absBelow(float x, float limit) { return (bitsOf(x) & 0x7FFFFFFFUL) < bitsOf(limit); }

/// True for NaN and +-inf (exponent all ones).
inline bool nonFinite(float x) { return (bitsOf(x) & 0x7F800000UL) == 0x7F800000UL; }

/// An integer that orders like the float (+0 and -0 equal; NaN beyond +-inf by its sign).
inline int32_t orderKey(float x) {
  const uint32_t bits = bitsOf(x);
  const int32_t magnitude = static_cast<int32_t>(bits & 0x7FFFFFFFUL);
  return (bits & 0x80000000UL) != 0 ? -magnitude : magnitude;
}

/// -1, 0 or 1 by the sign of x (+0 and -0 give 0), from the sign bit and a zero test.
inline int8_t signOf(float x) {
  const uint32_t bits = bitsOf(x);
  if ((bits & 0x7FFFFFFFUL) == 0) {
    return 0;
  }
  return (bits & 0x80000000UL) != 0 ? -1 : 1;
}

/// a < b through orderKey (not for NaN).
inline bool lessF(float a, float b) { return orderKey(a) < orderKey(b); }

/// x clamped to [low, high] (low <= high) with integer compares; a NaN gives a limit.
inline float clampF(float x, float low, float high) {
  const int32_t key = orderKey(x);
  if (key < orderKey(low)) {
    return low;
  }
  return key > orderKey(high) ? high : x;
}

/// x clamped to [-limit, limit] (limit > 0, finite): one integer compare; a NaN gives a limit.
inline float clampAbsF(float x, float limit) {
  if (absBelow(x, limit)) {
    return x;
  }
  union {
    float value;
    uint32_t bits;
  } v;
  v.value = limit;
  v.bits |= bitsOf(x) & 0x80000000UL;
  return v.value;
}

/// x / 2 by decrementing the exponent (an integer subtraction instead of a float multiply);
/// exact for normal numbers with |x| >= 2^-125, 0 for anything smaller (the controller's
/// values are far from both ends of the range).
inline float halfOf(float x) {
  union {
    float value;
    uint32_t bits;
  } v;
  v.value = x;
  if ((v.bits & 0x7F800000UL) <= 0x00800000UL) {
    return 0.0f;
  }
  v.bits -= 0x00800000UL;
  return v.value;
}

#else
// The same functions in double for the host's double-precision reference build (Real = double,
// apps/robot/control/scalar.hpp), and only those: a float argument is promoted exactly.
inline double absF(double x) { return fabs(x); }
inline uint64_t bitsOf(double x) {
  union {
    double value;
    uint64_t bits;
  } v;
  v.value = x;
  return v.bits;
}
inline bool absBelow(double x, double limit) { return fabs(x) < limit; }
inline bool nonFinite(double x) { return !isfinite(x); }
inline int64_t orderKey(double x) {
  const uint64_t bits = bitsOf(x);
  const int64_t magnitude = static_cast<int64_t>(bits & 0x7FFFFFFFFFFFFFFFULL);
  return (bits & 0x8000000000000000ULL) != 0 ? -magnitude : magnitude;
}
inline bool lessF(double a, double b) { return a < b; }
inline int8_t signOf(double x) { return x > 0.0 ? 1 : (x < 0.0 ? -1 : 0); }
inline double clampF(double x, double low, double high) {
  return x < low ? low : (x > high ? high : x);
}
inline double clampAbsF(double x, double limit) { return fabs(x) < limit ? x : copysign(limit, x); }
inline double halfOf(double x) { return 0.5 * x; }
inline double sqrtF(double x) { return sqrt(x); }
inline double atan2F(double y, double x) { return atan2(y, x); }
inline double sinF(double x) { return sin(x); }
inline double cosF(double x) { return cos(x); }
#endif

#if !defined(PIPENAV_CONTROL_DOUBLE_REFERENCE) && defined(__AVR__)
inline float sqrtF(float x) { return static_cast<float>(sqrt(static_cast<double>(x))); }
inline float atan2F(float y, float x) {
  return static_cast<float>(atan2(static_cast<double>(y), static_cast<double>(x)));
}
inline float sinF(float x) { return static_cast<float>(sin(static_cast<double>(x))); }
inline float cosF(float x) { return static_cast<float>(cos(static_cast<double>(x))); }
#elif !defined(PIPENAV_CONTROL_DOUBLE_REFERENCE)
inline float sqrtF(float x) { return sqrtf(x); }
inline float atan2F(float y, float x) { return atan2f(y, x); }
inline float sinF(float x) { return sinf(x); }
inline float cosF(float x) { return cosf(x); }
#endif

}  // namespace robot
