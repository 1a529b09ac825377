// tests/fuzz/fuzz_input.hpp — a cursor over a fuzzer's input bytes, and the invariant check that
// stops a fuzz run (libFuzzer reports the abort as a crash and saves the input).
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace fuzz {

/// Takes bytes from the front of the input; past the end every read gives 0.
class Input {
 public:
  Input(const uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool empty() const { return offset_ >= size_; }
  std::size_t left() const { return empty() ? 0 : size_ - offset_; }
  uint8_t byte() { return empty() ? 0 : data_[offset_++]; }
  uint32_t u32() {
    uint32_t value = 0;
    for (int i = 0; i < 4; ++i) {
      value |= static_cast<uint32_t>(byte()) << (8 * i);
    }
    return value;
  }
  /// Up to `count` bytes (fewer at the end) into `out`; returns how many.
  std::size_t take(uint8_t* out, std::size_t count) {
    std::size_t n = 0;
    while (n < count && !empty()) {
      out[n++] = byte();
    }
    return n;
  }

 private:
  const uint8_t* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
};

}  // namespace fuzz

/// An invariant of the code under test: abort (a fuzzer crash, the input is saved) if false.
#define FUZZ_CHECK(condition)                                                                \
  do {                                                                                       \
    if (!(condition)) {                                                                      \
      std::fprintf(stderr, "%s:%d: invariant failed: %s\n", __FILE__, __LINE__, #condition); \
      std::abort();                                                                          \
    }                                                                                        \
  } while (false)
