// tests/fuzz/fuzz_radio_session.cpp — libFuzzer target: the radio session's decoder, the robot's
// session and the relay node's DET on arbitrary packets, and the relay console on arbitrary lines
// (apps/session, apps/relay). The input is a sequence of records: a selector byte, a length byte
// and that many bytes.
// SPDX-License-Identifier: Apache-2.0
#include <cstring>

#include "apps/common/line_reader.hpp"
#include "apps/common/text_buffer.hpp"
#include "apps/relay/relay_console.hpp"
#include "apps/relay/relay_node.hpp"
#include "apps/relay/uplink.hpp"
#include "apps/session/command_auth.hpp"
#include "apps/session/robot_session.hpp"
#include "apps/session/wire.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace {

const session::Key kKey = {{0x10, 0x32, 0x54, 0x76, 0x98, 0xba, 0xdc, 0xfe, 0x01, 0x23, 0x45, 0x67,
                            0x89, 0xab, 0xcd, 0xef}};

// A packet that decodes encodes to exactly its bytes (the format has one spelling per packet).
void checkRoundTrip(const uint8_t* bytes, uint8_t length) {
  session::Packet packet;
  if (session::decode(bytes, length, packet) != session::DecodeError::None) {
    return;
  }
  uint8_t again[session::kMaxPacketBytes];
  FUZZ_CHECK(session::encode(packet, again) == length);
  FUZZ_CHECK(std::memcmp(bytes, again, length) == 0);
}

void checkOutgoing(const session::Outgoing& out) {
  session::Packet packet;
  FUZZ_CHECK(out.length <= session::kMaxPacketBytes);
  FUZZ_CHECK(session::decode(out.bytes, out.length, packet) == session::DecodeError::None);
}

void checkUplink(const relay::UplinkEvent& event, uint16_t rna) {
  char text[relay::kUplinkLineCapacity];
  common::TextBuffer line(text, sizeof text);
  relay::formatUplinkLine(event, rna, line);
  FUZZ_CHECK(!line.hasOverflowed());
  FUZZ_CHECK(event.kind == relay::UplinkKind::None || std::strncmp(text, "PNU1 ", 5) == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Input in(data, size);
  session::RobotSession robot(kKey, 3);
  relay::RelayNode node;
  relay::RelayConfig config = {};
  config.rna = 7;
  config.command = {3, 0, 90, 90, 356, 12};
  config.key = kKey;
  config.isInServiceAtBoot = true;
  relay::UplinkEvent event;
  node.begin(&config, relay::ConfigStatus::Ok, 0, event);
  relay::RelayConfig draft = config;
  uint32_t nowMs = 0;
  while (!in.empty()) {
    const uint8_t selector = in.byte();
    uint8_t bytes[256] = {};
    const uint8_t length = static_cast<uint8_t>(in.take(bytes, in.byte()));
    nowMs += selector & 0x3F;
    checkRoundTrip(bytes, length);
    session::Outgoing out;
    switch (selector >> 6) {
      case 0: {  // to the robot
        const uint16_t acceptedBefore = robot.commandCounters().accepted;
        robot.onPacket(bytes, length, -60, nowMs);
        if (robot.commandCounters().accepted != acceptedBefore) {
          session::Packet packet;  // only a packet with a valid tag can be accepted
          FUZZ_CHECK(session::decode(bytes, length, packet) == session::DecodeError::None);
          FUZZ_CHECK(session::hasValidTag(kKey, packet));
        }
        break;
      }
      case 1: {  // to the relay node's DET
        session::Outgoing reply;
        if (node.onDetPacket(bytes, length, -60, nowMs, reply, event)) {
          checkOutgoing(reply);
        }
        checkUplink(event, node.config().rna);
        break;
      }
      case 2: {  // both sides' timers
        if (robot.poll(nowMs, out)) {
          checkOutgoing(out);
        }
        if (node.pollAdvertiser(nowMs, out)) {
          checkOutgoing(out);
        }
        if ((selector & 1) != 0) {
          robot.store({nowMs, {1, 2, 3, 4, 5}, 0});
          robot.finishExchange();
          robot.beginExchange(7, nowMs);
        }
        break;
      }
      default: {  // a console line (the reader's limits first)
        common::LineReader reader;
        for (uint8_t i = 0; i < length; ++i) {
          reader.push(bytes[i]);
        }
        if (reader.push('\n') != common::LineReader::Result::Line) {
          break;
        }
        char replyText[128];
        common::TextBuffer reply(replyText, sizeof replyText);
        const relay::ConsoleAction action = relay::runConsoleCommand(reader.line(), draft, reply);
        FUZZ_CHECK(reply.length() > 0 && !reply.hasOverflowed());
        if (action == relay::ConsoleAction::Save) {
          FUZZ_CHECK(relay::checkConfig(draft) == relay::ConfigStatus::Ok);
          node.reconfigure(draft, nowMs, event);
          checkUplink(event, node.config().rna);
        }
        break;
      }
    }
  }
  return 0;
}
