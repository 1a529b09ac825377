// tests/unit/kernel/scheduler_test.cpp — the scheduler on the host port's virtual clock: dispatch
// order, periods and offsets, events, overruns, budgets and the watchdog feeding policy.
// SPDX-License-Identifier: Apache-2.0
#include "kernel/scheduler.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "kernel/port.hpp"
#include "kernel/port/host/virtual_clock.hpp"

namespace {

using kernel::port::kCyclesPerTick;
namespace host = kernel::port::host;

struct Trace {
  std::vector<std::pair<uint64_t, char>> runs;  // (tick index at run, task letter)
  uint64_t cyclesPerRunA = 0;
  uint64_t cyclesPerRunB = 0;
};
Trace trace;

uint64_t tickIndexNow() { return host::nowCycles() / kCyclesPerTick - 1; }
void taskA(void*) {
  trace.runs.emplace_back(tickIndexNow(), 'A');
  host::advanceCycles(trace.cyclesPerRunA);
}
void taskB(void*) {
  trace.runs.emplace_back(tickIndexNow(), 'B');
  host::advanceCycles(trace.cyclesPerRunB);
}
void taskC(void*) { trace.runs.emplace_back(tickIndexNow(), 'C'); }

// 1.5 ms of work every 1 ms until the watchdog has expired, and at most kOverloadedRuns times:
// with a broken watchdog rule the dispatcher would otherwise fall behind for ever (the test spun
// for minutes until ctest's timeout); bounded, it catches up and the test's checks fail at once.
constexpr uint32_t kOverloadedRuns = 2000;  // 3 s of work: 12x the 250 ms watchdog
uint32_t overloadedRuns = 0;
bool watchdogExpiredDuringRun = false;
void overloadedTask(void*) {
  if (!host::hasWatchdogExpired() && overloadedRuns < kOverloadedRuns) {
    ++overloadedRuns;
    host::advanceCycles(kCyclesPerTick + kCyclesPerTick / 2);
  }
}
// Hangs once for 300 ms, longer than the 250 ms watchdog.
void hangOnceTask(void*) {
  static bool hasHung = false;
  if (!hasHung) {
    hasHung = true;
    host::advanceCycles(300ULL * kCyclesPerTick);
    watchdogExpiredDuringRun = host::hasWatchdogExpired();
  }
}

// 1.5 ms of work on every 20th run, nothing on the others: a miss every 20 ticks, clean passes
// between them (what an encoder storm did to the robot image, issue 10).
uint32_t intermittentRuns = 0;
void intermittentlyLateTask(void*) {
  if (++intermittentRuns % 20 == 0) {
    host::advanceCycles(kCyclesPerTick + kCyclesPerTick / 2);
  }
}
// Late once, on its 50th run.
void lateOnceTask(void*) {
  if (++intermittentRuns == 50) {
    host::advanceCycles(kCyclesPerTick + kCyclesPerTick / 2);
  }
}

class SchedulerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    host::reset();
    trace = Trace();
  }
  // One tick interrupt, then everything the dispatcher finds due.
  template <typename S>
  void tickAndDispatch(S& scheduler, int ticks) {
    for (int i = 0; i < ticks; ++i) {
      host::advanceToNextTick();
      scheduler.dispatch();
    }
  }
  std::string lettersAtTick(uint64_t tick) const {
    std::string letters;
    for (const auto& run : trace.runs) {
      if (run.first == tick) {
        letters += run.second;
      }
    }
    return letters;
  }
};

TEST_F(SchedulerTest, RunsDueTasksInTableOrderEveryTick) {
  const kernel::TaskSpec tasks[] = {
      {"c", &taskC, 1, 0, 100}, {"a", &taskA, 1, 0, 100}, {"b", &taskB, 1, 0, 100}};
  kernel::Scheduler<3> scheduler(tasks);
  scheduler.start();
  tickAndDispatch(scheduler, 5);
  for (uint64_t t = 0; t < 5; ++t) {
    EXPECT_EQ(lettersAtTick(t), "CAB") << "tick " << t;
  }
  EXPECT_EQ(scheduler.kernelStats().ticks, 5U);
  EXPECT_EQ(scheduler.kernelStats().tickPasses, 5U);
}

