// apps/relay/app.hpp — the relay-node firmware as one object over its board: the Address
// Advertiser Transceiver (AAT) and the Data Exchange Transceiver (DET) driven by the relay
// node's logic (relay::RelayNode, docs/relay.md), its configuration in EEPROM, the console (its
// commands and the base-station uplink lines) and the task table. An image makes one
// (apps/relay/main.cpp); the SIL makes one per relay node, each on a native board instance of
// its own. Compiled per board (it includes that board's board.hpp).
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/common/console_service.hpp"
#include "apps/common/eeprom_storage.hpp"
#include "apps/relay/relay_config.hpp"
#include "apps/relay/relay_node.hpp"
#include "apps/relay/uplink.hpp"
#include "board.hpp"
#include "drivers/cc1200/radio_port.hpp"
#include "kernel/scheduler.hpp"
#include "kernel/spsc_ring.hpp"

namespace relay {

class App {
 public:
  /// Uplink lines waiting for the console: at 115200 baud a 208-character line takes 18 ms,
  /// and the DET makes at most one event per received packet (one per ~60 ms from the robot).
  static constexpr uint8_t kUplinkQueue = 8;

  App();

  /// Loads the configuration, brings both radios up, queues the banner and the boot line and
  /// runs the scheduler: for ever on the target, until the virtual clock stops on the host.
  void run();

  /// The radios' GPIO0 interrupt bodies (the board calls them).
  static void onAatInterrupt(void* self);
  static void onDetInterrupt(void* self);

  /// Uplink events that found the queue full (each one also counted in the status line).
  uint16_t uplinkLost() const { return uplinkLost_; }

 private:
  enum TaskIndex : uint8_t { kAatTask, kDetTask, kHeartbeatTask, kConsoleTask, kTaskCount };
  static const kernel::TaskSpec kTasks[kTaskCount];
  using Storage = common::EepromStorage<board::Eeprom>;

  // Task bodies (kernel::TaskFunction: `self` is the App).
  static void aatTask(void* self);
  static void detTask(void* self);
  static void heartbeatTask(void* self);
  static void consoleTask(void* self);

  void advertise();
  void exchange();
  void uplink(const UplinkEvent& event);

  // Console callbacks (`self` is the App).
  static void appendDeviceHealth(void* self, common::TextBuffer& out);
  static void formatDeviceLine(void* self, common::TextBuffer& out, uint8_t index);
  static void onConsoleLine(void* self, char* line, common::TextBuffer& reply);
  static bool nextUplinkLine(void* self, common::TextBuffer& line);

  drivers::RadioPort<board::AatRadio> aat_;
  drivers::RadioPort<board::DetRadio> det_;
  drivers::Cc1200Packet packet_;
  session::Outgoing outgoing_;

  Storage storage_;
  ConfigStore<Storage> store_;
  RelayConfig draft_;  // the console's edits until `relay save`
  RelayNode node_;
  kernel::SpscRing<UplinkEvent, kUplinkQueue> uplinkQueue_;
  uint16_t uplinkLost_ = 0;
  uint16_t transmitErrors_ = 0;  // a reply or advertisement the radio would not send

  kernel::Scheduler<kTaskCount> scheduler_;
  common::ConsoleService consoleService_;
};

/// The image's one App, defined by main.cpp (app.cpp says how the AVR's tasks reach it).
extern App image;

}  // namespace relay
