// tests/target/avr/session_bench_image.cpp — the radio session's costs in simavr for scripts/bench
// and docs/radio-session.md: Speck64/128 on one block, the CMAC of a motion command with round
// keys on the fly and with the key expanded once (CmacKey), the robot's whole verification of
// one (encode again, CMAC, compare) and a decode, in cycles of Timer1 at 16 MHz.
// SPDX-License-Identifier: Apache-2.0
#include <avr/io.h>

#include "apps/session/command_auth.hpp"
#include "apps/session/speck_cmac.hpp"
#include "apps/session/wire.hpp"

// Cycles of each call including the two TCNT1 reads (about 4 cycles); read back by
// pipenav-simavr --read.
volatile uint16_t pnSpeckBlockCycles = 0;
volatile uint16_t pnCmacCommandCycles = 0;
volatile uint16_t pnVerifyCommandCycles = 0;
volatile uint16_t pnDecodeCommandCycles = 0;
volatile uint16_t pnExpandKeyCycles = 0;            // CmacKey::setKey: round keys and subkeys
volatile uint16_t pnExpandedCmacCommandCycles = 0;  // CmacKey::mac of a command
volatile uint16_t pnExpandedVerifyCommandCycles = 0;
volatile uint8_t pnSessionBenchOk = 0;  // 1 when the Speck vector matched and the tag verified

namespace {

const session::Key kKey = {{0x00, 0x01, 0x02, 0x03, 0x08, 0x09, 0x0a, 0x0b, 0x10, 0x11, 0x12, 0x13,
                            0x18, 0x19, 0x1a, 0x1b}};

}  // namespace

int main() {
  TCCR1A = 0;
  TCCR1B = _BV(CS10);  // Timer1 at the CPU clock
  uint8_t block[8] = {0x2d, 0x43, 0x75, 0x74, 0x74, 0x65, 0x72, 0x3b};
  uint16_t start = TCNT1;
  session::speckEncrypt(kKey, block);
  pnSpeckBlockCycles = static_cast<uint16_t>(TCNT1 - start);
  const bool isVectorOk = block[0] == 0x8b && block[7] == 0x8c;

  session::Packet command =
      session::makePacket(session::PacketType::Command, 7, session::kRobotAddress, 12);
  command.counter = session::challengeOf(3, 12);
  command.command = {3, 0, 90, 90, 356, 12};
  uint8_t bytes[session::kMaxPacketBytes];
  session::encodeSignedCommand(kKey, command, bytes);
  uint8_t tag[session::kTagBytes];
  start = TCNT1;
  session::cmac(kKey, bytes, session::kCommandAuthenticatedBytes, tag);
  pnCmacCommandCycles = static_cast<uint16_t>(TCNT1 - start);

  session::Packet decoded;
  start = TCNT1;
  const session::DecodeError error = session::decode(bytes, session::kCommandBytes, decoded);
  pnDecodeCommandCycles = static_cast<uint16_t>(TCNT1 - start);
  start = TCNT1;
  const bool isTagOk = session::hasValidTag(kKey, decoded);
  pnVerifyCommandCycles = static_cast<uint16_t>(TCNT1 - start);

  session::CmacKey expanded;
  start = TCNT1;
  expanded.setKey(kKey);
  pnExpandKeyCycles = static_cast<uint16_t>(TCNT1 - start);
  uint8_t expandedTag[session::kTagBytes];
  start = TCNT1;
  expanded.mac(bytes, session::kCommandAuthenticatedBytes, expandedTag);
  pnExpandedCmacCommandCycles = static_cast<uint16_t>(TCNT1 - start);
  start = TCNT1;
  const bool isExpandedTagOk = session::hasValidTag(expanded, decoded);
  pnExpandedVerifyCommandCycles = static_cast<uint16_t>(TCNT1 - start);
  pnSessionBenchOk = isVectorOk && isTagOk && isExpandedTagOk &&
                             session::isSameTag(tag, expandedTag) &&
                             error == session::DecodeError::None
                         ? 1
                         : 0;
  for (;;) {
  }
}