TEST_F(SchedulerTest, PeriodsAndOffsetsHoldOverManyTicks) {
  const kernel::TaskSpec tasks[] = {
      {"a", &taskA, 3, 1, 100}, {"b", &taskB, 5, 0, 100}, {"c", &taskC, 7, 6, 100}};
  kernel::Scheduler<3> scheduler(tasks);
  scheduler.start();
  constexpr int kTicks = 10007;
  tickAndDispatch(scheduler, kTicks);
  struct Expect {
    char letter;
    uint64_t period;
    uint64_t offset;
  };
  for (const Expect& e : {Expect{'A', 3, 1}, Expect{'B', 5, 0}, Expect{'C', 7, 6}}) {
    std::vector<uint64_t> got;
    for (const auto& run : trace.runs) {
      if (run.second == e.letter) {
        got.push_back(run.first);
      }
    }
    std::vector<uint64_t> want;
    for (uint64_t t = e.offset; t < kTicks; t += e.period) {
      want.push_back(t);
    }
    EXPECT_EQ(got, want) << "task " << e.letter;
  }
  EXPECT_EQ(scheduler.taskStats(0).runs, (kTicks - 1 + 2) / 3U);
}

TEST_F(SchedulerTest, EventFromIsrRunsTaskAtNextDispatchWithoutTick) {
  const kernel::TaskSpec tasks[] = {{"a", &taskA, 0, 0, 100}, {"c", &taskC, 10, 0, 100}};
  kernel::Scheduler<2> scheduler(tasks);
  scheduler.start();
  EXPECT_EQ(scheduler.dispatch(), 0U) << "nothing is due before the first tick";
  scheduler.signal(0);
  scheduler.signal(0);  // coalesced: one run
  scheduler.signal(9);  // out of range: ignored
  EXPECT_EQ(scheduler.dispatch(), 1U);
  ASSERT_EQ(trace.runs.size(), 1U);
  EXPECT_EQ(trace.runs[0].second, 'A');
  EXPECT_EQ(scheduler.kernelStats().tickPasses, 0U) << "an event is not a tick";
  EXPECT_EQ(scheduler.dispatch(), 0U);
  EXPECT_EQ(scheduler.taskStats(0).runs, 1U);
}

TEST_F(SchedulerTest, SignalledPeriodicTaskRunsOnceInATickPass) {
  const kernel::TaskSpec tasks[] = {{"a", &taskA, 1, 0, 100}};
  kernel::Scheduler<1> scheduler(tasks);
  scheduler.start();
  host::advanceToNextTick();
  scheduler.signal(0);
  EXPECT_EQ(scheduler.dispatch(), 1U);
}

// A task asks whether another one is released in the pass it runs in (the robot's IMU task
// leaves its conversion out of a control tick): true in the release ticks, before and after
// that task's run; false in its other ticks and in a pass that runs only signalled tasks.
kernel::SchedulerCore* queried = nullptr;
std::vector<std::pair<uint64_t, bool>> releasedSeen;  // (tick, task 1 released)
void queryTask(void*) { releasedSeen.emplace_back(tickIndexNow(), queried->isReleasedThisPass(1)); }

TEST_F(SchedulerTest, ATaskSeesWhichTasksThePassReleased) {
  const kernel::TaskSpec tasks[] = {
      {"query", &queryTask, 1, 0, 100}, {"b", &taskB, 5, 2, 100}, {"late", &queryTask, 1, 0, 100}};
  kernel::Scheduler<3> scheduler(tasks);
  queried = &scheduler;
  releasedSeen.clear();
  scheduler.start();
  tickAndDispatch(scheduler, 13);  // the last tick pass, tick 12, released b
  ASSERT_EQ(releasedSeen.size(), 26U);
  for (size_t i = 0; i < releasedSeen.size(); ++i) {
    const uint64_t tick = releasedSeen[i].first;
    EXPECT_EQ(releasedSeen[i].second, tick % 5 == 2) << "run " << i << " at tick " << tick;
  }
  releasedSeen.clear();
  scheduler.signal(0);  // between ticks: a pass of signalled tasks only
  scheduler.dispatch();
  ASSERT_EQ(releasedSeen.size(), 1U);
  EXPECT_FALSE(releasedSeen[0].second);
}

TEST_F(SchedulerTest, BudgetOverrunIsCountedAndTimesAreMeasured) {
  const kernel::TaskSpec tasks[] = {{"a", &taskA, 2, 0, 100}, {"b", &taskB, 2, 0, 100}};
  kernel::Scheduler<2> scheduler(tasks);
  scheduler.start();
  trace.cyclesPerRunA = 100 * 16;      // exactly the budget: fine
  trace.cyclesPerRunB = 100 * 16 + 1;  // one cycle over
  tickAndDispatch(scheduler, 4);
  const kernel::TaskStats a = scheduler.taskStats(0);
  const kernel::TaskStats b = scheduler.taskStats(1);
  EXPECT_EQ(a.runs, 2U);
  EXPECT_EQ(a.lastCycles, 1600U);
  EXPECT_EQ(a.maxCycles, 1600U);
  EXPECT_EQ(a.budgetOverruns, 0U);
  EXPECT_EQ(b.budgetOverruns, 2U);
  EXPECT_EQ(b.maxCycles, 1601U);
  EXPECT_EQ(a.deadlineMisses + b.deadlineMisses, 0U);
}

