// apps/relay/app.cpp — the relay-node firmware's tasks, interrupt bodies and console (app.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/relay/app.hpp"

#include "apps/common/device_health.hpp"
#include "apps/relay/relay_console.hpp"
#include "boards/relay_mega2560/task_budgets.hpp"  // generated from its board.json
#include "kernel/assert.hpp"
#include "kernel/port.hpp"

namespace relay {
namespace {

// On the AVR an image holds exactly one App (main.cpp's `image`): its tasks, interrupt bodies
// and console callbacks reach it at its link-time address, so member accesses are absolute
// (lds/sts) instead of relative to the context pointer, which costs extra instructions for
// every member beyond the 63-byte displacement. A host process may hold several.
#if defined(__AVR__)
App& app(void*) { return image; }
#else
App& app(void* self) { return *static_cast<App*>(self); }
#endif

uint32_t nowMs() { return kernel::SchedulerCore::nowTicks(); }

template <typename Radio>
bool send(Radio& radio, const session::Outgoing& out) {
  return radio.transmit(out.bytes, out.length) == drivers::Cc1200Error::None;
}

}  // namespace

// name, function, period [ticks], offset [ticks], budget [us] (boards/relay_mega2560/board.json)
const kernel::TaskSpec App::kTasks[kTaskCount] = {
    {"aat", &App::aatTask, 10, 2, board::budget::kAatUs},
    {"det", &App::detTask, 10, 7, board::budget::kDetUs},
    {"heartbeat", &App::heartbeatTask, 500, 0, board::budget::kHeartbeatUs},
    {"console", &App::consoleTask, common::ConsoleService::kPeriodTicks, 1,
     board::budget::kConsoleUs},
};

App::App()
    : store_(storage_),
      draft_(),
      scheduler_(kTasks, this),
      consoleService_(&board::consoleWrite, scheduler_, {1, &App::formatDeviceLine},
                      &board::consoleRead, &App::onConsoleLine, &board::consoleInputLost) {
  consoleService_.setAppOutput(&App::nextUplinkLine);
}

void App::run() {
  // A blank or damaged configuration leaves the node silent (Unconfigured: docs/relay.md); the
  // console can set one.
  RelayConfig loaded = {};
  const ConfigStatus status = store_.load(loaded);
  if (status == ConfigStatus::Ok) {
    draft_ = loaded;
  }
  UplinkEvent event = {};
  node_.begin(status == ConfigStatus::Ok ? &loaded : nullptr, status, 0, event);
  if (aat_.start()) {
    board::attachAatInterrupt(&App::onAatInterrupt, this);
    board::enableAatInterrupt();
  }
  if (det_.start()) {
    board::attachDetInterrupt(&App::onDetInterrupt, this);
    board::enableDetInterrupt();
  }
  consoleService_.sendBanner("relay", board::kName, kernel::port::resetFlags(),
                             kernel::lastAssertId(), &App::appendDeviceHealth);
  uplink(event);
  scheduler_.start();
  scheduler_.run();
}

void App::onAatInterrupt(void* self) {
  App& a = app(self);
  a.aat_.onInterrupt();
  a.scheduler_.signal(kAatTask);
}

void App::onDetInterrupt(void* self) {
  App& a = app(self);
  a.det_.onInterrupt();
  a.scheduler_.signal(kDetTask);
}

// ---- Task bodies (inlined into their one caller, the task function below) --------------------
void App::uplink(const UplinkEvent& event) {
  if (event.kind == UplinkKind::None) {
    return;
  }
  if (!uplinkQueue_.push(event) && uplinkLost_ != 0xFFFFU) {
    ++uplinkLost_;  // in the status line: never lost silently
  }
}

// Every 10 ms: the AAT hears nothing meant for it (drained and dropped) and sends the
// advertisement when one is due.
__attribute__((always_inline)) inline void App::advertise() {
  while (aat_.service(packet_)) {
  }
  if (node_.pollAdvertiser(nowMs(), outgoing_) && !send(aat_.radio(), outgoing_) &&
      transmitErrors_ != 0xFFFFU) {
    ++transmitErrors_;
  }
}

// Every 10 ms and at once on a packet: each packet the DET received goes to the node's logic,
// whose ack or command goes back from the DET and whose event goes up the uplink.
__attribute__((always_inline)) inline void App::exchange() {
  while (det_.service(packet_)) {
    UplinkEvent event = {};
    event.kind = UplinkKind::None;
    if (node_.onDetPacket(packet_.payload, packet_.length, packet_.rssiDbm, nowMs(), outgoing_,
                          event) &&
        !send(det_.radio(), outgoing_) && transmitErrors_ != 0xFFFFU) {
      ++transmitErrors_;
    }
    uplink(event);
  }
}

// ---- Task functions (kernel::TaskFunction) ---------------------------------------------------
void App::aatTask(void* self) { app(self).advertise(); }
void App::detTask(void* self) { app(self).exchange(); }
void App::heartbeatTask(void*) { board::StatusLed::toggle(); }
void App::consoleTask(void* self) {
  board::Eeprom::poll();  // a `relay save` in progress: one byte per run
  app(self).consoleService_.run();
}

// ---- Console ---------------------------------------------------------------------------------
void App::appendDeviceHealth(void* self, common::TextBuffer& out) {
  const App& a = app(self);
  common::appendDeviceStatus(out, PN_FLASH_STRING("aat"), a.aat_.status());
  common::appendDeviceStatus(out, PN_FLASH_STRING("det"), a.det_.status());
}

void App::formatDeviceLine(void* self, common::TextBuffer& out, uint8_t) {
  const App& a = app(self);
  const RelayCounters& c = a.node_.counters();
  out.append(PN_FLASH_STRING("devices"));
  appendDeviceHealth(self, out);
  out.appendField(PN_FLASH_STRING("aat_rx"), a.aat_.packetsReceived());
  out.appendField(PN_FLASH_STRING("det_rx"), a.det_.packetsReceived());
  out.appendField(PN_FLASH_STRING("state"), static_cast<uint8_t>(a.node_.state()));
  out.appendField(PN_FLASH_STRING("adverts"), c.advertisements);
  out.appendField(PN_FLASH_STRING("delivered"), c.delivered);
  out.appendField(PN_FLASH_STRING("duplicates"), c.duplicates);
  out.appendField(PN_FLASH_STRING("commands"), c.commandsSent);
  out.appendField(PN_FLASH_STRING("uplink_lost"), a.uplinkLost_);
  out.appendField(PN_FLASH_STRING("tx_errors"), a.transmitErrors_);
}

bool App::nextUplinkLine(void* self, common::TextBuffer& line) {
  App& a = app(self);
  UplinkEvent event = {};
  if (!a.uplinkQueue_.pop(event)) {
    return false;
  }
  formatUplinkLine(event, a.node_.config().rna, line);
  return true;
}

// A console line (the base station or a technician): edits the draft configuration; `relay
// save` writes it and restarts the node on it, `relay service on|off` takes the node in or out.
void App::onConsoleLine(void* self, char* line, common::TextBuffer& reply) {
  App& a = app(self);
  UplinkEvent event = {};
  event.kind = UplinkKind::None;
  switch (runConsoleCommand(line, a.draft_, reply)) {
    case ConsoleAction::Save:
      if (a.store_.save(a.draft_)) {
        a.node_.reconfigure(a.draft_, nowMs(), event);
      } else {
        reply.clear();
        reply.append(PN_FLASH_STRING("error: not saved: the EEPROM is busy, try again"));
      }
      break;
    case ConsoleAction::ServiceOn:
      a.node_.setInService(true, nowMs(), event);
      break;
    case ConsoleAction::ServiceOff:
      a.node_.setInService(false, nowMs(), event);
      break;
    case ConsoleAction::None:
    case ConsoleAction::Show:
    case ConsoleAction::Edited:
      break;
  }
  a.uplink(event);
}

}  // namespace relay
