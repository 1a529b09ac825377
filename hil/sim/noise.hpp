// hil/sim/noise.hpp — seeded noise streams: std::mt19937_64 with an explicit seed, our own
// uniform and Gaussian transforms so a run repeats bit for bit on any standard library.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace hil::sim {

/// Independent stream numbers: each subsystem draws from its own stream, so adding reads of one
/// sensor never shifts the noise of another.
enum class NoiseStream : uint64_t {
  Imu = 1,
  Encoder = 2,
  Adc = 3,
  Rangefinder = 4,
  Radio = 5,
  Bias = 6,
  Fault = 7,
  ImuFault = 8,  ///< the imuNoisy fault's extra noise (a radio fault's draws stay the same)
};

/// One noise stream. Not thread-safe; no global state.
class NoiseSource {
 public:
  /// Seeds the engine from (seed, stream) through splitmix64, so nearby seeds give unrelated
  /// streams.
  NoiseSource(uint64_t seed, NoiseStream stream)
      : engine_(mix(seed ^ (static_cast<uint64_t>(stream) * 0x9E3779B97F4A7C15ULL))) {}

  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  /// Standard normal (Marsaglia polar method; the spare value is kept).
  double gaussian() {
    if (hasSpare_) {
      hasSpare_ = false;
      return spare_;
    }
    double u = 0.0;
    double v = 0.0;
    double s = 0.0;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * factor;
    hasSpare_ = true;
    return u * factor;
  }

  /// Normal with the given standard deviation.
  double gaussian(double sigma) { return sigma * gaussian(); }

 private:
  static uint64_t mix(uint64_t x) {
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
  }

  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

}  // namespace hil::sim
