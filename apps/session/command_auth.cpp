// apps/session/command_auth.cpp — signing and verifying motion commands (see command_auth.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/session/command_auth.hpp"

namespace session {
namespace {

void increment(uint16_t& counter) {
  if (counter != 0xFFFFu) {
    ++counter;
  }
}

bool isSameBody(const MotionCommandBody& a, const MotionCommandBody& b) {
  return a.phase == b.phase && a.speedMmps == b.speedMmps && a.turnAngleDeg == b.turnAngleDeg &&
         a.turnAzimuthDeg == b.turnAzimuthDeg && a.pipeDiameterMm == b.pipeDiameterMm &&
         a.turnRadiusEighthD == b.turnRadiusEighthD;
}

}  // namespace

uint8_t encodeSignedCommand(const Key& key, Packet& command, uint8_t* out) {
  return encodeSignedCommand(CmacKey(key), command, out);
}

bool hasValidTag(const Key& key, const Packet& command) {
  return hasValidTag(CmacKey(key), command);
}

uint8_t encodeSignedCommand(const CmacKey& key, Packet& command, uint8_t* out) {
  if (command.header.type != PacketType::Command) {
    return 0;
  }
  const uint8_t length = encode(command, out);
  if (length != kCommandBytes) {
    return 0;
  }
  key.mac(out, kCommandAuthenticatedBytes, command.tag);
  for (uint8_t i = 0; i < kTagBytes; ++i) {
    out[kCommandAuthenticatedBytes + i] = command.tag[i];
  }
  return length;
}

bool hasValidTag(const CmacKey& key, const Packet& command) {
  uint8_t bytes[kMaxPacketBytes];
  if (command.header.type != PacketType::Command || encode(command, bytes) != kCommandBytes) {
    return false;
  }
  uint8_t expected[kTagBytes];
  key.mac(bytes, kCommandAuthenticatedBytes, expected);
  return isSameTag(expected, command.tag);
}

uint16_t CommandCounters::refused() const {
  const uint32_t sum = static_cast<uint32_t>(forged) + altered + replayed + unsolicited;
  return sum > 0xFFFFu ? 0xFFFFu : static_cast<uint16_t>(sum);
}

CommandVerifier::CommandVerifier(const Key& key, uint16_t bootId)
    : key_(key), lastAccepted_(challengeOf(bootId, 0)) {}

void CommandVerifier::expect(uint16_t rna, uint32_t challenge) {
  expectedRna_ = rna;
  challenge_ = challenge;
  isWaiting_ = true;
}

CommandVerdict CommandVerifier::verify(const Packet& command) {
  const uint16_t source = command.header.source;
  if (!hasValidTag(key_, command)) {
    if (isWaiting_ && source == expectedRna_ && command.counter == challenge_) {
      increment(counters_.altered);
      return CommandVerdict::Altered;
    }
    increment(counters_.forged);
    return CommandVerdict::Forged;
  }
  if (hasAccepted_ && command.counter == lastAccepted_ && source == lastAcceptedRna_ &&
      isSameBody(command.command, lastAcceptedBody_)) {
    increment(counters_.duplicates);
    return CommandVerdict::Duplicate;
  }
  if (command.counter <= lastAccepted_) {
    increment(counters_.replayed);
    return CommandVerdict::Replayed;
  }
  if (!isWaiting_ || source != expectedRna_ || command.counter != challenge_) {
    increment(counters_.unsolicited);
    return CommandVerdict::Unsolicited;
  }
  lastAccepted_ = command.counter;
  lastAcceptedRna_ = source;
  lastAcceptedBody_ = command.command;
  hasAccepted_ = true;
  isWaiting_ = false;
  increment(counters_.accepted);
  return CommandVerdict::Accepted;
}

}  // namespace session
