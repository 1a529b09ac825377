// apps/relay/relay_node.cpp — the relay node's radio logic (see relay_node.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/relay/relay_node.hpp"

#include "apps/session/command_auth.hpp"

namespace relay {
namespace {

using session::Packet;
using session::PacketType;

void increment(uint16_t& counter) {
  if (counter != 0xFFFFu) {
    ++counter;
  }
}

UplinkEvent makeEvent(UplinkKind kind, uint32_t nowMs, int8_t rssiDbm) {
  UplinkEvent event = {};
  event.kind = kind;
  event.nowMs = nowMs;
  event.rssiDbm = rssiDbm;
  return event;
}

}  // namespace

void RelayNode::begin(const RelayConfig* config, ConfigStatus status, uint32_t nowMs,
                      UplinkEvent& event) {
  configStatus_ = config == nullptr
                      ? (status == ConfigStatus::Ok ? ConfigStatus::StorageError : status)
                      : checkConfig(*config);
  filter_.reset();
  hasRobotPacket_ = false;
  if (configStatus_ == ConfigStatus::Ok) {
    config_ = *config;
    key_.setKey(config_.key);
    state_ = config_.isInServiceAtBoot ? RelayState::Advertising : RelayState::OutOfService;
    jitterState_ = 0x9E3779B9u ^ config_.rna;  // per-node sequence of periods
  } else {
    config_ = RelayConfig{};
    key_ = session::CmacKey();
    state_ = RelayState::Unconfigured;
  }
  nextAdvertiseMs_ = nowMs;
  event = makeEvent(UplinkKind::Boot, nowMs, 0);
  event.configStatus = configStatus_;
  event.state = static_cast<uint8_t>(state_);
}

void RelayNode::reconfigure(const RelayConfig& config, uint32_t nowMs, UplinkEvent& event) {
  begin(&config, ConfigStatus::Ok, nowMs, event);
  event.kind = UplinkKind::ConfigSaved;
}

bool RelayNode::pollAdvertiser(uint32_t nowMs, Outgoing& out) {
  if (!isServing() || static_cast<int32_t>(nowMs - nextAdvertiseMs_) < 0) {
    return false;
  }
  const bool isExchanging = hasRobotPacket_ && nowMs - lastRobotPacketMs_ < kExchangeHoldMs &&
                            state_ != RelayState::Advertising;
  if (state_ == RelayState::Exchanging && !isExchanging) {
    state_ = RelayState::Advertising;  // the robot went quiet before Done
  }
  jitterState_ = jitterState_ * 1664525u + 1013904223u;  // Numerical Recipes LCG
  const uint32_t jitterMs = (jitterState_ >> 24) % kAdvertiseJitterMs;
  const uint32_t periodMs = isExchanging ? kExchangeAdvertisePeriodMs
                                         : kAdvertisePeriodMs - kAdvertiseJitterMs / 2 + jitterMs;
  nextAdvertiseMs_ = nowMs + periodMs;
  const Packet advertisement = session::makePacket(
      PacketType::Advertisement, config_.rna, session::kBroadcastAddress, advertiseSequence_++);
  out.length = session::encode(advertisement, out.bytes);
  increment(counters_.advertisements);
  return out.length != 0;
}

bool RelayNode::onDetPacket(const uint8_t* bytes, uint8_t length, int8_t rssiDbm, uint32_t nowMs,
                            Outgoing& reply, UplinkEvent& event) {
  event = makeEvent(UplinkKind::None, nowMs, rssiDbm);
  Packet packet;
  const session::DecodeError error = session::decode(bytes, length, packet);
  if (error != session::DecodeError::None) {
    counters_.decode.count(error);
    event.kind = UplinkKind::Rejected;
    event.reason = error;
    return false;
  }
  const PacketType type = packet.header.type;
  if (type == PacketType::Beacon) {
    onBeacon(packet, nowMs, event);
    return false;
  }
  if (type != PacketType::Data && type != PacketType::Done) {
    return false;  // relay-to-robot traffic of another node (or a rogue): not for a DET
  }
  if (!isServing()) {
    increment(counters_.ignored);
    return false;
  }
  if (packet.header.destination != config_.rna) {
    increment(counters_.notForThisNode);
    return false;
  }
  hasRobotPacket_ = true;
  lastRobotPacketMs_ = nowMs;
  if (state_ == RelayState::Advertising) {
    state_ = RelayState::Exchanging;
  }
  return type == PacketType::Data ? onData(packet, reply, event) : onDone(packet, reply, event);
}

bool RelayNode::onData(const Packet& packet, Outgoing& reply, UplinkEvent& event) {
  const session::DuplicateVerdict verdict = filter_.accept(packet.bootId, packet.header.sequence);
  event.bootId = packet.bootId;
  event.sequence = packet.header.sequence;
  if (verdict == session::DuplicateVerdict::StaleBoot) {
    increment(counters_.staleBoot);
    event.kind = UplinkKind::StaleBoot;
    return false;
  }
  if (verdict == session::DuplicateVerdict::New) {
    increment(counters_.delivered);
    event.kind = UplinkKind::Data;
    event.record = packet.record;
  } else {
    increment(counters_.duplicates);
    event.kind = UplinkKind::Duplicate;
  }
  Packet ack = session::makePacket(PacketType::Ack, config_.rna, session::kRobotAddress,
                                   packet.header.sequence);
  ack.bootId = packet.bootId;
  reply.length = session::encode(ack, reply.bytes);
  increment(counters_.acksSent);
  return reply.length != 0;
}

bool RelayNode::onDone(const Packet& packet, Outgoing& reply, UplinkEvent& event) {
  Packet command = session::makePacket(PacketType::Command, config_.rna, session::kRobotAddress,
                                       packet.header.sequence);
  command.counter = session::challengeOf(packet.bootId, packet.header.sequence);
  command.command = config_.command;
  reply.length = session::encodeSignedCommand(key_, command, reply.bytes);
  state_ = RelayState::CommandSent;
  increment(counters_.commandsSent);
  event.kind = UplinkKind::Done;
  event.bootId = packet.bootId;
  event.sequence = packet.header.sequence;
  event.delivered = packet.delivered;
  event.undelivered = packet.undelivered;
  event.counter = command.counter;
  return reply.length != 0;
}

void RelayNode::onBeacon(const Packet& packet, uint32_t nowMs, UplinkEvent& event) {
  event.kind = UplinkKind::Beacon;
  event.bootId = packet.bootId;
  event.sequence = packet.header.sequence;
  event.activity = packet.activity;
  event.lastRna = packet.lastRna;
  event.distanceCm = packet.distanceCm;
  if (state_ != RelayState::CommandSent) {
    return;  // only a robot that has had this node's command can have turned at it
  }
  const bool isHere = packet.lastRna == config_.rna;
  if (isHere && packet.activity == session::RobotActivity::Turned) {
    leaveService(ServiceReason::Turned, nowMs, event);
  } else if (!isHere && packet.lastRna != 0) {
    leaveService(ServiceReason::PassedOn, nowMs, event);
  }
}

void RelayNode::leaveService(ServiceReason reason, uint32_t nowMs, UplinkEvent& event) {
  state_ = RelayState::OutOfService;
  event = makeEvent(UplinkKind::OutOfService, nowMs, event.rssiDbm);
  event.serviceReason = reason;
}

void RelayNode::setInService(bool isInService, uint32_t nowMs, UplinkEvent& event) {
  event = makeEvent(UplinkKind::None, nowMs, 0);
  if (state_ == RelayState::Unconfigured) {
    return;
  }
  if (!isInService) {
    leaveService(ServiceReason::Console, nowMs, event);
    return;
  }
  state_ = RelayState::Advertising;
  hasRobotPacket_ = false;
  nextAdvertiseMs_ = nowMs;
  event.kind = UplinkKind::InService;
  event.serviceReason = ServiceReason::Console;
}

}  // namespace relay
