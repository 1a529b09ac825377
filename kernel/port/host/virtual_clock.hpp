// kernel/port/host/virtual_clock.hpp — controls of the host port: the virtual clock that stands
// in for Timer0/Timer1, the modelled watchdog and the reset flags, per simulated MCU (Machine).
// Host builds only.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

namespace kernel {
namespace port {
namespace host {

/// One simulated MCU: its virtual clock, tick, idle and device-clock handlers, watchdog, reset
/// flags and the scheduler's globals. The process starts on a machine of its own; a process that
/// runs several firmware instances (the SIL: a robot and its relay nodes) makes one Machine per
/// instance and makes it current before it runs that instance's code, or reads its scheduler's
/// figures. Every other function here acts on the current machine.
class Machine {
 public:
  Machine();
  ~Machine();
  Machine(const Machine&) = delete;
  Machine& operator=(const Machine&) = delete;

  /// Makes this the machine the port and the scheduler act on, until another one is made current.
  void makeCurrent();
  bool isCurrent() const;

  struct State;

 private:
  State* state_;
};

/// Virtual CPU cycles since reset() (16 per microsecond, like the target).
uint64_t nowCycles();

/// Moves virtual time forward by `cycles`, running the tick handler for every 1 ms boundary
/// crossed once startTick() has been called, exactly as the timer interrupt would: code that
/// calls this from inside a task models a task that takes that long.
void advanceCycles(uint64_t cycles);

/// Moves virtual time to the next tick boundary (running the tick handler once).
void advanceToNextTick();

/// Called at every millisecond boundary of virtual time, whether or not the tick has started
/// (and before the tick handler): where host devices do what hardware does on its own clock
/// (a fake IMU takes a sample, a radio finishes sending).
using DeviceClock = void (*)();
void setDeviceClock(DeviceClock clock);

/// What sleepUntilInterrupt() does on the host. The default advances to the next tick; a rig
/// in lock-step installs one that waits for the world's next tick instead.
using IdleHandler = void (*)();
void setIdleHandler(IdleHandler handler);

/// run() returns once virtual time reaches `cycles` (0 = never).
void setStopAtCycles(uint64_t cycles);

/// Asks run() to return at its next check.
void requestStop();

/// The modelled watchdog: armed by watchdogStart(), expired once virtual time since the last
/// feed exceeds its timeout; it stays expired (the MCU would have reset) until reset().
bool isWatchdogArmed();
bool hasWatchdogExpired();
uint32_t watchdogFeeds();

/// Reset flags that resetFlags() reports (default: power-on).
void setResetFlags(uint8_t flags);

/// Puts the current machine back to its power-on state (tests call it between cases).
void reset();

}  // namespace host
}  // namespace port
}  // namespace kernel
