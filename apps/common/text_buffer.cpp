// apps/common/text_buffer.cpp — bounded text formatting (see text_buffer.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/common/text_buffer.hpp"

#include "kernel/progmem.hpp"

namespace common {
namespace {

const uint32_t kPowersOfTen[] PN_PROGMEM = {
    1000000000UL, 100000000UL, 10000000UL, 1000000UL, 100000UL, 10000UL, 1000UL, 100UL, 10UL, 1UL};

// The digit of `power` (1000, 100 or 10) in `value`, which is left with the rest; a leading zero
// is left out.
__attribute__((always_inline)) inline void appendDigitOf(uint16_t& value, uint16_t power,
                                                         char* digits, uint8_t& count) {
  char digit = '0';
  while (value >= power) {
    value = static_cast<uint16_t>(value - power);
    ++digit;
  }
  if (digit != '0' || count != 0) {
    digits[count++] = digit;
  }
}

}  // namespace

TextBuffer::TextBuffer(char* storage, uint8_t capacity) : storage_(storage), capacity_(capacity) {
  storage_[0] = '\0';
}

void TextBuffer::clear() {
  length_ = 0;
  hasOverflowed_ = false;
  storage_[0] = '\0';
}

TextBuffer& TextBuffer::append(char c) {
  if (length_ + 1 < capacity_) {
    storage_[length_++] = c;
    storage_[length_] = '\0';
  } else {
    hasOverflowed_ = true;
  }
  return *this;
}

// One tight loop and one terminator: this runs for every character of every console line.
TextBuffer& TextBuffer::append(const char* text) {
  uint8_t length = length_;
  const uint8_t last = static_cast<uint8_t>(capacity_ - 1);
  while (*text != '\0' && length < last) {
    storage_[length++] = *text++;
  }
  if (*text != '\0') {
    hasOverflowed_ = true;
  }
  length_ = length;
  storage_[length] = '\0';
  return *this;
}

// The same loop over flash (the status lines' keys are all here): one lpm per character.
TextBuffer& TextBuffer::append(kernel::FlashString text) {
  const char* cursor = text.address;
  uint8_t length = length_;
  const uint8_t last = static_cast<uint8_t>(capacity_ - 1);
  char c = kernel::progmemRead(cursor);
  while (c != '\0' && length < last) {
    storage_[length++] = c;
    c = kernel::progmemRead(++cursor);
  }
  if (c != '\0') {
    hasOverflowed_ = true;
  }
  length_ = length;
  storage_[length] = '\0';
  return *this;
}

// Repeated subtraction of powers of ten: a 32-bit division costs ~600 cycles per digit on the
// AVR. Below 10,000 (most fields of the status lines) in 16 bits: the 32-bit powers and compares
// made a number ~630 cycles.
TextBuffer& TextBuffer::appendUnsigned(uint32_t value) {
  char digits[11];
  uint8_t count = 0;
  if (value >= 10000U) {
    for (const uint32_t& entry : kPowersOfTen) {
      const uint32_t power = kernel::progmemRead(&entry);
      if (power < 10000U) {
        break;
      }
      char digit = '0';
      while (value >= power) {
        value -= power;
        ++digit;
      }
      if (digit != '0' || count != 0) {
        digits[count++] = digit;
      }
    }
  }
  uint16_t low = static_cast<uint16_t>(value);  // < 10,000 from here
  appendDigitOf(low, 1000U, digits, count);
  appendDigitOf(low, 100U, digits, count);
  appendDigitOf(low, 10U, digits, count);
  digits[count++] = static_cast<char>('0' + low);
  digits[count] = '\0';
  return append(digits);
}

TextBuffer& TextBuffer::appendSigned(int32_t value) {
  if (value < 0) {
    append('-');
    // Negate in unsigned arithmetic so INT32_MIN does not overflow.
    return appendUnsigned(0U - static_cast<uint32_t>(value));
  }
  return appendUnsigned(static_cast<uint32_t>(value));
}

TextBuffer& TextBuffer::appendDecimal(float value, uint8_t decimals) {
  if (decimals > 4) {
    decimals = 4;
  }
  static const float kScales[] PN_PROGMEM = {1.0f, 10.0f, 100.0f, 1000.0f, 10000.0f};
  const float scaled = value * kernel::progmemRead(&kScales[decimals]);
  // NaN fails both comparisons.
  if (!(scaled < 2.0e9f && scaled > -2.0e9f)) {
    return append(PN_FLASH_STRING("nan"));
  }
  const bool isNegative = scaled < 0.0f;
  const uint32_t units = static_cast<uint32_t>((isNegative ? -scaled : scaled) + 0.5f);
  // The digits of `units`, zero-padded to at least decimals + 1, with the point in front of the
  // last `decimals` of them: no division (each costs ~600 cycles on the AVR).
  char digits[11];
  TextBuffer digitText(digits, sizeof digits);
  digitText.appendUnsigned(units);
  const uint8_t count = digitText.length();
  const uint8_t total = count > decimals ? count : static_cast<uint8_t>(decimals + 1U);
  if (isNegative && units != 0) {
    append('-');
  }
  for (uint8_t position = 0; position < total; ++position) {
    if (position == total - decimals) {
      append('.');
    }
    const uint8_t padding = static_cast<uint8_t>(total - count);
    append(position < padding ? '0' : digits[position - padding]);
  }
  return *this;
}

TextBuffer& TextBuffer::appendField(const char* key, uint32_t value) {
  if (length_ != 0) {
    append(' ');
  }
  return append(key).append('=').appendUnsigned(value);
}

TextBuffer& TextBuffer::appendField(kernel::FlashString key, uint32_t value) {
  if (length_ != 0) {
    append(' ');
  }
  return append(key).append('=').appendUnsigned(value);
}

}  // namespace common
