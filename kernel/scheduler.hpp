// kernel/scheduler.hpp — the time-triggered cooperative scheduler: static task table, 1 ms tick,
// run-to-completion dispatch in table order, events from ISRs, per-task timing statistics and
// the watchdog feeding policy. Contract: docs/kernel.md.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

namespace kernel {

/// A task body. `context` is the pointer the scheduler was made with (the application object
/// that owns the table), so one table serves every instance of an app.
using TaskFunction = void (*)(void* context);

/// One row of a board's task table. The table is const and lives as long as the scheduler.
struct TaskSpec {
  const char* name;      ///< short name for the console and reports
  TaskFunction run;      ///< runs to completion; must not block
  uint16_t periodTicks;  ///< release period in 1 ms ticks; 0 = runs only when signalled
  uint16_t offsetTicks;  ///< first release at tick `offsetTicks` (ticks count from 0)
  uint16_t budgetUs;     ///< execution-time budget; a longer run counts a budget overrun
};

/// What the kernel measured about one task. Times are in CPU cycles (62.5 ns at 16 MHz).
struct TaskStats {
  uint32_t runs;            ///< completed runs
  uint32_t lastCycles;      ///< execution time of the latest run
  uint32_t maxCycles;       ///< longest execution time seen
  uint16_t budgetOverruns;  ///< runs longer than budgetUs (saturates)
  uint16_t deadlineMisses;  ///< periodic releases completed at or after the next release
  uint32_t totalCycles;     ///< sum of all runs' execution times; wraps at 2^32 (268 s), so
                            ///< use differences of two readings less than 268 s apart
};

/// Kernel-wide figures.
struct KernelStats {
  uint32_t ticks;                ///< tick interrupts since start()
  uint16_t tickOverruns;         ///< ticks that found the previous tick's work unfinished
  uint16_t watchdogWithheld;     ///< tick passes after which the watchdog was not fed (a
                                 ///< miss and the kWatchdogCleanPasses passes after it)
  uint32_t dispatchLastCycles;   ///< kernel time of the latest tick pass, tasks excluded
  uint32_t dispatchMaxCycles;    ///< worst kernel time of a tick pass, tasks excluded
  uint32_t dispatchTotalCycles;  ///< sum over all tick passes (for the mean)
  uint32_t tickPasses;           ///< tick passes dispatched
  /// Cycles the run loop spent asleep waiting for an interrupt, from the sleep instruction to
  /// the return of the interrupt that woke it (so the waking ISR counts as idle: see
  /// docs/kernel.md). Wraps like totalCycles.
  uint32_t idleTotalCycles;
  uint32_t nowCycles;  ///< port::cycles() when the figures were copied (for shares over a period)
};

/// Per-task bookkeeping the scheduler keeps in RAM beside the const table.
struct TaskRuntime {
  TaskStats stats;
};

/// The scheduler proper, independent of the table size. Use Scheduler<N>.
class SchedulerCore {
 public:
  static constexpr uint8_t kMaxTasks = 16;
  /// Watchdog timeout armed by start(): a hung task or a persistent deadline miss resets the
  /// MCU after this long.
  static constexpr uint16_t kWatchdogTimeoutMs = 250;
  /// After a tick pass with a deadline miss the watchdog is fed again only after this many
  /// consecutive passes without one: an isolated miss costs 100 ms without feeding (less than
  /// the timeout), misses that recur within 100 passes for the timeout reset the MCU (feeding
  /// on every clean pass in between would keep a part that misses every few ticks alive).
  static constexpr uint8_t kWatchdogCleanPasses = 100;

  SchedulerCore(const TaskSpec* specs, TaskRuntime* runtime, uint16_t* nextRelease, uint8_t count,
                void* context);

  /// Makes this the active scheduler, zeroes the tick count, arms the watchdog and starts the
  /// tick. Call once per image (host tests call it once per scheduler they make).
  void start();

  /// Dispatches forever: every pending tick pass and signalled task, then sleeps until the next
  /// interrupt. Returns only on the host, when the virtual clock driver asks it to.
  void run();

  /// Runs all work that is due now: each pending tick in order (catching up after an overrun,
  /// so releases keep their phase), then signalled tasks. Returns the number of task runs.
  uint16_t dispatch();

  /// Tick interrupt body: counts the tick and notes an overrun. ISR context only.
  void onTick();

