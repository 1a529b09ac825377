// apps/common/line_reader.hpp — the console's input side: bytes in, one complete command line
// out, with overlong and garbled lines rejected whole rather than cut.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/common/text_buffer.hpp"
#include "kernel/progmem.hpp"

namespace common {

class LineReader {
 public:
  /// Longest accepted line, without the line ending.
  static constexpr uint8_t kCapacity = 48;

  enum class Result : uint8_t {
    Pending,       ///< no line ended with this byte
    Line,          ///< line() holds a complete line (printable ASCII, never empty)
    Overlong,      ///< a line longer than kCapacity ended: it was discarded whole
    BadCharacter,  ///< a line with a control or non-ASCII byte ended: discarded whole
  };

  /// Takes one received byte. "\r", "\n" and "\r\n" end a line; empty lines are ignored. After a
  /// Line result the text stays valid until the next push().
  Result push(uint8_t byte);

  /// Drops the line in progress and every byte up to the next line ending, silently: for input
  /// known to have a gap (bytes lost), whose next line ending may close a spliced line.
  void discardUntilLineEnd() {
    hasEnded_ = true;
    isDiscarding_ = true;
  }

  /// The completed line; the command handler may split it in place.
  char* line() { return text_; }

 private:
  char text_[kCapacity + 1] = {};
  uint8_t length_ = 0;
  bool isOverlong_ = false;
  bool hasBadCharacter_ = false;
  bool hasEnded_ = false;  // the previous byte completed a result: start afresh
  bool isDiscarding_ = false;
};

/// Splits `line` in place at runs of spaces into at most `capacity` words. Returns the number of
/// words, or capacity + 1 if there are more (the first `capacity` are then set).
uint8_t splitWords(char* line, const char** words, uint8_t capacity);

/// True when a command line has `wanted` words; otherwise `reply` becomes "error: usage: "
/// and `usage`, the commands' common answer to a wrong number of words.
bool expectWords(uint8_t count, uint8_t wanted, kernel::FlashString usage, TextBuffer& reply);

/// True if `a` is the same text as the word `b` (kept in flash: PN_FLASH_STRING("map")).
bool isSameText(const char* a, kernel::FlashString b);

/// Parses a decimal number: optional sign, digits, optional '.' and digits (at least one digit,
/// at most 7 in all, no exponent). False, leaving `value` unchanged, on anything else.
bool parseDecimal(const char* text, float& value);

}  // namespace common
