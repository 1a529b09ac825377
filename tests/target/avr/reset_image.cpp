// tests/target/avr/reset_image.cpp — a robot-board image that makes the MCU reset twice, to prove
// in simavr that the kernel's watchdog catches a hung task and that a failed PN_ASSERT resets
// with its id, and that each next boot reports why:
//   boot 1 (power-on): a task hangs 0.5 s in     -> the unfed watchdog resets the MCU
//   boot 2 (watchdog): PN_ASSERT(900) fails 0.5 s in -> reset through resetNow()
//   boot 3 (watchdog, assert=900): runs normally
// SPDX-License-Identifier: Apache-2.0
#include "apps/common/console_service.hpp"
#include "board.hpp"
#include "kernel/assert.hpp"
#include "kernel/port.hpp"
#include "kernel/reset_cause.hpp"
#include "kernel/scheduler.hpp"

namespace {

constexpr uint16_t kTestAssertId = 900;
uint16_t faultRuns = 0;

void consoleTask(void*);
void faultTask(void*) {
  if (++faultRuns != 50) {
    return;
  }
  const bool isAfterWatchdogReset = (kernel::port::resetFlags() & kernel::kResetWatchdog) != 0;
  if (!isAfterWatchdogReset) {
    for (;;) {
    }
  }
  PN_ASSERT(kTestAssertId, kernel::lastAssertId() == kTestAssertId);
}

const kernel::TaskSpec kTasks[] = {
    {"console", &consoleTask, common::ConsoleService::kPeriodTicks, 1, 900},
    {"fault", &faultTask, 10, 0, 20},
};

kernel::Scheduler<sizeof kTasks / sizeof kTasks[0]> scheduler(kTasks);
common::ConsoleService consoleService(&board::consoleWrite, scheduler);

void consoleTask(void*) { consoleService.run(); }

}  // namespace

int main(int argc, char** argv) {
  board::initialize(argc, argv);
  consoleService.sendBanner("reset-test", board::kName, kernel::port::resetFlags(),
                            kernel::lastAssertId());
  scheduler.start();
  scheduler.run();
  return 0;
}
