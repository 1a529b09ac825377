// apps/relay/app.hpp — the relay-node firmware as one object over its board: the Address
// Advertiser Transceiver (AAT) and the Data Exchange Transceiver (DET), the task table and the
// console. An image makes one (apps/relay/main.cpp); the SIL makes one per relay node, each on a
// native board instance of its own. Compiled per board (it includes that board's board.hpp).
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/common/console_service.hpp"
#include "board.hpp"
#include "drivers/cc1200/radio_port.hpp"
#include "kernel/scheduler.hpp"

namespace relay {

class App {
 public:
  App();

  /// Brings both radios up, queues the banner and runs the scheduler: for ever on the target,
  /// until the virtual clock stops on the host.
  void run();

  /// The radios' GPIO0 interrupt bodies (the board calls them).
  static void onAatInterrupt(void* self);
  static void onDetInterrupt(void* self);

 private:
  enum TaskIndex : uint8_t { kAatTask, kDetTask, kHeartbeatTask, kConsoleTask, kTaskCount };
  static const kernel::TaskSpec kTasks[kTaskCount];

  // Task bodies (kernel::TaskFunction: `self` is the App).
  static void aatTask(void* self);
  static void detTask(void* self);
  static void heartbeatTask(void* self);
  static void consoleTask(void* self);

  // Console callbacks (`self` is the App).
  static void appendDeviceHealth(void* self, common::TextBuffer& out);
  static void formatDeviceLine(void* self, common::TextBuffer& out, uint8_t index);

  drivers::RadioPort<board::AatRadio> aat_;
  drivers::RadioPort<board::DetRadio> det_;
  drivers::Cc1200Packet lastPacket_;

  kernel::Scheduler<kTaskCount> scheduler_;
  common::ConsoleService consoleService_;
};

/// The image's one App, defined by main.cpp (app.cpp says how the AVR's tasks reach it).
extern App image;

}  // namespace relay
