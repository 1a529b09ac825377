// apps/session/robot_session.cpp — the robot's side of the radio session (see robot_session.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/session/robot_session.hpp"

namespace session {
namespace {

void increment(uint16_t& counter) {
  if (counter != 0xFFFFu) {
    ++counter;
  }
}

void finishOutgoing(const Packet& packet, Outgoing& out) { out.length = encode(packet, out.bytes); }

}  // namespace

RobotSession::RobotSession(const Key& key, uint16_t bootId)
    : verifier_(key, bootId), slots_(), bootId_(bootId) {}

uint16_t RobotSession::takeSequence() {
  const uint16_t sequence = nextSequence_;
  // 0 is never used: the verifier's floor is challengeOf(bootId, 0). After 65535 packets in one
  // boot the sequence wraps to 1 and commands of this boot older than the wrap would compare
  // newer: not reachable in a mission (a few packets per relay node).
  nextSequence_ = nextSequence_ == 0xFFFFu ? 1 : static_cast<uint16_t>(nextSequence_ + 1);
  return sequence;
}

bool RobotSession::store(const Measurement& measurement) {
  for (uint8_t i = 0; i < kStoreCapacity; ++i) {
    if (!slots_[i].isHeld) {
      slots_[i].record = measurement;
      slots_[i].sequence = takeSequence();
      slots_[i].isHeld = true;
      slots_[i].isTried = false;
      ++heldCount_;
      return true;
    }
  }
  increment(counters_.storeFull);
  return false;
}

void RobotSession::beginExchange(uint16_t rna, uint32_t nowMs) {
  if (state_ == ExchangeState::SendingData || state_ == ExchangeState::AwaitingCommand ||
      !isRelayAddress(rna)) {
    return;
  }
  for (uint8_t i = 0; i < kStoreCapacity; ++i) {
    slots_[i].isTried = false;
  }
  relayRna_ = rna;
  current_ = -1;
  attempts_ = 0;
  sentAtMs_ = nowMs;
  undeliveredInExchange_ = 0;
  deliveredInExchange_ = 0;
  state_ = ExchangeState::SendingData;
}

void RobotSession::finishExchange() {
  verifier_.cancel();
  current_ = -1;
  state_ = ExchangeState::Idle;
}

int8_t RobotSession::nextToSend() const {
  int8_t best = -1;
  for (uint8_t i = 0; i < kStoreCapacity; ++i) {
    if (slots_[i].isHeld && !slots_[i].isTried &&
        (best < 0 || isSerialAfter(slots_[best].sequence, slots_[i].sequence))) {
      best = static_cast<int8_t>(i);
    }
  }
  return best;
}

void RobotSession::sendData(uint8_t slot, uint32_t nowMs, Outgoing& out) {
  Packet packet = makePacket(PacketType::Data, kRobotAddress, relayRna_, slots_[slot].sequence);
  packet.bootId = bootId_;
  packet.record = slots_[slot].record;
  packet.record.flags &= static_cast<uint8_t>((1u << kSensorCount) - 1);
  finishOutgoing(packet, out);
  if (attempts_ != 0) {
    increment(counters_.retransmissions);
  }
  ++attempts_;
  sentAtMs_ = nowMs;
  increment(counters_.dataSent);
}

bool RobotSession::poll(uint32_t nowMs, Outgoing& out) {
  if (state_ == ExchangeState::SendingData) {
    if (current_ >= 0) {
      if (nowMs - sentAtMs_ < kAckTimeoutMs) {
        return false;
      }
      if (attempts_ < kMaxAttempts) {
        sendData(static_cast<uint8_t>(current_), nowMs, out);
        return true;
      }
      slots_[current_].isTried = true;  // kept, reported in undelivered
      increment(counters_.undelivered);
      ++undeliveredInExchange_;
      current_ = -1;
    }
    const int8_t next = nextToSend();
    if (next >= 0) {
      current_ = next;
      attempts_ = 0;
      sendData(static_cast<uint8_t>(next), nowMs, out);
      return true;
    }
    doneSequence_ = takeSequence();
    verifier_.expect(relayRna_, challengeOf(bootId_, doneSequence_));
    attempts_ = 0;
    state_ = ExchangeState::AwaitingCommand;
  }
  if (state_ != ExchangeState::AwaitingCommand) {
    return false;
  }
  if (attempts_ != 0 && nowMs - sentAtMs_ < kAckTimeoutMs) {
    return false;
  }
  if (attempts_ >= kMaxAttempts) {
    verifier_.cancel();
    increment(counters_.commandsLost);
    state_ = ExchangeState::CommandLost;
    return false;
  }
  Packet done = makePacket(PacketType::Done, kRobotAddress, relayRna_, doneSequence_);
  done.bootId = bootId_;
  done.delivered = deliveredInExchange_;
  done.undelivered = heldCount_;
  finishOutgoing(done, out);
  ++attempts_;
  sentAtMs_ = nowMs;
  increment(counters_.doneSent);
  return true;
}

SessionEvent RobotSession::onPacket(const uint8_t* bytes, uint8_t length, int8_t rssiDbm,
                                    uint32_t) {
  Packet packet;
  const DecodeError error = decode(bytes, length, packet);
  if (error != DecodeError::None) {
    counters_.decode.count(error);
    return SessionEvent::None;
  }
  switch (packet.header.type) {
    case PacketType::Advertisement:
      advertisedRna_ = packet.header.source;
      advertisedRssiDbm_ = rssiDbm;
      return SessionEvent::Advertisement;
    case PacketType::Ack:
      if (state_ == ExchangeState::SendingData && current_ >= 0 &&
          packet.header.source == relayRna_ && packet.bootId == bootId_ &&
          packet.header.sequence == slots_[current_].sequence) {
        slots_[current_].isHeld = false;
        --heldCount_;
        ++deliveredInExchange_;
        increment(counters_.delivered);
        current_ = -1;
      } else {
        increment(counters_.staleAcks);
      }
      return SessionEvent::None;
    case PacketType::Command:
      if (verifier_.verify(packet) == CommandVerdict::Accepted) {
        command_ = packet.command;
        state_ = ExchangeState::CommandReceived;
        return SessionEvent::Command;
      }
      return SessionEvent::None;
    default:
      increment(counters_.foreign);
      return SessionEvent::None;
  }
}

bool RobotSession::makeBeacon(RobotActivity activity, uint16_t lastRna, uint16_t distanceCm,
                              Outgoing& out) {
  // Beacons count on their own: a failed robot beaconing for hours must not run the data and
  // challenge sequence towards its wrap.
  Packet beacon =
      makePacket(PacketType::Beacon, kRobotAddress, kBroadcastAddress, beaconSequence_++);
  beacon.bootId = bootId_;
  beacon.activity = activity;
  beacon.lastRna = lastRna;
  beacon.distanceCm = distanceCm;
  finishOutgoing(beacon, out);
  return out.length != 0;
}

}  // namespace session
