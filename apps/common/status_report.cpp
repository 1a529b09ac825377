// apps/common/status_report.cpp — banner and kernel status lines (see status_report.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/common/status_report.hpp"

#include "kernel/port.hpp"
#include "kernel/reset_cause.hpp"
#include "kernel/stack.hpp"

namespace common {

namespace {
constexpr uint32_t kCyclesPerUs = kernel::port::kCyclesPerSecond / 1000000UL;

// " key=12.3" from tenths of a percent: the digits with a point before the last one (no
// division: a 16-bit one is ~200 cycles on the AVR, and a cpu line has ten).
void appendTenthsField(TextBuffer& out, kernel::FlashString key, uint16_t tenths) {
  char storage[8];
  TextBuffer digits(storage, sizeof storage);
  digits.appendUnsigned(tenths);
  const uint8_t last = static_cast<uint8_t>(digits.length() - 1U);
  out.append(' ').append(key).append('=');
  if (last == 0) {
    out.append('0');
  }
  for (uint8_t i = 0; i < last; ++i) {
    out.append(storage[i]);
  }
  out.append('.').append(storage[last]);
}

}  // namespace

void formatBanner(TextBuffer& out, const char* app, const char* board, uint8_t resetFlags,
                  uint16_t lastAssertId) {
  char cause[40];
  kernel::formatResetCause(resetFlags, cause, sizeof cause);
  out.append(PN_FLASH_STRING("pipenav "))
      .append(app)
      .append(PN_FLASH_STRING(" board="))
      .append(board);
  out.append(PN_FLASH_STRING(" fw="))
      .append(PN_FLASH_STRING(PIPENAV_FW_VERSION))
      .append(PN_FLASH_STRING(" reset="))
      .append(cause);
  out.appendField(PN_FLASH_STRING("assert"), lastAssertId);
}

void StatusReport::begin() {
  if (hasMore()) {
    ++restarted_;
  }
  nextLine_ = 0;
  takeCpuSnapshot();
}

// Runs in task context, where no other task is part-way through a run and no sleep is in
// progress. Differences are modulo 2^32, exact for report periods under 268 s.
void StatusReport::takeCpuSnapshot() {
  const kernel::KernelStats k = scheduler_.kernelStats();
  periodCycles_ = k.nowCycles - previousNowCycles_;
  // cycles * 1000 must fit 32 bits: both sides of the ratio lose the same low bits (2 for a
  // 1-s period), which keeps tenths() monotonic and superadditive.
  periodShift_ = 0;
  while ((periodCycles_ >> periodShift_) > UINT32_MAX / 1000U) {
    ++periodShift_;
  }
  const uint32_t idleCycles = k.idleTotalCycles - previousIdleCycles_;
  idleTenths_ = tenths(idleCycles);
  dispatchTenths_ = tenths(k.dispatchTotalCycles - previousDispatchCycles_);
  previousNowCycles_ = k.nowCycles;
  previousIdleCycles_ = k.idleTotalCycles;
  previousDispatchCycles_ = k.dispatchTotalCycles;
  uint32_t tasksCycles = 0;
  for (uint8_t i = 0; i < scheduler_.taskCount(); ++i) {
    const uint32_t total = scheduler_.taskStats(i).totalCycles;
    taskCycles_[i] = total - previousTaskCycles_[i];
    previousTaskCycles_[i] = total;
    tasksCycles += taskCycles_[i];
  }
  tasksTenths_ = tenths(tasksCycles);
}

// Rounded down, so that shares of disjoint times never add up to more than their union's, and
// busy = 1000 - idle is the busy share rounded up.
uint16_t StatusReport::tenths(uint32_t cycles) const {
  const uint32_t period = periodCycles_ >> periodShift_;
  const uint32_t part = cycles >> periodShift_;
  if (period == 0) {
    return 0;
  }
  if (part >= period) {
    return 1000U;
  }
  return static_cast<uint16_t>(part * 1000U / period);
}

void StatusReport::formatCpuLine(TextBuffer& out) const {
  const uint16_t busyTenths = static_cast<uint16_t>(1000U - idleTenths_);
  const uint16_t accounted = static_cast<uint16_t>(tasksTenths_ + dispatchTenths_);
  out.append(PN_FLASH_STRING("cpu"));
  out.appendField(PN_FLASH_STRING("period_ms"),
                  periodCycles_ / (kernel::port::kCyclesPerSecond / 1000UL));
  appendTenthsField(out, PN_FLASH_STRING("busy_pct"), busyTenths);
  appendTenthsField(out, PN_FLASH_STRING("idle_pct"), idleTenths_);
  appendTenthsField(out, PN_FLASH_STRING("tasks_pct"), tasksTenths_);
  appendTenthsField(out, PN_FLASH_STRING("dispatch_pct"), dispatchTenths_);
  appendTenthsField(out, PN_FLASH_STRING("other_pct"),
                    accounted < busyTenths ? static_cast<uint16_t>(busyTenths - accounted) : 0U);
}

void StatusReport::formatNext(TextBuffer& out) {
  if (nextLine_ == 0) {
    const kernel::KernelStats k = scheduler_.kernelStats();
    out.append(PN_FLASH_STRING("kernel"));
    out.appendField(PN_FLASH_STRING("ticks"), k.ticks);
    out.appendField(PN_FLASH_STRING("tick_overruns"), k.tickOverruns);
    out.appendField(PN_FLASH_STRING("wdt_withheld"), k.watchdogWithheld);
    if (kernel::stack::isMeasured()) {
      out.appendField(PN_FLASH_STRING("stack_free"), kernel::stack::unusedBytes());
      out.appendField(PN_FLASH_STRING("stack_painted"), kernel::stack::paintedBytes());
    } else {
      out.append(PN_FLASH_STRING(" stack=unmeasured"));
    }
  } else if (nextLine_ == 1) {
    const kernel::KernelStats k = scheduler_.kernelStats();
    out.append(PN_FLASH_STRING("dispatch"));
    out.appendField(PN_FLASH_STRING("passes"), k.tickPasses);
    out.appendField(PN_FLASH_STRING("last_cyc"), k.dispatchLastCycles);
    out.appendField(PN_FLASH_STRING("max_cyc"), k.dispatchMaxCycles);
    out.appendField(PN_FLASH_STRING("mean_cyc"),
                    k.tickPasses == 0 ? 0 : k.dispatchTotalCycles / k.tickPasses);
    appendTenthsField(out, PN_FLASH_STRING("cpu_pct"), dispatchTenths_);
  } else if (nextLine_ < kFirstTaskLine + scheduler_.taskCount()) {
    const uint8_t index = static_cast<uint8_t>(nextLine_ - kFirstTaskLine);
    const kernel::TaskSpec& spec = scheduler_.task(index);
    const kernel::TaskStats s = scheduler_.taskStats(index);
    out.append(PN_FLASH_STRING("task ")).append(spec.name);
    out.appendField(PN_FLASH_STRING("runs"), s.runs);
    out.appendField(PN_FLASH_STRING("last_us"), s.lastCycles / kCyclesPerUs);
    out.appendField(PN_FLASH_STRING("max_us"), s.maxCycles / kCyclesPerUs);
    out.appendField(PN_FLASH_STRING("budget_us"), spec.budgetUs);
    out.appendField(PN_FLASH_STRING("budget_overruns"), s.budgetOverruns);
    out.appendField(PN_FLASH_STRING("deadline_misses"), s.deadlineMisses);
    appendTenthsField(out, PN_FLASH_STRING("cpu_pct"), tenths(taskCycles_[index]));
  } else if (nextLine_ == cpuLine()) {
    formatCpuLine(out);
  } else if (nextLine_ < lineCount()) {
    appLines_.format(scheduler_.context(), out, static_cast<uint8_t>(nextLine_ - cpuLine() - 1U));
  } else {
    return;
  }
  ++nextLine_;
}

}  // namespace common
