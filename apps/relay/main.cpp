// apps/relay/main.cpp — composition root of the relay-node firmware: board + both radios +
// kernel + tasks. The Address Advertiser Transceiver (AAT) and the Data Exchange Transceiver
// (DET) are brought up and serviced; the advertiser and exchange logic come with the relay app.
// SPDX-License-Identifier: Apache-2.0
#include "apps/common/console_service.hpp"
#include "apps/common/device_health.hpp"
#include "board.hpp"
#include "boards/relay_mega2560/task_budgets.hpp"  // generated from its board.json
#include "drivers/cc1200/radio_port.hpp"
#include "kernel/assert.hpp"
#include "kernel/port.hpp"
#include "kernel/scheduler.hpp"

namespace {

drivers::RadioPort<board::AatRadio> aat;
drivers::RadioPort<board::DetRadio> det;
drivers::Cc1200Packet lastPacket;

void aatTask() { aat.service(lastPacket); }
void detTask() { det.service(lastPacket); }
void heartbeatTask() { board::StatusLed::toggle(); }
void consoleTask();

enum TaskIndex : uint8_t { kAatTask, kDetTask, kHeartbeatTask, kConsoleTask };

// name, function, period [ticks], offset [ticks], budget [us] (boards/relay_mega2560/board.json)
const kernel::TaskSpec kTasks[] = {
    {"aat", &aatTask, 10, 2, board::budget::kAatUs},
    {"det", &detTask, 10, 7, board::budget::kDetUs},
    {"heartbeat", &heartbeatTask, 500, 0, board::budget::kHeartbeatUs},
    {"console", &consoleTask, common::ConsoleService::kPeriodTicks, 1, board::budget::kConsoleUs},
};

kernel::Scheduler<sizeof kTasks / sizeof kTasks[0]> scheduler(kTasks);

void onAatInterrupt() {
  aat.onInterrupt();
  scheduler.signal(kAatTask);
}
void onDetInterrupt() {
  det.onInterrupt();
  scheduler.signal(kDetTask);
}

void appendDeviceHealth(common::TextBuffer& out) {
  common::appendDeviceStatus(out, PN_FLASH_STRING("aat"), aat.status());
  common::appendDeviceStatus(out, PN_FLASH_STRING("det"), det.status());
}

void formatDeviceLine(common::TextBuffer& out, uint8_t) {
  out.append(PN_FLASH_STRING("devices"));
  appendDeviceHealth(out);
  out.appendField(PN_FLASH_STRING("aat_rx"), aat.packetsReceived());
  out.appendField(PN_FLASH_STRING("det_rx"), det.packetsReceived());
}

common::ConsoleService consoleService(&board::consoleWrite, scheduler, {1, &formatDeviceLine});

void consoleTask() { consoleService.run(); }

}  // namespace

PN_BOARD_AAT_ISR(onAatInterrupt)
PN_BOARD_DET_ISR(onDetInterrupt)

int main(int argc, char** argv) {
  board::initialize(argc, argv);
  if (aat.start()) {
    board::enableAatInterrupt();
  }
  if (det.start()) {
    board::enableDetInterrupt();
  }
  consoleService.sendBanner("relay", board::kName, kernel::port::resetFlags(),
                            kernel::lastAssertId(), &appendDeviceHealth);
  scheduler.start();
  scheduler.run();
  return 0;
}
