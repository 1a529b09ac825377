// tests/unit/apps/common/status_report_test.cpp — banner and status lines with their contract
// field names, from a scheduler run on the virtual clock.
// SPDX-License-Identifier: Apache-2.0
#include "apps/common/status_report.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "kernel/port.hpp"
#include "kernel/port/host/virtual_clock.hpp"
#include "kernel/reset_cause.hpp"

namespace {

namespace host = kernel::port::host;

// All lines of one report (at most 10), each checked not to have overflowed its buffer.
std::vector<std::string> reportLines(common::StatusReport& report) {
  report.begin();
  std::vector<std::string> lines;
  while (report.hasMore() && lines.size() < 10) {
    char storage[161];
    common::TextBuffer text(storage, sizeof storage);
    report.formatNext(text);
    EXPECT_FALSE(text.hasOverflowed());
    lines.emplace_back(text.text());
  }
  return lines;
}

void quickTask(void*) { host::advanceCycles(16 * 30); }  // 30 us
void idleTask(void*) {}

TEST(StatusReportTest, BannerNamesAppBoardVersionAndResetCause) {
  char storage[128];
  common::TextBuffer text(storage, sizeof storage);
  common::formatBanner(text, "robot", "native", kernel::kResetWatchdog, 7);
  EXPECT_EQ(std::string(text.text()), std::string("pipenav robot board=native fw=") +
                                          PIPENAV_FW_VERSION + " reset=watchdog assert=7");
}

TEST(StatusReportTest, ReportHasKernelDispatchAndOneLinePerTask) {
  host::reset();
  const kernel::TaskSpec tasks[] = {{"quick", &quickTask, 2, 0, 20},
                                    {"idle", &idleTask, 5, 1, 100}};
  kernel::Scheduler<2> scheduler(tasks);
  scheduler.start();
  for (int i = 0; i < 100; ++i) {
    host::advanceToNextTick();
    scheduler.dispatch();
  }
  common::StatusReport report(scheduler);
  EXPECT_FALSE(report.hasMore());
  const std::vector<std::string> lines = reportLines(report);
  ASSERT_EQ(lines.size(), 5U);
  EXPECT_EQ(lines[0], "kernel ticks=100 tick_overruns=0 wdt_withheld=0 stack=unmeasured");
  EXPECT_EQ(lines[1].rfind("dispatch passes=100 last_cyc=", 0), 0U) << lines[1];
  // 30 us every 2 ms of the 100 ms since reset: 1.5 %.
  EXPECT_EQ(lines[2],
            "task quick runs=50 last_us=30 max_us=30 budget_us=20 budget_overruns=50 "
            "deadline_misses=0 cpu_pct=1.5");
  EXPECT_EQ(lines[3],
            "task idle runs=20 last_us=0 max_us=0 budget_us=100 budget_overruns=0 "
            "deadline_misses=0 cpu_pct=0.0");
  // dispatch() was called directly, not run(): no sleep was counted, so nothing is idle.
  EXPECT_EQ(lines[4],
            "cpu period_ms=100 busy_pct=100.0 idle_pct=0.0 tasks_pct=1.5 dispatch_pct=0.0 "
            "other_pct=98.5");
  report.begin();
  report.begin();
  EXPECT_EQ(report.restarted(), 1U) << "a report cut short by the next one is counted";
}

void formatAppLine(void*, common::TextBuffer& out, uint8_t index) {
  out.append("app").appendField("line", index);
}

TEST(StatusReportTest, AppLinesFollowTheTaskLines) {
  host::reset();
  const kernel::TaskSpec tasks[] = {{"idle", &idleTask, 5, 1, 100}};
  kernel::Scheduler<1> scheduler(tasks);
  scheduler.start();
  common::StatusReport report(scheduler, {2, &formatAppLine});
  const std::vector<std::string> lines = reportLines(report);
  ASSERT_EQ(lines.size(), 6U);
  EXPECT_EQ(lines[2].rfind("task idle ", 0), 0U);
  EXPECT_EQ(lines[3].rfind("cpu ", 0), 0U);
  EXPECT_EQ(lines[4], "app line=0");
  EXPECT_EQ(lines[5], "app line=1");
}

// 2.25 ms of work every 10 ms in one task, 0.3 ms every 5 ms in another, and the run loop asleep
// for the rest: each report gives the shares of the second before it, consistently rounded.
void heavyTask(void*) { host::advanceCycles(16 * 2250); }
void lightTask(void*) { host::advanceCycles(16 * 300); }
common::StatusReport* reportUnderTest = nullptr;
std::vector<std::string> reportsSeen;
void reporterTask(void*) {
  const std::vector<std::string> lines = reportLines(*reportUnderTest);
  reportsSeen.insert(reportsSeen.end(), lines.begin(), lines.end());
}

TEST(StatusReportTest, CpuSharesArePerReportPeriodAndConsistent) {
  host::reset();
  reportsSeen.clear();
  const kernel::TaskSpec tasks[] = {{"heavy", &heavyTask, 10, 0, 5000},
                                    {"light", &lightTask, 5, 1, 5000},
                                    {"report", &reporterTask, 1000, 999, 100}};
  kernel::Scheduler<3> scheduler(tasks);
  common::StatusReport report(scheduler);
  reportUnderTest = &report;
  host::setStopAtCycles(2001ULL * kernel::port::kCyclesPerTick);
  scheduler.start();
  scheduler.run();
  ASSERT_EQ(reportsSeen.size(), 12U);
  // The second report covers exactly ticks 1000..1999: 22.5 % + 6 %, the rest asleep.
  EXPECT_EQ(reportsSeen[8].substr(reportsSeen[8].find(" cpu_pct=")), " cpu_pct=22.5");
  EXPECT_EQ(reportsSeen[9].substr(reportsSeen[9].find(" cpu_pct=")), " cpu_pct=6.0");
  EXPECT_EQ(reportsSeen[11],
            "cpu period_ms=1000 busy_pct=28.5 idle_pct=71.5 tasks_pct=28.5 dispatch_pct=0.0 "
            "other_pct=0.0");
  // The first covers the 1001 ms since reset, the first of them asleep before the first tick.
  EXPECT_EQ(reportsSeen[5].rfind("cpu period_ms=1000 busy_pct=28.", 0), 0U) << reportsSeen[5];
}

}  // namespace
