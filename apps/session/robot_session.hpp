// apps/session/robot_session.hpp — the robot's side of the radio session: measurements kept
// until a relay node acknowledges them (bounded retries, nothing dropped silently), the
// Done-Transmission / motion command exchange with its verifier, advertisements handed up,
// beacons built.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/session/command_auth.hpp"
#include "apps/session/wire.hpp"

namespace session {

/// Ack (and command) timeout: the worst round trip at the driver's 38.4 kbit/s is a 45-byte
/// data frame on air (9.4 ms), up to one 10-ms task period at the relay node, a 20-byte ack on
/// air (4.2 ms) and one 10-ms task period at the robot: 34 ms; 60 ms leaves one more period of
/// jitter. The longest frame (128 FIFO bytes) is 28 ms, so no reply can still be on its way.
constexpr uint32_t kAckTimeoutMs = 60;
/// Transmissions of one record (and of Done) per exchange. At 30 % loss each way a round trip
/// succeeds with 0.49, so 12 attempts fail with 0.51^12 = 3e-4; the worst exchange of one record
/// is then 12 x 60 ms = 0.72 s, small against the minute the sensors settle.
constexpr uint8_t kMaxAttempts = 12;
/// Records held until acknowledged: a mission's samples between two reachable relay nodes.
constexpr uint8_t kStoreCapacity = 16;

enum class ExchangeState : uint8_t {
  Idle = 0,         ///< no exchange: records are only held
  SendingData,      ///< sending the held records one by one, each until acknowledged
  AwaitingCommand,  ///< sent Done, waiting for the authenticated command
  CommandReceived,  ///< command() holds the accepted command
  CommandLost,      ///< no valid command after kMaxAttempts Done packets: the caller reacts
};

/// What a received packet meant for the caller.
enum class SessionEvent : uint8_t {
  None = 0,       ///< nothing for the caller (an ack, a refused or foreign packet, ...)
  Advertisement,  ///< a relay node's AAT: advertisedRna() and the RSSI given
  Command,        ///< a command was accepted: state() is CommandReceived
};

struct SessionCounters {
  DecodeCounters decode;
  uint16_t dataSent;  ///< data transmissions, retries included
  uint16_t retransmissions;
  uint16_t delivered;    ///< records acknowledged (and dropped from the store)
  uint16_t undelivered;  ///< times a record ran out of attempts in an exchange (kept)
  uint16_t storeFull;    ///< store() refused a record: the store was full
  uint16_t staleAcks;    ///< acks for nothing outstanding (late duplicates)
  uint16_t doneSent;
  uint16_t commandsLost;
  uint16_t foreign;  ///< valid packets not for the robot (data, done, beacon of others)
};

class RobotSession {
 public:
  /// `bootId`: this start's number, one more than the last (kept in EEPROM by the caller).
  RobotSession(const Key& key, uint16_t bootId);

  /// Keeps `measurement` for delivery (it gets the next sequence number). False, and counted in
  /// storeFull, when kStoreCapacity records are held: the caller reports it.
  bool store(const Measurement& measurement);

  /// Starts an exchange with relay node `rna` (stopped under it): every held record is sent,
  /// then Done. Ignored while an exchange runs (finishExchange() first).
  void beginExchange(uint16_t rna, uint32_t nowMs);
  /// Ends the exchange (after the turn, or when giving up); held records stay.
  void finishExchange();

  /// Per radio task run: true with `out` when something must be sent now (a record, a retry,
  /// Done). Call again next run; at most one packet per call.
  bool poll(uint32_t nowMs, Outgoing& out);

  /// Per received packet (the payload after the length byte, good CRC only).
  SessionEvent onPacket(const uint8_t* bytes, uint8_t length, int8_t rssiDbm, uint32_t nowMs);

  /// A position beacon (no ack; the caller decides when: after a turn, when failed).
  bool makeBeacon(RobotActivity activity, uint16_t lastRna, uint16_t distanceCm, Outgoing& out);

  ExchangeState state() const { return state_; }
  /// The accepted command (valid in CommandReceived).
  const MotionCommandBody& command() const { return command_; }
  uint16_t advertisedRna() const { return advertisedRna_; }
  int8_t advertisedRssiDbm() const { return advertisedRssiDbm_; }
  uint8_t heldRecords() const { return heldCount_; }
  /// Records that ran out of attempts in the current or last exchange (still held).
  uint8_t undeliveredInExchange() const { return undeliveredInExchange_; }
  uint8_t deliveredInExchange() const { return deliveredInExchange_; }
  const SessionCounters& counters() const { return counters_; }
  const CommandCounters& commandCounters() const { return verifier_.counters(); }
  uint16_t bootId() const { return bootId_; }

 private:
  struct Slot {
    Measurement record;
    uint16_t sequence;
    bool isHeld;
    bool isTried;  // given up in this exchange
  };
  int8_t nextToSend() const;
  uint16_t takeSequence();
  void sendData(uint8_t slot, uint32_t nowMs, Outgoing& out);

  CommandVerifier verifier_;
  Slot slots_[kStoreCapacity];
  MotionCommandBody command_ = {};
  SessionCounters counters_ = {};
  uint32_t sentAtMs_ = 0;
  uint16_t bootId_;
  uint16_t nextSequence_ = 1;
  uint16_t beaconSequence_ = 0;
  uint16_t relayRna_ = 0;
  uint16_t doneSequence_ = 0;
  uint16_t advertisedRna_ = 0;
  int8_t advertisedRssiDbm_ = 0;
  int8_t current_ = -1;  // slot outstanding, -1 none
  uint8_t attempts_ = 0;
  uint8_t heldCount_ = 0;
  uint8_t undeliveredInExchange_ = 0;
  uint8_t deliveredInExchange_ = 0;
  ExchangeState state_ = ExchangeState::Idle;
};

}  // namespace session
