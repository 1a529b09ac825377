// apps/common/console.hpp — the console's output side: one line at a time, pushed into a
// non-blocking byte sink (UART0 ring on the target, stdout on the native board) by a task.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/common/text_buffer.hpp"

namespace common {

class Console {
 public:
  /// Accepts up to `length` bytes and returns how many it took; must not block.
  using Sink = uint8_t (*)(const char* data, uint8_t length);
  /// Longest line, without the line ending.
  /// The relay's longest uplink line is 208 (apps/relay/uplink.hpp), the robot's longest
  /// devices line 184.
  static constexpr uint8_t kLineCapacity = 224;

  explicit Console(Sink sink);

  /// The line being composed; valid while isIdle(). send() queues it.
  TextBuffer& line() { return line_; }
  /// Queues the composed line plus "\r\n". A line that overflowed its buffer ends in '~'.
  void send();
  /// Pushes as much of the queued line as the sink takes. Call from the console task.
  void pump();
  /// True when no line is queued: line() may be composed.
  bool isIdle() const { return !isSending_; }

 private:
  Sink sink_;
  char storage_[kLineCapacity + 3];  // + "\r\n" + NUL
  TextBuffer line_;
  uint8_t sent_ = 0;
  uint8_t total_ = 0;
  bool isSending_ = false;
};

}  // namespace common
