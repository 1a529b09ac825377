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

SchedulerCore::SchedulerCore(const TaskSpec* specs, TaskRuntime* runtime, uint8_t count)
    : specs_(specs), runtime_(runtime), count_(count) {}

void SchedulerCore::start() {
  PN_ASSERT(1, count_ >= 1 && count_ <= kMaxTasks);
  for (uint8_t i = 0; i < count_; ++i) {
    PN_ASSERT(3, specs_[i].run != nullptr);
    runtime_[i].countdownTicks = specs_[i].offsetTicks;
  }
  ticks_ = 0;
  active_ = this;
  port::watchdogStart(kWatchdogTimeoutMs);
  port::startTick(&tickIsr);
}

void SchedulerCore::run() {
  while (!port::stopRequested()) {
    dispatch();
    const uint8_t interruptState = port::lockInterrupts();
    if (hasPendingWork()) {
      port::restoreInterrupts(interruptState);
    } else {
      // The window ends after the waking interrupt's ISR has returned: the ISR is counted as
      // idle (docs/kernel.md says why and how large that is).
      const uint32_t sleepStart = port::cycles();
      port::sleepUntilInterrupt();
      idleTotalCycles_ += port::cycles() - sleepStart;  // task context only, like its reader
    }
  }
}

void SchedulerCore::onTick() {
  ticks_ = ticks_ + 1;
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
}

bool SchedulerCore::hasPendingWork() const { return ticks_ != ticksDispatched_ || eventMask_ != 0; }

uint16_t SchedulerCore::dispatch() {
  uint16_t taskRuns = 0;
  for (;;) {
    uint32_t ticksNow;
    uint16_t events;
    {
      CriticalSection lock;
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

    const uint32_t passStart = port::cycles();
    isPassLate_ = hasTick && ticksNow - ticksDispatched_ > 1;
    taskCyclesThisPass_ = 0;
    missedThisPass_ = false;
    const uint32_t releaseTick = ticksDispatched_;  // ticks count from 0
    for (uint8_t i = 0; i < count_; ++i) {
      const TaskSpec& spec = specs_[i];
      TaskRuntime& rt = runtime_[i];
      bool isReleased = false;
      if (hasTick && spec.periodTicks != 0) {
        if (rt.countdownTicks == 0) {
          isReleased = true;
          rt.countdownTicks = static_cast<uint16_t>(spec.periodTicks - 1);
        } else {
          --rt.countdownTicks;
        }
      }
      if (isReleased || (events & (1U << i)) != 0) {
        runTask(i, releaseTick, isReleased);
        ++taskRuns;
      }
    }

    if (hasTick) {
      ++ticksDispatched_;
      const uint32_t passCycles = port::cycles() - passStart;
      dispatchLastCycles_ = passCycles - taskCyclesThisPass_;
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

void SchedulerCore::runTask(uint8_t index, uint32_t releaseTick, bool isPeriodicRelease) {
  const TaskSpec& spec = specs_[index];
  TaskStats& stats = runtime_[index].stats;
  const uint32_t begin = port::cycles();
  spec.run();
  const uint32_t elapsed = port::cycles() - begin;
  taskCyclesThisPass_ += elapsed;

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
