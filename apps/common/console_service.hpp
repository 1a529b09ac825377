// apps/common/console_service.hpp — the console task every image runs: queues the boot banner,
// pushes console output, emits the kernel status report once a second and, where the board has
// console input, reads command lines and sends the app's one-line reply to each.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/common/console.hpp"
#include "apps/common/line_reader.hpp"
#include "apps/common/status_report.hpp"
#include "kernel/scheduler.hpp"

namespace common {

class ConsoleService {
 public:
  /// Period of the console task: at 115200 baud the 128-byte ring drains in ~11 ms, so 5 ms
  /// keeps it fed.
  static constexpr uint16_t kPeriodTicks = 5;
  static constexpr uint16_t kReportPeriodTicks = 1000;

  /// Takes one received byte if there is one; must not block.
  using Source = bool (*)(uint8_t& byte);
  /// Runs a command line (printable ASCII, not empty, at most LineReader::kCapacity characters;
  /// it may be modified) and writes the reply into `reply`: one line, "error: ..." if the
  /// command is not accepted. Task context; must not block.
  /// `context` is the scheduler's (the app object).
  using CommandHandler = void (*)(void* context, char* line, TextBuffer& reply);
  /// Composes the app's next line of its own (the relay's uplink) into `line` and returns true,
  /// or returns false when it has none. `context` is the scheduler's.
  using AppOutput = bool (*)(void* context, TextBuffer& line);
  /// Count of received bytes lost so far (receive ring full, hardware overrun); may wrap.
  using LossCounter = uint16_t (*)();
  /// Received bytes taken per run at most: 115200 baud bring 58 bytes in 5 ms.
  static constexpr uint8_t kMaxBytesPerRun = 64;

  /// The callbacks get the scheduler's context (kernel::SchedulerCore::context()).
  ConsoleService(Console::Sink sink, const kernel::SchedulerCore& scheduler,
                 StatusReport::AppLines appLines = {0, nullptr}, Source source = nullptr,
                 CommandHandler handler = nullptr, LossCounter lossCounter = nullptr)
      : console_(sink),
        scheduler_(scheduler),
        report_(scheduler, appLines),
        source_(source),
        handler_(handler),
        lossCounter_(lossCounter) {}

  /// Queues the boot banner; call once before the scheduler starts. `appendDevices`, if given,
  /// adds the app's device health to the line (" radio=ok imu=absent").
  void sendBanner(const char* app, const char* board, uint8_t resetFlags, uint16_t lastAssertId,
                  void (*appendDevices)(void* context, TextBuffer&) = nullptr);
  /// Lines of the app's own go out whenever the console is free, before the status report's
  /// (after a command's reply): the relay's uplink must not wait behind a report.
  void setAppOutput(AppOutput output) { appOutput_ = output; }

  /// The task body: run every kPeriodTicks. Input is read up to the end of one line, which is
  /// held until no line is being sent; its reply goes out next (before the rest of a status
  /// report) and further input waits in the board's receive ring meanwhile. When the loss
  /// counter moves, no command near the gap is run: what is waiting and the rest of the line
  /// after it are dropped, with one error reply.
  void run();

  Console& console() { return console_; }

 private:
  Console console_;
  bool serviceInput();
  const kernel::SchedulerCore& scheduler_;

  StatusReport report_;
  Source source_;
  CommandHandler handler_;
  LossCounter lossCounter_;
  AppOutput appOutput_ = nullptr;
  LineReader reader_;
  LineReader::Result held_ = LineReader::Result::Pending;  // a line ended, not yet replied to
  bool isInputLost_ = false;
  uint16_t lossesSeen_ = 0;
  uint16_t runsSinceReport_ = 0;
};

}  // namespace common