TEST_F(SchedulerTest, LongTaskCausesTickOverrunDeadlineMissAndCatchUpInPhase) {
  const kernel::TaskSpec tasks[] = {{"a", &taskA, 4, 0, 5000}, {"c", &taskC, 1, 0, 100}};
  kernel::Scheduler<2> scheduler(tasks);
  scheduler.start();
  trace.cyclesPerRunA = 2 * kCyclesPerTick + kCyclesPerTick / 2;  // 2.5 ms
  host::advanceToNextTick();
  scheduler.dispatch();  // tick 0: A runs 2.5 ms (two ticks arrive meanwhile), C late
  const kernel::KernelStats k = scheduler.kernelStats();
  EXPECT_EQ(k.tickOverruns, 2U);
  EXPECT_EQ(k.ticks, 3U);
  EXPECT_EQ(k.tickPasses, 3U) << "the dispatcher caught up on the pending ticks";
  EXPECT_EQ(lettersAtTick(0), "A");
  // C of tick 0 completed during tick 2 (> its 1-tick deadline), and its release 1, served
  // in the first catch-up pass (one tick late: that pass is late and checks deadlines), ran
  // into release 2. Release 2 is served on time in the last pass: exactly 2 misses.
  EXPECT_EQ(scheduler.taskStats(1).deadlineMisses, 2U);
  EXPECT_EQ(scheduler.taskStats(1).runs, 3U);
  EXPECT_EQ(scheduler.taskStats(0).deadlineMisses, 0U) << "A finished before its next release";
  EXPECT_GE(k.watchdogWithheld, 1U);
}

TEST_F(SchedulerTest, WatchdogIsFedEveryHealthyTickAndNeverExpires) {
  const kernel::TaskSpec tasks[] = {{"a", &taskA, 1, 0, 500}};
  kernel::Scheduler<1> scheduler(tasks);
  scheduler.start();
  EXPECT_TRUE(host::isWatchdogArmed());
  trace.cyclesPerRunA = kCyclesPerTick / 2;
  tickAndDispatch(scheduler, 2000);
  EXPECT_EQ(host::watchdogFeeds(), 2000U);
  EXPECT_FALSE(host::hasWatchdogExpired());
  EXPECT_EQ(scheduler.kernelStats().watchdogWithheld, 0U);
}

TEST_F(SchedulerTest, PersistentDeadlineMissesStarveTheWatchdog) {
  overloadedRuns = 0;
  const kernel::TaskSpec tasks[] = {{"slow", &overloadedTask, 1, 0, 2000}};
  kernel::Scheduler<1> scheduler(tasks);
  scheduler.start();
  host::advanceToNextTick();
  scheduler.dispatch();  // falls ever further behind until the watchdog has expired
  EXPECT_TRUE(host::hasWatchdogExpired());
  EXPECT_LT(overloadedRuns, kOverloadedRuns) << "the watchdog expired before the bound";
  EXPECT_GT(scheduler.taskStats(0).deadlineMisses, 100U);
  EXPECT_GT(scheduler.kernelStats().watchdogWithheld, 100U);
  EXPECT_GT(scheduler.kernelStats().tickOverruns, 100U);
}

TEST_F(SchedulerTest, MissesBetweenCleanPassesStillStarveTheWatchdog) {
  intermittentRuns = 0;
  const kernel::TaskSpec tasks[] = {{"late", &intermittentlyLateTask, 1, 0, 2000}};
  kernel::Scheduler<1> scheduler(tasks);
  scheduler.start();
  // 19 clean passes between misses: fewer than kWatchdogCleanPasses, so never fed again.
  tickAndDispatch(scheduler, 400);
  EXPECT_TRUE(host::hasWatchdogExpired());
  EXPECT_GE(scheduler.taskStats(0).deadlineMisses, 15U);
  EXPECT_EQ(host::watchdogFeeds(), 19U) << "fed only before the first miss";
}

