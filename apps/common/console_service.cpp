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
  if (console_.isIdle() && report_.hasMore()) {
    report_.formatNext(console_.line());
    console_.send();
  }
}

}  // namespace common
