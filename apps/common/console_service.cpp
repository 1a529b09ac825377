// apps/common/console_service.cpp — the console task (see console_service.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/common/console_service.hpp"

namespace common {

void ConsoleService::sendBanner(const char* app, const char* board, uint8_t resetFlags,
                                uint16_t lastAssertId,
                                void (*appendDevices)(void* context, TextBuffer&)) {
  formatBanner(console_.line(), app, board, resetFlags, lastAssertId);
  if (appendDevices != nullptr) {
    appendDevices(scheduler_.context(), console_.line());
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
  if (serviceInput()) {
    return;
  }
  if (console_.isIdle() && appOutput_ != nullptr &&
      appOutput_(scheduler_.context(), console_.line())) {
    console_.send();
    return;
  }
  if (console_.isIdle() && report_.hasMore()) {
    report_.formatNext(console_.line());
    console_.send();
  }
}

// Reads received bytes into the line reader even while a line is being sent, up to the end of
// one line, which is then held until the console is free for its reply (so input waits in the
// receive ring only while a reply is pending). Returns true if it queued a reply.
bool ConsoleService::serviceInput() {
  if (source_ == nullptr) {
    return false;
  }
  uint8_t byte;
  if (lossCounter_ != nullptr && lossCounter_() != lossesSeen_) {
    // The gap is after some byte that is waiting now (or a held line), or after all of them:
    // drop them all and the line that the bytes after the gap continue.
    lossesSeen_ = lossCounter_();
    for (uint8_t taken = 0; taken < kMaxBytesPerRun && source_(byte); ++taken) {
    }
    reader_.discardUntilLineEnd();
    held_ = LineReader::Result::Pending;
    isInputLost_ = true;
  }
  for (uint8_t taken = 0; !isInputLost_ && held_ == LineReader::Result::Pending &&
                          taken < kMaxBytesPerRun && source_(byte);
       ++taken) {
    held_ = reader_.push(byte);
  }
  if ((!isInputLost_ && held_ == LineReader::Result::Pending) || !console_.isIdle()) {
    return false;
  }
  TextBuffer& reply = console_.line();
  if (isInputLost_) {
    reply.append(
        PN_FLASH_STRING("error: console input lost (receive overflow), "
                        "dropped up to the next line end"));
  } else if (held_ == LineReader::Result::Overlong) {
    reply.append(PN_FLASH_STRING("error: line longer than ")).appendUnsigned(LineReader::kCapacity);
    reply.append(PN_FLASH_STRING(" characters, ignored"));
  } else if (held_ == LineReader::Result::BadCharacter) {
    reply.append(PN_FLASH_STRING("error: line with a control or non-ASCII byte, ignored"));
  } else if (handler_ == nullptr) {
    reply.append(PN_FLASH_STRING("error: this image takes no commands"));
  } else {
    handler_(scheduler_.context(), reader_.line(), reply);
  }
  isInputLost_ = false;
  held_ = LineReader::Result::Pending;
  console_.send();
  return true;
}

}  // namespace common
