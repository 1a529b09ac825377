// tests/fuzz/fuzz_frame_codec.cpp — libFuzzer target: the HIL frame codec and segment reassembly
// (drivers/link). The input is a sequence of frames (id, dlc, data, time step) fed to a Receiver
// of either side; every frame that decodes as a message must encode again and round-trip.
// SPDX-License-Identifier: Apache-2.0
#include <cstring>

#include "link/codec.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace protocol = hil::protocol;

namespace {

bool sameFrame(const protocol::Frame& a, const protocol::Frame& b) {
  return a.id == b.id && a.dlc == b.dlc && std::memcmp(a.data, b.data, a.dlc) == 0;
}

// A frame that decodes as a message encodes again without error, and that frame decodes and
// encodes to itself (the codec is a bijection on the frames it produces).
template <typename Type>
void checkRoundTrip(const protocol::Frame& frame) {
  Type message = {};
  if (protocol::decode(frame, message) != protocol::Error::None) {
    return;
  }
  protocol::Frame encoded = {};
  FUZZ_CHECK(protocol::encode(message, encoded) == protocol::Error::None);
  Type again = {};
  FUZZ_CHECK(protocol::decode(encoded, again) == protocol::Error::None);
  protocol::Frame reencoded = {};
  FUZZ_CHECK(protocol::encode(again, reencoded) == protocol::Error::None);
  FUZZ_CHECK(sameFrame(encoded, reencoded));
}

void checkEveryType(const protocol::Frame& frame) {
#define PN_FUZZ_ROUND_TRIP(Type, member, canId, minDlc, maxDlc, sender, comment) \
  checkRoundTrip<protocol::Type>(frame);
#define PN_FUZZ_IGNORE(...)
  PN_HIL_FRAMES(PN_FUZZ_ROUND_TRIP, PN_FUZZ_IGNORE, PN_FUZZ_IGNORE, PN_FUZZ_IGNORE)
#undef PN_FUZZ_ROUND_TRIP
#undef PN_FUZZ_IGNORE
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Input in(data, size);
  const protocol::Node node =
      (in.byte() & 1U) != 0 ? protocol::Node::Rig : protocol::Node::Firmware;
  protocol::Receiver receiver(node, static_cast<uint16_t>(1U + in.byte()));
  uint32_t nowMs = 0;
  while (!in.empty()) {
    protocol::Frame frame = {};
    const uint8_t idLow = in.byte();
    frame.id = static_cast<uint16_t>((static_cast<uint16_t>(in.byte() & 0x07U) << 8) | idLow);
    frame.dlc = static_cast<uint8_t>(in.byte() % (protocol::kMaxDataBytes + 1U));
    in.take(frame.data, frame.dlc);
    nowMs += in.byte() % 32U;
    protocol::Message message = {};
    const protocol::Error error = receiver.accept(frame, nowMs, message);
    if (error == protocol::Error::None && message.kind != protocol::MessageKind::None) {
      FUZZ_CHECK(receiver.packetLengthBytes() <= protocol::kMaxPacketBytes);
    }
    receiver.poll(nowMs);
    checkEveryType(frame);
  }
  FUZZ_CHECK(receiver.errors().total() <= 0xFFFFU);
  return 0;
}
