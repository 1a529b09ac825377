// apps/common/status_report.hpp — the boot banner and the once-a-second kernel status lines.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/common/text_buffer.hpp"
#include "kernel/scheduler.hpp"

namespace common {

/// "pipenav <app> board=<board> fw=<version> reset=<cause> assert=<id>"
void formatBanner(TextBuffer& out, const char* app, const char* board, uint8_t resetFlags,
                  uint16_t lastAssertId);

/// Produces one report as a series of short lines (one per console task run, so no run is
/// long): the kernel line, the dispatch line, one line per task, the cpu line. Formats (the field
/// names are a contract; docs/kernel.md):
///   kernel ticks=N tick_overruns=N wdt_withheld=N stack_free=N stack_painted=N
///          (stack=unmeasured on the host)
///   dispatch passes=N last_cyc=N max_cyc=N mean_cyc=N cpu_pct=P
///   task <name> runs=N last_us=N max_us=N budget_us=N budget_overruns=N deadline_misses=N
///        cpu_pct=P
///   cpu period_ms=N busy_pct=P idle_pct=P tasks_pct=P dispatch_pct=P other_pct=P
///   then the app's own lines (devices, sensors), if it supplies them.
/// The shares P (percent, one decimal) are of the period between this report's begin() and the
/// previous one's (the first report: since reset), all from one snapshot taken by begin(). All
/// shares are rounded down and busy_pct = 100 - idle_pct, so the task shares plus dispatch_pct
/// never exceed busy_pct. tasks_pct is the tasks' summed time (>= the sum of the rounded task
/// shares); other_pct is the rest of busy_pct: ISRs that interrupted tasks, the dispatcher or
/// the run loop, and the run loop's own instructions (an ISR that wakes the CPU from its idle
/// sleep counts as idle: docs/kernel.md).
class StatusReport {
 public:
  /// Lines an app adds to the report: `format(context, out, index)` for index 0..count-1, with
  /// the scheduler's context (the app object).
  struct AppLines {
    uint8_t count;
    void (*format)(void* context, TextBuffer& out, uint8_t index);
  };

  explicit StatusReport(const kernel::SchedulerCore& scheduler, AppLines appLines = {0, nullptr})
      : scheduler_(scheduler), appLines_(appLines) {}

  /// Starts a new report; a report still in progress is restarted (and counted).
  void begin();
  /// True while lines remain.
  bool hasMore() const { return nextLine_ < lineCount(); }
  /// Writes the next line into `out`.
  void formatNext(TextBuffer& out);
  /// Reports that were restarted before their last line went out.
  uint16_t restarted() const { return restarted_; }

 private:
  static constexpr uint8_t kFirstTaskLine = 2;
  uint8_t cpuLine() const { return static_cast<uint8_t>(kFirstTaskLine + scheduler_.taskCount()); }
  uint8_t lineCount() const { return static_cast<uint8_t>(cpuLine() + 1U + appLines_.count); }
  void takeCpuSnapshot();
  void formatCpuLine(TextBuffer& out) const;
  uint16_t tenths(uint32_t cycles) const;

  const kernel::SchedulerCore& scheduler_;
  AppLines appLines_;
  uint8_t nextLine_ = 0xFF;
  uint16_t restarted_ = 0;

  // The previous snapshot's counters, and what begin() took over the period since then.
  uint32_t previousNowCycles_ = 0;
  uint32_t previousIdleCycles_ = 0;
  uint32_t previousDispatchCycles_ = 0;
  uint32_t previousTaskCycles_[kernel::SchedulerCore::kMaxTasks] = {};
  uint32_t taskCycles_[kernel::SchedulerCore::kMaxTasks] = {};
  uint32_t periodCycles_ = 0;
  uint8_t periodShift_ = 0;
  uint16_t idleTenths_ = 0;
  uint16_t tasksTenths_ = 0;
  uint16_t dispatchTenths_ = 0;
};

}  // namespace common
