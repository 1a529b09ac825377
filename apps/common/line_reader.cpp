// apps/common/line_reader.cpp — console line input and word parsing (see line_reader.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/common/line_reader.hpp"

namespace common {

LineReader::Result LineReader::push(uint8_t byte) {
  if (hasEnded_) {
    hasEnded_ = false;
    length_ = 0;
    isOverlong_ = false;
    hasBadCharacter_ = false;
    text_[0] = '\0';
  }
  if (isDiscarding_) {
    if (byte == '\r' || byte == '\n') {
      isDiscarding_ = false;
    }
    hasEnded_ = true;
    return Result::Pending;
  }
  if (byte == '\r' || byte == '\n') {
    if (length_ == 0 && !isOverlong_ && !hasBadCharacter_) {
      return Result::Pending;  // an empty line, or the "\n" of "\r\n"
    }
    hasEnded_ = true;
    if (hasBadCharacter_) {
      return Result::BadCharacter;
    }
    return isOverlong_ ? Result::Overlong : Result::Line;
  }
  if (byte < 0x20U || byte > 0x7EU) {
    hasBadCharacter_ = true;
    return Result::Pending;
  }
  if (length_ == kCapacity) {
    isOverlong_ = true;
    return Result::Pending;
  }
  text_[length_++] = static_cast<char>(byte);
  text_[length_] = '\0';
  return Result::Pending;
}

bool expectWords(uint8_t count, uint8_t wanted, kernel::FlashString usage, TextBuffer& reply) {
  if (count == wanted) {
    return true;
  }
  reply.append(PN_FLASH_STRING("error: usage: ")).append(usage);
  return false;
}

uint8_t splitWords(char* line, const char** words, uint8_t capacity) {
  uint8_t count = 0;
  char* cursor = line;
  for (;;) {
    while (*cursor == ' ') {
      ++cursor;
    }
    if (*cursor == '\0') {
      return count;
    }
    if (count == capacity) {
      return static_cast<uint8_t>(capacity + 1U);
    }
    words[count++] = cursor;
    while (*cursor != ' ' && *cursor != '\0') {
      ++cursor;
    }
    if (*cursor == ' ') {
      *cursor++ = '\0';
    }
  }
}

bool isSameText(const char* a, kernel::FlashString b) {
  const char* cursor = b.address;
  char expected = kernel::progmemRead(cursor);
  while (*a != '\0' && *a == expected) {
    ++a;
    expected = kernel::progmemRead(++cursor);
  }
  return *a == expected;
}

// Digits accumulate in an integer (7 digits fit a float's 24-bit mantissa exactly), the point
// sets the divisor: one float division, and "0.2" comes out as the nearest float to 0.2.
bool parseDecimal(const char* text, float& value) {
  const char* cursor = text;
  const bool isNegative = *cursor == '-';
  if (*cursor == '-' || *cursor == '+') {
    ++cursor;
  }
  uint32_t digits = 0;
  uint8_t digitCount = 0;
  uint32_t divisor = 1;
  bool hasPoint = false;
  for (; *cursor != '\0'; ++cursor) {
    if (*cursor == '.' && !hasPoint) {
      hasPoint = true;
      continue;
    }
    if (*cursor < '0' || *cursor > '9' || digitCount == 7) {
      return false;
    }
    digits = digits * 10U + static_cast<uint32_t>(*cursor - '0');
    ++digitCount;
    if (hasPoint) {
      divisor *= 10U;
    }
  }
  if (digitCount == 0) {
    return false;
  }
  const float magnitude = static_cast<float>(digits) / static_cast<float>(divisor);
  value = isNegative ? -magnitude : magnitude;
  return true;
}

}  // namespace common
