// tests/unit/kernel/machine_test.cpp — several simulated MCUs in one process (host port Machine):
// each keeps its own clock, tick, watchdog and scheduler, and tasks get their app's context.
// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "kernel/port.hpp"
#include "kernel/port/host/virtual_clock.hpp"
#include "kernel/scheduler.hpp"

namespace {

namespace host = kernel::port::host;
using kernel::port::kCyclesPerTick;

// An "app": its task counts its runs in the object the scheduler was made with.
struct CountingApp {
  uint32_t runs = 0;
  static void countTask(void* self) { ++static_cast<CountingApp*>(self)->runs; }
};

const kernel::TaskSpec kCountingTasks[] = {{"count", &CountingApp::countTask, 1, 0, 100}};

TEST(MachineTest, TasksRunWithTheirSchedulersContext) {
  host::reset();
  CountingApp first;
  CountingApp second;
  kernel::Scheduler<1> a(kCountingTasks, &first);
  kernel::Scheduler<1> b(kCountingTasks, &second);
  a.start();
  for (int i = 0; i < 3; ++i) {
    host::advanceToNextTick();
    a.dispatch();
  }
  EXPECT_EQ(first.runs, 3U);
  EXPECT_EQ(second.runs, 0U) << "one table, two apps: each run reaches its own app";
  (void)b;
}

TEST(MachineTest, EachMachineKeepsItsOwnClockTickAndScheduler) {
  host::reset();
  host::Machine robot;
  host::Machine relay;
  CountingApp robotApp;
  CountingApp relayApp;

  robot.makeCurrent();
  kernel::Scheduler<1> robotScheduler(kCountingTasks, &robotApp);
  robotScheduler.start();
  for (int i = 0; i < 5; ++i) {
    host::advanceToNextTick();
    robotScheduler.dispatch();
  }

  relay.makeCurrent();
  EXPECT_EQ(host::nowCycles(), 0U) << "a new machine starts at its own power-on";
  EXPECT_EQ(kernel::SchedulerCore::active(), nullptr);
  kernel::Scheduler<1> relayScheduler(kCountingTasks, &relayApp);
  relayScheduler.start();
  for (int i = 0; i < 2; ++i) {
    host::advanceToNextTick();
    relayScheduler.dispatch();
  }
  EXPECT_EQ(kernel::SchedulerCore::nowTicks(), 2U);

  robot.makeCurrent();
  EXPECT_EQ(host::nowCycles(), 5U * kCyclesPerTick);
  EXPECT_EQ(kernel::SchedulerCore::active(), &robotScheduler);
  EXPECT_EQ(kernel::SchedulerCore::nowTicks(), 5U);
  host::advanceToNextTick();  // the robot's tick must reach the robot's scheduler only
  robotScheduler.dispatch();
  EXPECT_EQ(robotApp.runs, 6U);
  EXPECT_EQ(relayApp.runs, 2U);
  EXPECT_EQ(robotScheduler.kernelStats().ticks, 6U);
  relay.makeCurrent();  // a machine's objects are used while it is current
  EXPECT_EQ(relayScheduler.kernelStats().ticks, 2U);
}

TEST(MachineTest, WatchdogAndStopAreTheMachines) {
  host::reset();
  host::Machine hung;
  host::Machine healthy;
  hung.makeCurrent();
  kernel::port::watchdogStart(250);
  host::advanceCycles(300ULL * kCyclesPerTick);
  host::requestStop();
  EXPECT_TRUE(host::hasWatchdogExpired());
  healthy.makeCurrent();
  EXPECT_FALSE(host::hasWatchdogExpired());
  EXPECT_FALSE(kernel::port::stopRequested());
  hung.makeCurrent();
  EXPECT_TRUE(kernel::port::stopRequested());
}

TEST(MachineTest, DestroyingTheCurrentMachineReturnsToTheProcesssOwn) {
  host::reset();
  host::advanceCycles(7);
  {
    host::Machine temporary;
    temporary.makeCurrent();
    host::advanceCycles(1000);
    EXPECT_TRUE(temporary.isCurrent());
  }
  EXPECT_EQ(host::nowCycles(), 7U);
}

}  // namespace
