// apps/session/command_auth.hpp — authenticated motion commands: the relay node signs its answer
// to the robot's challenge, the robot verifies it and counts every refusal by kind.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/session/speck_cmac.hpp"
#include "apps/session/wire.hpp"

namespace session {

/// The challenge a Done packet carries implicitly: its boot number and sequence number. It grows
/// monotonically over the robot's life as long as the boot number does (the robot keeps it in
/// EEPROM and increments it at every start).
inline uint32_t challengeOf(uint16_t bootId, uint16_t sequence) {
  return (static_cast<uint32_t>(bootId) << 16) | sequence;
}

/// Encodes a Command packet with its CMAC tag filled in. Returns the length (kCommandBytes), or
/// 0 when a field is out of range.
uint8_t encodeSignedCommand(const CmacKey& key, Packet& command, uint8_t* out);
/// The same with the key expanded on the stack for this call (tests, tools).
uint8_t encodeSignedCommand(const Key& key, Packet& command, uint8_t* out);

/// True when a decoded Command packet's tag is the CMAC of its first 20 bytes under `key`.
bool hasValidTag(const CmacKey& key, const Packet& command);
bool hasValidTag(const Key& key, const Packet& command);

enum class CommandVerdict : uint8_t {
  Accepted = 0,  ///< the answer to the challenge in force: take it
  Duplicate,     ///< the accepted command again (the relay answered a repeated Done): ignore
  Forged,        ///< bad tag, and not an answer to the challenge in force
  Altered,       ///< bad tag on what claims to answer the challenge in force (changed in flight)
  Replayed,      ///< good tag, but a counter at or below the last accepted one
  Unsolicited,   ///< good tag, newer counter, but not the challenge in force or not its node
};

/// Refusals and acceptances, saturating at 65535.
struct CommandCounters {
  uint16_t accepted;
  uint16_t duplicates;
  uint16_t forged;
  uint16_t altered;
  uint16_t replayed;
  uint16_t unsolicited;
  uint16_t refused() const;
};

/// The robot's side. A cryptographic check cannot tell a forged tag from an altered one; the
/// split is by context: a bad tag on a packet that names the node and challenge the robot waits
/// for is counted as altered, any other bad tag as forged. Both are refused.
class CommandVerifier {
 public:
  /// `bootId`: this boot's number; every counter from an earlier boot is then a replay.
  CommandVerifier(const Key& key, uint16_t bootId);

  /// Waits for the command from relay node `rna` that answers `challenge`.
  void expect(uint16_t rna, uint32_t challenge);
  /// Stops waiting (the exchange was given up).
  void cancel() { isWaiting_ = false; }

  /// Judges a decoded Command packet and counts the verdict.
  CommandVerdict verify(const Packet& command);

  const CommandCounters& counters() const { return counters_; }
  uint32_t lastAcceptedCounter() const { return lastAccepted_; }

 private:
  CmacKey key_;
  uint32_t lastAccepted_;
  uint32_t challenge_ = 0;
  uint16_t expectedRna_ = 0;
  uint16_t lastAcceptedRna_ = 0;
  bool isWaiting_ = false;
  bool hasAccepted_ = false;
  MotionCommandBody lastAcceptedBody_ = {};
  CommandCounters counters_ = {};
};

}  // namespace session
