// apps/common/console_service.cpp — the console task (see console_service.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/common/console_service.hpp"

namespace common {

void ConsoleService::sendBanner(const char* app, const char* board, uint8_t resetFlags,
                                uint16_t lastAssertId, void (*appendDevices)(TextBuffer&)) {
  formatBanner(console_.line(), app, board, resetFlags, lastAssertId);
  if (appendDevices != nullptr) {
    appendDevices(console_.line());
  }
  console_.send();
}

void ConsoleService::run() {
  console_.pump();
  if (++runsSinceReport_ == kReportPeriodTicks / kPeriodTicks) {
    runsSinceReport_ = 0;
    report_.begin();
    return;  // the snapshot's divisions and the kernel line's stack scan in separate runs
  }
  if (console_.isIdle() && serviceInput()) {
    return;
  }
  if (console_.isIdle() && report_.hasMore()) {
    report_.formatNext(console_.line());
    console_.send();
  }
}

// Reads until a line ends (then replies to it) or nothing is waiting. Returns true if it
// queued a reply.
bool ConsoleService::serviceInput() {
  if (source_ == nullptr) {
    return false;
  }
  uint8_t byte;
  for (uint8_t taken = 0; taken < kMaxBytesPerRun && source_(byte); ++taken) {
    const LineReader::Result result = reader_.push(byte);
    if (result == LineReader::Result::Pending) {
      continue;
    }
    TextBuffer& reply = console_.line();
    if (result == LineReader::Result::Overlong) {
      reply.append("error: line longer than ").appendUnsigned(LineReader::kCapacity);
      reply.append(" characters, ignored");
    } else if (result == LineReader::Result::BadCharacter) {
      reply.append("error: line with a control or non-ASCII byte, ignored");
    } else if (handler_ == nullptr) {
      reply.append("error: this image takes no commands");
    } else {
      handler_(reader_.line(), reply);
    }
    console_.send();
    return true;
  }
  return false;
}

}  // namespace common