  /// Makes task `index` due at the next dispatch (coalesced if already signalled). ISR-safe.
  void signal(uint8_t index);

  uint8_t taskCount() const { return count_; }
  /// The pointer the tasks get: the application object that owns this scheduler.
  void* context() const { return context_; }
  const TaskSpec& task(uint8_t index) const { return specs_[index]; }
  /// Statistics of task `index`, copied under a critical section.
  TaskStats taskStats(uint8_t index) const;
  /// Kernel-wide statistics, copied under a critical section.
  KernelStats kernelStats() const;
  /// Index of the task with this name, or -1.
  int8_t findTask(const char* name) const;

  /// Task `index` has a periodic release in the tick pass now running (whether or not it has
  /// run yet): lets a task leave work out of a tick that a long task needs. Task context.
  bool isReleasedThisPass(uint8_t index) const { return (releasedThisPass_ >> index) & 1U; }

  /// Ticks since start() (1 ms each), read atomically: the apps' millisecond clock. Task context.
  static uint32_t nowTicks();

  /// The scheduler start() was called on (for ISRs and the console), or nullptr.
  static SchedulerCore* active() { return active_; }

#if !defined(__AVR__)
  /// Host port only (kernel/port/host, Machine): swaps the scheduler's globals (the active
  /// scheduler and the tick count) with one simulated MCU's copy when another one takes over.
  static void exchangeGlobals(SchedulerCore*& active, uint32_t& ticks);
#endif

 private:
  void runTask(const TaskSpec& spec, TaskRuntime& rt, uint32_t releaseTick, bool isPeriodicRelease);
  void releaseAndRun(uint32_t releaseTick, bool hasTick, uint16_t events, uint16_t& taskRuns);

  const TaskSpec* specs_;
  TaskRuntime* runtime_;
  // Low 16 bits of each task's next periodic release tick, in an array of their own so that the
  // release scan walks 2 bytes per task (periods are 16-bit, so the comparisons wrap safely).
  uint16_t* nextRelease_;
  uint8_t count_;
  void* context_;

  volatile uint16_t eventMask_ = 0;  // bit i: task i signalled
  // A tick or a signal since dispatch() last looked: the run loop's one test per wake-up.
  volatile bool isWorkPending_ = false;
  uint16_t releasedThisPass_ = 0;     // bit i: task i released by the pass in progress
  volatile bool isPassBusy_ = false;  // a tick pass is in progress
  // Ticks that arrived during the current pass (one byte: read atomically without a lock).
  // While it is 0 every task of the pass completes in the tick it was released in, so no
  // deadline can have been missed and the per-task check is skipped.
  volatile uint8_t ticksDuringPass_ = 0;
  volatile uint16_t tickOverruns_ = 0;
  uint32_t ticksDispatched_ = 0;  // dispatcher side: tick passes done
  // The earliest nextReleaseTick of all periodic tasks: a tick pass before it with no event
  // has nothing to run and skips the table (most passes of a table with long periods).
  uint32_t earliestRelease_ = 0;
  uint16_t watchdogWithheld_ = 0;
  uint8_t cleanPasses_ = kWatchdogCleanPasses;  // passes without a miss since the last miss
  uint16_t dispatchLastCycles_ = 0;
  uint16_t dispatchMaxCycles_ = 0;
  uint32_t dispatchTotalCycles_ = 0;
  uint16_t taskCyclesThisPass_ = 0;  // modulo 2^16 (see dispatch())
  uint32_t idleTotalCycles_ = 0;
  bool missedThisPass_ = false;
  bool isPassLate_ = false;  // the pass serves a tick older than the latest (catch-up)

  static SchedulerCore* active_;
  // One hardware tick per image, so one counter: a static member has a fixed symbol
  // (kernel::SchedulerCore::ticks_) that the simavr runner reads back.
  static volatile uint32_t ticks_;
};

/// A scheduler for a table of exactly N tasks; owns the runtime storage.
template <uint8_t N>
class Scheduler : public SchedulerCore {
  static_assert(N >= 1 && N <= SchedulerCore::kMaxTasks, "1..16 tasks");

 public:
  /// `context` is handed to every task (see TaskFunction).
  explicit Scheduler(const TaskSpec (&specs)[N], void* context = nullptr)
      : SchedulerCore(specs, runtime_, nextRelease_, N, context) {}

 private:
  TaskRuntime runtime_[N] = {};
  uint16_t nextRelease_[N] = {};
};

}  // namespace kernel
