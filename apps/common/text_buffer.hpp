// apps/common/text_buffer.hpp — bounded text formatting without printf: the console's lines.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "kernel/progmem.hpp"

namespace common {

/// Appends text and numbers to a caller-owned char array, always NUL-terminated. Text that
/// does not fit is cut and remembered: hasOverflowed() tells, so a line is never silently short.
class TextBuffer {
 public:
  /// `capacity` includes the terminating NUL (>= 1).
  TextBuffer(char* storage, uint8_t capacity);

  TextBuffer& append(const char* text);
  /// Text kept in flash (PN_FLASH_STRING), for long constant messages.
  TextBuffer& append(kernel::FlashString text);
  TextBuffer& append(char c);
  TextBuffer& appendUnsigned(uint32_t value);
  TextBuffer& appendSigned(int32_t value);
  /// `value` with `decimals` (0..4) digits after the point, rounded half away from zero; values
  /// beyond +-2e9 / 10^decimals, and NaN, print as "nan" rather than a wrong number.
  TextBuffer& appendDecimal(float value, uint8_t decimals);
  /// `key=value` preceded by a space unless the buffer is empty.
  TextBuffer& appendField(const char* key, uint32_t value);
  /// The same with the key in flash: PN_FLASH_STRING("key").
  TextBuffer& appendField(kernel::FlashString key, uint32_t value);

  const char* text() const { return storage_; }
  uint8_t length() const { return length_; }
  bool hasOverflowed() const { return hasOverflowed_; }
  void clear();

 private:
  char* storage_;
  uint8_t capacity_;
  uint8_t length_ = 0;
  bool hasOverflowed_ = false;
};

}  // namespace common
