// kernel/port/host/port.cpp — host port of the kernel: a virtual clock instead of Timer0 and
// Timer1, a recursive mutex as the interrupt lock, a modelled watchdog; one state per Machine.
// SPDX-License-Identifier: Apache-2.0
#include "kernel/port.hpp"

#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "kernel/port/host/virtual_clock.hpp"
#include "kernel/reset_cause.hpp"
#include "kernel/scheduler.hpp"

namespace kernel {
namespace port {
namespace {

struct HostState {
  // The scheduler's globals while this machine is not current (SchedulerCore::exchangeGlobals).
  SchedulerCore* parkedScheduler = nullptr;
  uint32_t parkedTicks = 0;

  uint64_t cycles = 0;
  uint64_t nextTickCycles = kCyclesPerTick;
  TickHandler tickHandler = nullptr;
  host::IdleHandler idleHandler = &host::advanceToNextTick;
  host::DeviceClock deviceClock = nullptr;
  uint64_t stopAtCycles = 0;
  bool isStopRequested = false;
  bool isWatchdogArmed = false;
  uint64_t watchdogTimeoutCycles = 0;
  uint64_t lastFeedCycles = 0;
  uint32_t watchdogFeeds = 0;
  bool hasWatchdogExpired = false;  // latched: on the target the MCU would have reset
  uint8_t resetFlags = kResetPowerOn;
};

}  // namespace
}  // namespace port
}  // namespace kernel

struct kernel::port::host::Machine::State {
  HostState port;
};

namespace kernel {
namespace port {
namespace {

host::Machine::State processMachine;
host::Machine::State* current = &processMachine;
HostState& state() { return current->port; }

// The scheduler's globals go with the machine: parked in the outgoing one, taken from the next.
void makeCurrentState(host::Machine::State* next) {
  if (next == current) {
    return;
  }
  SchedulerCore* active = next->port.parkedScheduler;
  uint32_t ticks = next->port.parkedTicks;
  SchedulerCore::exchangeGlobals(active, ticks);
  current->port.parkedScheduler = active;
  current->port.parkedTicks = ticks;
  current = next;
}

// Stands for "interrupts disabled": the native board's link thread takes it like an ISR would.
std::recursive_mutex& interruptLock() {
  static std::recursive_mutex lock;
  return lock;
}

}  // namespace

void startTick(TickHandler handler) { state().tickHandler = handler; }

uint32_t cycles() { return static_cast<uint32_t>(state().cycles); }

uint8_t cycleWindow() { return static_cast<uint8_t>(state().cycles >> 16); }

uint8_t lockInterrupts() {
  interruptLock().lock();
  return 0;
}

void restoreInterrupts(uint8_t) { interruptLock().unlock(); }

void sleepUntilInterrupt() {
  interruptLock().unlock();  // "sei"
  state().idleHandler();
}

void delayUs(uint16_t microseconds) {
  host::advanceCycles(static_cast<uint64_t>(microseconds) * (kCyclesPerSecond / 1000000U));
}

bool stopRequested() {
  return state().isStopRequested ||
         (state().stopAtCycles != 0 && state().cycles >= state().stopAtCycles);
}

void watchdogStart(uint16_t timeoutMs) {
  state().isWatchdogArmed = true;
  state().watchdogTimeoutCycles = static_cast<uint64_t>(timeoutMs) * (kCyclesPerSecond / 1000U);
  state().lastFeedCycles = state().cycles;
}

void watchdogFeed() {
  state().hasWatchdogExpired = host::hasWatchdogExpired();
  state().lastFeedCycles = state().cycles;
  ++state().watchdogFeeds;
}

uint8_t resetFlags() { return state().resetFlags; }

// The process ends like the MCU would restart: with a message and exit status 3.
void resetNow() {
  std::fprintf(stderr, "kernel: reset requested at cycle %llu\n",
               static_cast<unsigned long long>(state().cycles));
  std::fflush(nullptr);
  std::exit(3);
}

namespace host {

uint64_t nowCycles() { return state().cycles; }

void advanceCycles(uint64_t delta) {
  const uint64_t target = state().cycles + delta;
  while (state().nextTickCycles <= target) {
    state().cycles = state().nextTickCycles;
    state().nextTickCycles += kCyclesPerTick;
    if (state().deviceClock != nullptr) {
      state().deviceClock();
    }
    if (state().tickHandler != nullptr) {
      std::lock_guard<std::recursive_mutex> inIsr(interruptLock());
      state().tickHandler();
    }
  }
  state().cycles = target;
}

void advanceToNextTick() {
  const uint64_t next = state().cycles - state().cycles % kCyclesPerTick + kCyclesPerTick;
  advanceCycles(next - state().cycles);
}

void setDeviceClock(DeviceClock clock) { state().deviceClock = clock; }

void setIdleHandler(IdleHandler handler) {
  state().idleHandler = handler != nullptr ? handler : &advanceToNextTick;
}

void setStopAtCycles(uint64_t stopCycles) { state().stopAtCycles = stopCycles; }

void requestStop() { state().isStopRequested = true; }

bool isWatchdogArmed() { return state().isWatchdogArmed; }

bool hasWatchdogExpired() {
  const uint64_t sinceFeedCycles = state().cycles - state().lastFeedCycles;
  return state().hasWatchdogExpired ||
         (state().isWatchdogArmed && sinceFeedCycles > state().watchdogTimeoutCycles);
}

uint32_t watchdogFeeds() { return state().watchdogFeeds; }

void setResetFlags(uint8_t flags) { state().resetFlags = flags; }

void reset() {
  // The scheduler's globals belong to the current machine too.
  SchedulerCore* active = nullptr;
  uint32_t ticks = 0;
  SchedulerCore::exchangeGlobals(active, ticks);
  state() = HostState();
}

Machine::Machine() : state_(new State) {}

Machine::~Machine() {
  if (isCurrent()) {
    makeCurrentState(&processMachine);
  }
  delete state_;
}

void Machine::makeCurrent() { makeCurrentState(state_); }

bool Machine::isCurrent() const { return current == state_; }

}  // namespace host
}  // namespace port
}  // namespace kernel
