// apps/relay/app.cpp — the relay-node firmware's tasks, interrupt bodies and console (app.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/relay/app.hpp"

#include "apps/common/device_health.hpp"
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
    : scheduler_(kTasks, this),
      consoleService_(&board::consoleWrite, scheduler_, {1, &App::formatDeviceLine}) {}

void App::run() {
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

void App::aatTask(void* self) { app(self).aat_.service(app(self).lastPacket_); }
void App::detTask(void* self) { app(self).det_.service(app(self).lastPacket_); }
void App::heartbeatTask(void*) { board::StatusLed::toggle(); }
void App::consoleTask(void* self) { app(self).consoleService_.run(); }

void App::appendDeviceHealth(void* self, common::TextBuffer& out) {
  const App& a = app(self);
  common::appendDeviceStatus(out, PN_FLASH_STRING("aat"), a.aat_.status());
  common::appendDeviceStatus(out, PN_FLASH_STRING("det"), a.det_.status());
}

void App::formatDeviceLine(void* self, common::TextBuffer& out, uint8_t) {
  const App& a = app(self);
  out.append(PN_FLASH_STRING("devices"));
  appendDeviceHealth(self, out);
  out.appendField(PN_FLASH_STRING("aat_rx"), a.aat_.packetsReceived());
  out.appendField(PN_FLASH_STRING("det_rx"), a.det_.packetsReceived());
}

}  // namespace relay
