// tests/compile/relay_avr.cpp — the relay node's logic with its EEPROM storage over avr::Eeprom,
// and the robot's session, must build and link with avr-g++ (until relay::App and robot::App
// use them).
// SPDX-License-Identifier: Apache-2.0
#include "apps/common/eeprom_storage.hpp"
#include "apps/common/text_buffer.hpp"
#include "apps/relay/relay_config.hpp"
#include "apps/relay/relay_console.hpp"
#include "apps/relay/relay_node.hpp"
#include "apps/relay/uplink.hpp"
#include "apps/session/boot_counter.hpp"
#include "apps/session/robot_session.hpp"
#include "drivers/avr/eeprom.hpp"

namespace {

common::EepromStorage<avr::Eeprom> storage;
relay::ConfigStore<common::EepromStorage<avr::Eeprom>> store(storage);
relay::RelayNode node;
relay::RelayConfig draft;
const session::Key kKey = {{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16}};
session::RobotSession robot(kKey, 1);
volatile uint8_t sink;

void uplink(const relay::UplinkEvent& event) {
  char text[relay::kUplinkLineCapacity];
  common::TextBuffer line(text, sizeof text);
  relay::formatUplinkLine(event, node.config().rna, line);
  sink = static_cast<uint8_t>(line.length());
}

}  // namespace

int main() {
  session::BootCounter<common::EepromStorage<avr::Eeprom>> bootCounter(storage, 0x0100);
  uint16_t bootId = 0;
  sink = static_cast<uint8_t>(bootCounter.advance(bootId));
  relay::RelayConfig config;
  const relay::ConfigStatus status = store.load(config);
  relay::UplinkEvent event;
  node.begin(status == relay::ConfigStatus::Ok ? &config : nullptr, status, 0, event);
  uplink(event);
  char command[] = "relay rna 3";
  char reply[64];
  common::TextBuffer replyText(reply, sizeof reply);
  if (relay::runConsoleCommand(command, draft, replyText) == relay::ConsoleAction::Save) {
    store.save(draft);
  }
  robot.beginExchange(3, 0);
  for (uint32_t t = 0;; t += 10) {
    avr::Eeprom::poll();
    session::Outgoing out;
    if (node.pollAdvertiser(t, out)) {
      robot.onPacket(out.bytes, out.length, -60, t);
    }
    if (robot.poll(t, out)) {
      session::Outgoing answer;
      if (node.onDetPacket(out.bytes, out.length, -60, t, answer, event)) {
        robot.onPacket(answer.bytes, answer.length, -60, t);
      }
      uplink(event);
    }
  }
}
