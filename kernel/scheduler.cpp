// kernel/scheduler.cpp — the time-triggered cooperative scheduler (see scheduler.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "kernel/scheduler.hpp"

#include "kernel/assert.hpp"
#include "kernel/critical_section.hpp"
#include "kernel/port.hpp"

namespace kernel {

SchedulerCore* SchedulerCore::active_ = nullptr;
volatile uint32_t SchedulerCore::ticks_ = 0;

namespace {

constexpr uint32_t kCyclesPerUs = port::kCyclesPerSecond / 1000000UL;

void saturatingIncrement(uint16_t& counter) {
  if (counter != UINT16_MAX) {
    ++counter;
  }
}

void tickIsr() { SchedulerCore::active()->onTick(); }

}  // namespace

SchedulerCore::SchedulerCore(const TaskSpec* specs, TaskRuntime* runtime, uint16_t* nextRelease,
                             uint8_t count, void* context)
    : specs_(specs),
      runtime_(runtime),
      nextRelease_(nextRelease),
      count_(count),
      context_(context) {}

void SchedulerCore::start() {
  PN_ASSERT(1, count_ >= 1 && count_ <= kMaxTasks);
  earliestRelease_ = 0;  // the first pass looks at the whole table
  for (uint8_t i = 0; i < count_; ++i) {
    PN_ASSERT(3, specs_[i].run != nullptr);
    nextRelease_[i] = specs_[i].offsetTicks;  // ticks count from 0
  }
  ticks_ = 0;
  active_ = this;
  port::watchdogStart(kWatchdogTimeoutMs);
  port::startTick(&tickIsr);
}

void SchedulerCore::run() {
  while (!port::stopRequested()) {
    dispatch();
    // Sleep until there is work. Most wake-ups are interrupts that leave none (an encoder edge,
    // a TWI byte: 16,000 a second at 0.5 m/s), so they go straight back to sleep here instead of
    // through dispatch() and stopRequested(), which cost ten times as much per wake-up: one
    // flag byte to test, and the idle time summed in 16 bits until the loop ends (the tick ends
    // it within 1 ms, 16,000 cycles).
    uint16_t idleCycles = 0;
    for (;;) {
      const uint8_t interruptState = port::lockInterrupts();
      if (isWorkPending_) {
        port::restoreInterrupts(interruptState);
        break;
      }
      // The window ends after the waking interrupt's ISR has returned: the ISR is counted as
      // idle (docs/kernel.md says why and how large that is).
      const uint16_t sleepStart = port::cycles16();
      port::sleepUntilInterrupt();
      idleCycles = static_cast<uint16_t>(idleCycles + (port::cycles16() - sleepStart));
      if (port::stopRequested()) {
        idleTotalCycles_ += idleCycles;
        return;
      }
    }
    idleTotalCycles_ += idleCycles;  // task context
  }
}

void SchedulerCore::onTick() {
  ticks_ = ticks_ + 1;
  isWorkPending_ = true;
  if (isPassBusy_) {
    if (ticksDuringPass_ != UINT8_MAX) {
      ticksDuringPass_ = static_cast<uint8_t>(ticksDuringPass_ + 1);
    }
    uint16_t overruns = tickOverruns_;
    saturatingIncrement(overruns);
    tickOverruns_ = overruns;
  }
}

void SchedulerCore::signal(uint8_t index) {
  if (index >= count_) {
    return;
  }
  CriticalSection lock;
  eventMask_ = static_cast<uint16_t>(eventMask_ | (1U << index));
  isWorkPending_ = true;
}

// Called from one place only, so inlined there (no call with a 32-bit argument per run).
__attribute__((always_inline)) inline void SchedulerCore::runTask(const TaskSpec& spec,
                                                                  TaskRuntime& rt,
                                                                  uint32_t releaseTick,
                                                                  bool isPeriodicRelease) {
  TaskStats& stats = rt.stats;
  const uint32_t begin = port::cycles();
  spec.run(context_);
  const uint32_t elapsed = port::cycles() - begin;
  taskCyclesThisPass_ = static_cast<uint16_t>(taskCyclesThisPass_ + elapsed);

  ++stats.runs;
  stats.lastCycles = elapsed;
  stats.totalCycles += elapsed;
  if (elapsed > stats.maxCycles) {
    stats.maxCycles = elapsed;
  }
  if (elapsed > static_cast<uint32_t>(spec.budgetUs) * kCyclesPerUs) {
    saturatingIncrement(stats.budgetOverruns);
  }
  // A task of a pass that started on time (its tick is the latest) and saw no tick arrive
  // completes within its release tick: it cannot have missed a deadline of >= 1 tick.
  if (isPeriodicRelease && (isPassLate_ || ticksDuringPass_ != 0)) {
    uint32_t ticksNow;
    {
      CriticalSection lock;
      ticksNow = ticks_;
    }
    // Release r is due at tick r and the next one at r + period; the tick interrupt that
    // starts tick r + 1 has already counted ticksNow = r + 1. Completing while ticksNow
    // exceeds r + period means the task ran into its next release.
    if (ticksNow - releaseTick > spec.periodTicks) {
      saturatingIncrement(stats.deadlineMisses);
      missedThisPass_ = true;
    }
  }
}

// Runs, in table order, the tasks released at `releaseTick` (if `hasTick`) and the signalled
// ones, and moves the released ones' next release and earliestRelease_ on. First a tight scan
// of the 16-bit release ticks makes a mask of the released tasks (the scan is most of the
// dispatcher's cost per pass, so it touches 2 bytes of RAM and one word of the table per task),
// then the runs, timed inline. A pass without a due release only runs the signalled tasks.
void SchedulerCore::releaseAndRun(uint32_t releaseTick, bool hasTick, uint16_t events,
                                  uint16_t& taskRuns) {
  uint16_t released = 0;
  if (hasTick) {
    const uint16_t tick = static_cast<uint16_t>(releaseTick);
    uint16_t soonest = UINT16_MAX;  // ticks to the soonest next release, >= 1
    const TaskSpec* spec = specs_;
    uint16_t* next = nextRelease_;
    uint16_t bit = 1U;
    for (uint8_t i = count_; i != 0; --i, ++spec, ++next, bit = static_cast<uint16_t>(bit << 1)) {
      const uint16_t period = spec->periodTicks;
      if (period == 0) {
        continue;
      }
      uint16_t release = *next;
      if (release == tick) {
        released = static_cast<uint16_t>(released | bit);
        release = static_cast<uint16_t>(release + period);
        *next = release;
      }
      const uint16_t ahead = static_cast<uint16_t>(release - tick);
      if (ahead < soonest) {
        soonest = ahead;
      }
    }
    // Without a periodic task, 65535 ticks on: the signalled tasks still run on their events.
    earliestRelease_ = releaseTick + soonest;
  }
  releasedThisPass_ = released;
  // Shifted down as the table is walked: one test of bit 0 per task, and the walk ends after
  // the last task to run.
  uint16_t toRun = static_cast<uint16_t>(released | events);
  const TaskSpec* spec = specs_;
  TaskRuntime* rt = runtime_;
  for (; toRun != 0; ++spec, ++rt, toRun = static_cast<uint16_t>(toRun >> 1),
                                   released = static_cast<uint16_t>(released >> 1)) {
    if ((toRun & 1U) != 0) {
      runTask(*spec, *rt, releaseTick, (released & 1U) != 0);
      ++taskRuns;
    }
  }
}

uint16_t SchedulerCore::dispatch() {
  uint16_t taskRuns = 0;
  for (;;) {
    uint32_t ticksNow;
    uint16_t events;
    {
      CriticalSection lock;
      isWorkPending_ = false;  // set again by any tick or signal from here on
      ticksNow = ticks_;
      events = eventMask_;
      eventMask_ = 0;
      if (ticksNow != ticksDispatched_) {
        isPassBusy_ = true;
        ticksDuringPass_ = 0;
      }
    }
    const bool hasTick = ticksNow != ticksDispatched_;
    if (!hasTick && events == 0) {
      return taskRuns;
    }

    // The pass's own cost in 16 bits: modulo 2^16, the pass less its tasks is exact while it
    // is below 4 ms, whatever the tasks took.
    const uint16_t passStart = port::cycles16();
    isPassLate_ = hasTick && ticksNow - ticksDispatched_ > 1;
    taskCyclesThisPass_ = 0;
    missedThisPass_ = false;
    const uint32_t releaseTick = ticksDispatched_;  // ticks count from 0
    // Wrap-safe "releaseTick >= earliestRelease_" (ticks wrap after 49 days).
    const bool isAnyDue = hasTick && static_cast<int32_t>(releaseTick - earliestRelease_) >= 0;
    if (isAnyDue || events != 0) {
      releaseAndRun(releaseTick, isAnyDue, events, taskRuns);  // a tick pass with nothing due
    }                                                          // skips the table

    if (hasTick) {
      ++ticksDispatched_;
      dispatchLastCycles_ =
          static_cast<uint16_t>(port::cycles16() - passStart - taskCyclesThisPass_);
      if (dispatchLastCycles_ > dispatchMaxCycles_) {
        dispatchMaxCycles_ = dispatchLastCycles_;
      }
      dispatchTotalCycles_ += dispatchLastCycles_;
      // The watchdog is fed only after kWatchdogCleanPasses tick passes in a row in which
      // every released task completed before its next release. A hung task, or misses that
      // recur for the watchdog timeout, reset the MCU.
      if (missedThisPass_) {
        cleanPasses_ = 0;
      } else if (cleanPasses_ < kWatchdogCleanPasses) {
        ++cleanPasses_;
      }
      if (cleanPasses_ == kWatchdogCleanPasses) {
        port::watchdogFeed();
      } else {
        saturatingIncrement(watchdogWithheld_);
      }
      isPassBusy_ = false;
    }
  }
}

uint32_t SchedulerCore::nowTicks() {
  CriticalSection lock;
  return ticks_;
}

TaskStats SchedulerCore::taskStats(uint8_t index) const {
  CriticalSection lock;
  return runtime_[index].stats;
}

KernelStats SchedulerCore::kernelStats() const {
  CriticalSection lock;
  KernelStats s;
  s.ticks = ticks_;
  s.tickOverruns = tickOverruns_;
  s.watchdogWithheld = watchdogWithheld_;
  s.dispatchLastCycles = dispatchLastCycles_;
  s.dispatchMaxCycles = dispatchMaxCycles_;
  s.dispatchTotalCycles = dispatchTotalCycles_;
  s.tickPasses = ticksDispatched_;
  s.idleTotalCycles = idleTotalCycles_;
  s.nowCycles = port::cycles();
  return s;
}

#if !defined(__AVR__)
void SchedulerCore::exchangeGlobals(SchedulerCore*& active, uint32_t& ticks) {
  SchedulerCore* const outgoingActive = active_;
  const uint32_t outgoingTicks = ticks_;
  active_ = active;
  ticks_ = ticks;
  active = outgoingActive;
  ticks = outgoingTicks;
}
#endif

int8_t SchedulerCore::findTask(const char* name) const {
  for (uint8_t i = 0; i < count_; ++i) {
    const char* a = specs_[i].name;
    const char* b = name;
    while (*a != '\0' && *a == *b) {
      ++a;
      ++b;
    }
    if (*a == *b) {
      return static_cast<int8_t>(i);
    }
  }
  return -1;
}

}  // namespace kernel
