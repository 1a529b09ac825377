// kernel/progmem.hpp — constant tables in flash on the AVR (PROGMEM), plain const on the host.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#if defined(__AVR__)
#include <avr/pgmspace.h>
/// Puts a const table in flash instead of SRAM; read it only through the progmemRead helpers.
#define PN_PROGMEM PROGMEM
#else
#define PN_PROGMEM
#endif

namespace kernel {

/// A string literal kept in flash on the AVR (text in SRAM costs SRAM for the image's life).
/// Make one with PN_FLASH_STRING("..."), inside a function; read it with progmemRead(const char*).
struct FlashString {
  const char* address;
};

#if defined(__AVR__)
// Not PSTR(): avr-gcc 5.4 leaves the static of PSTR's statement expression undefined at link
// time in some C++ functions; a lambda's static is emitted like any other.
#define PN_FLASH_STRING(text)                      \
  (::kernel::FlashString{[]() -> const char* {     \
    static const char kFlashText[] PROGMEM = text; \
    return kFlashText;                             \
  }()})
#else
#define PN_FLASH_STRING(text) (::kernel::FlashString{text})
#endif

inline char progmemRead(const char* address) {
#if defined(__AVR__)
  return static_cast<char>(pgm_read_byte(address));
#else
  return *address;
#endif
}

inline uint8_t progmemRead(const uint8_t* address) {
#if defined(__AVR__)
  return pgm_read_byte(address);
#else
  return *address;
#endif
}

inline uint16_t progmemRead(const uint16_t* address) {
#if defined(__AVR__)
  return pgm_read_word(address);
#else
  return *address;
#endif
}

inline uint32_t progmemRead(const uint32_t* address) {
#if defined(__AVR__)
  return pgm_read_dword(address);
#else
  return *address;
#endif
}

inline float progmemRead(const float* address) {
#if defined(__AVR__)
  return pgm_read_float(address);
#else
  return *address;
#endif
}

/// Copies `size` bytes of a PN_PROGMEM object (a calibration record, say) into RAM.
inline void progmemCopy(void* destination, const void* source, uint16_t size) {
#if defined(__AVR__)
  memcpy_P(destination, source, size);
#else
  const uint8_t* from = static_cast<const uint8_t*>(source);
  uint8_t* to = static_cast<uint8_t*>(destination);
  for (uint16_t i = 0; i < size; ++i) {
    to[i] = from[i];
  }
#endif
}

/// A copy in RAM of a PN_PROGMEM object of a trivially copyable type (a tuning struct with
/// default member initializers, made constexpr into flash). The copy is not constructed first:
/// a defaulted T would be built from an initializer image the compiler keeps in SRAM, the very
/// cost the flash copy avoids.
template <typename T>
T progmemObject(const T& object) {
#if defined(__AVR__)
  union Storage {
    Storage() {}
    T value;
  } storage;
  memcpy_P(&storage.value, &object, sizeof(T));
  return storage.value;
#else
  return object;
#endif
}

}  // namespace kernel