TEST_F(SchedulerTest, AnIsolatedMissWithholdsTheWatchdogBrieflyWithoutAReset) {
  intermittentRuns = 0;
  const kernel::TaskSpec tasks[] = {{"late", &lateOnceTask, 1, 0, 2000}};
  kernel::Scheduler<1> scheduler(tasks);
  scheduler.start();
  tickAndDispatch(scheduler, 1000);
  EXPECT_FALSE(host::hasWatchdogExpired());
  EXPECT_EQ(scheduler.taskStats(0).deadlineMisses, 1U);
  // The late pass, its catch-up pass and the clean passes until 100 in a row withheld it.
  const uint16_t withheld = scheduler.kernelStats().watchdogWithheld;
  EXPECT_GE(withheld, kernel::SchedulerCore::kWatchdogCleanPasses);
  EXPECT_LE(withheld, kernel::SchedulerCore::kWatchdogCleanPasses + 2U);
}

TEST_F(SchedulerTest, HungTaskLetsTheWatchdogExpire) {
  const kernel::TaskSpec tasks[] = {{"hang", &hangOnceTask, 10, 0, 500}};
  kernel::Scheduler<1> scheduler(tasks);
  scheduler.start();
  host::advanceToNextTick();
  scheduler.dispatch();
  EXPECT_TRUE(watchdogExpiredDuringRun);
  EXPECT_TRUE(host::hasWatchdogExpired()) << "feeding after the hang does not undo the reset";
  // Release 0 and the catch-up releases 10..290 all completed after their deadlines.
  EXPECT_EQ(scheduler.taskStats(0).deadlineMisses, 30U);
}

TEST_F(SchedulerTest, RunReturnsAtTheVirtualStopTimeWithExactTickCount) {
  const kernel::TaskSpec tasks[] = {{"c", &taskC, 100, 0, 100}};
  kernel::Scheduler<1> scheduler(tasks);
  host::setStopAtCycles(10ULL * kernel::port::kCyclesPerSecond);
  scheduler.start();
  scheduler.run();
  EXPECT_EQ(scheduler.kernelStats().ticks, 10000U);
  EXPECT_EQ(scheduler.taskStats(0).runs, 100U);
}

TEST_F(SchedulerTest, TotalCyclesSumEveryRun) {
  const kernel::TaskSpec tasks[] = {{"a", &taskA, 2, 0, 1000}, {"b", &taskB, 1, 0, 1000}};
  kernel::Scheduler<2> scheduler(tasks);
  scheduler.start();
  trace.cyclesPerRunA = 1000;
  trace.cyclesPerRunB = 300;
  tickAndDispatch(scheduler, 10);
  EXPECT_EQ(scheduler.taskStats(0).totalCycles, 5U * 1000U);
  EXPECT_EQ(scheduler.taskStats(1).totalCycles, 10U * 300U);
}

// The run loop counts its sleeps: with a task that takes a quarter of each tick and a
// dispatcher whose own time the host port does not advance, the rest of the time is idle.
TEST_F(SchedulerTest, RunLoopCountsIdleCyclesAsTheRestOfEachTick) {
  const kernel::TaskSpec tasks[] = {{"a", &taskA, 1, 0, 1000}};
  kernel::Scheduler<1> scheduler(tasks);
  trace.cyclesPerRunA = kCyclesPerTick / 4;
  host::setStopAtCycles(1000ULL * kCyclesPerTick);
  scheduler.start();
  scheduler.run();
  const kernel::KernelStats k = scheduler.kernelStats();
  const kernel::TaskStats a = scheduler.taskStats(0);
  EXPECT_EQ(k.nowCycles, 1000U * kCyclesPerTick);
  EXPECT_EQ(a.totalCycles, a.runs * (kCyclesPerTick / 4));
  // The first tick is slept through entirely; then each tick is a quarter busy.
  EXPECT_EQ(k.idleTotalCycles + a.totalCycles + k.dispatchTotalCycles, k.nowCycles);
  EXPECT_EQ(a.runs, 999U);
  EXPECT_EQ(k.idleTotalCycles, kCyclesPerTick + a.runs * (kCyclesPerTick * 3 / 4));
}

TEST_F(SchedulerTest, FindsTasksByName) {
  const kernel::TaskSpec tasks[] = {{"heartbeat", &taskA, 1, 0, 1}, {"console", &taskB, 1, 0, 1}};
  kernel::Scheduler<2> scheduler(tasks);
  EXPECT_EQ(scheduler.findTask("console"), 1);
  EXPECT_EQ(scheduler.findTask("heartbeat"), 0);
  EXPECT_EQ(scheduler.findTask("heart"), -1);
  EXPECT_EQ(scheduler.findTask("heartbeats"), -1);
}

TEST_F(SchedulerTest, TaskWithoutFunctionFailsTheStartContract) {
  const kernel::TaskSpec tasks[] = {{"x", nullptr, 1, 0, 1}};
  kernel::Scheduler<1> scheduler(tasks);
  EXPECT_DEATH(scheduler.start(), "PN_ASSERT 3 failed");
}

}  // namespace
