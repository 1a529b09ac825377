// apps/session/wire.cpp — the radio session's packet codec (see wire.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/session/wire.hpp"

namespace session {
namespace {

uint16_t load16(const uint8_t* bytes) {
  return static_cast<uint16_t>(bytes[0] | (static_cast<uint16_t>(bytes[1]) << 8));
}

uint32_t load32(const uint8_t* bytes) {
  return static_cast<uint32_t>(load16(bytes)) | (static_cast<uint32_t>(load16(bytes + 2)) << 16);
}

uint8_t* store16(uint16_t value, uint8_t* out) {
  out[0] = static_cast<uint8_t>(value);
  out[1] = static_cast<uint8_t>(value >> 8);
  return out + 2;
}

uint8_t* store32(uint32_t value, uint8_t* out) {
  store16(static_cast<uint16_t>(value), out);
  return store16(static_cast<uint16_t>(value >> 16), out + 2);
}

uint8_t lengthOf(PacketType type) {
  switch (type) {
    case PacketType::Advertisement:
      return kAdvertisementBytes;
    case PacketType::Data:
      return kDataBytes;
    case PacketType::Ack:
      return kAckBytes;
    case PacketType::Done:
      return kDoneBytes;
    case PacketType::Command:
      return kCommandBytes;
    case PacketType::Beacon:
      return kBeaconBytes;
  }
  return 0;
}

bool isKnownType(uint8_t type) {
  return type >= static_cast<uint8_t>(PacketType::Advertisement) &&
         type <= static_cast<uint8_t>(PacketType::Beacon);
}

// Who may send a type to whom: relay nodes send to the robot or to everyone, the robot to a
// relay node or to everyone.
bool hasValidAddresses(const Header& header) {
  switch (header.type) {
    case PacketType::Advertisement:
      return isRelayAddress(header.source) && header.destination == kBroadcastAddress;
    case PacketType::Data:
    case PacketType::Done:
      return header.source == kRobotAddress && isRelayAddress(header.destination);
    case PacketType::Ack:
    case PacketType::Command:
      return isRelayAddress(header.source) && header.destination == kRobotAddress;
    case PacketType::Beacon:
      return header.source == kRobotAddress && header.destination == kBroadcastAddress;
  }
  return false;
}

bool hasValidFields(const Packet& packet) {
  switch (packet.header.type) {
    case PacketType::Data:
      return (packet.record.flags >> kSensorCount) == 0;
    case PacketType::Command:
      return isCommandInRange(packet.command);
    case PacketType::Beacon:
      return static_cast<uint8_t>(packet.activity) < kRobotActivityCount &&
             packet.lastRna != kBroadcastAddress;
    default:
      return true;
  }
}

const uint8_t* loadCommandBody(const uint8_t* in, MotionCommandBody& command) {
  command.phase = in[0];
  command.speedMmps = static_cast<int16_t>(load16(in + 1));
  command.turnAngleDeg = in[3];
  command.turnAzimuthDeg = static_cast<int16_t>(load16(in + 4));
  command.pipeDiameterMm = load16(in + 6);
  command.turnRadiusEighthD = in[8];
  return in + kCommandBodyBytes;
}

uint8_t* storeCommandBody(const MotionCommandBody& command, uint8_t* out) {
  out[0] = command.phase;
  store16(static_cast<uint16_t>(command.speedMmps), out + 1);
  out[3] = command.turnAngleDeg;
  store16(static_cast<uint16_t>(command.turnAzimuthDeg), out + 4);
  store16(command.pipeDiameterMm, out + 6);
  out[8] = command.turnRadiusEighthD;
  return out + kCommandBodyBytes;
}

}  // namespace

bool isCommandInRange(const MotionCommandBody& command) {
  return command.phase <= 3 && command.speedMmps >= -1500 && command.speedMmps <= 1500 &&
         command.turnAngleDeg <= 180 && command.turnAzimuthDeg >= -180 &&
         command.turnAzimuthDeg <= 180 && command.pipeDiameterMm <= 1023 &&
         command.turnRadiusEighthD <= 63;
}

uint16_t DecodeCounters::total() const {
  uint32_t sum = 0;
  for (uint8_t i = 1; i < kDecodeErrorCount; ++i) {
    sum += byReason[i];
  }
  return sum > 0xFFFFu ? 0xFFFFu : static_cast<uint16_t>(sum);
}

void DecodeCounters::count(DecodeError error) {
  uint16_t& counter = byReason[static_cast<uint8_t>(error)];
  if (counter != 0xFFFFu) {
    ++counter;
  }
}

Packet makePacket(PacketType type, uint16_t source, uint16_t destination, uint16_t sequence) {
  Packet packet = {};
  packet.header = {type, source, destination, sequence};
  return packet;
}

DecodeError decode(const uint8_t* bytes, uint8_t length, Packet& out) {
  if (length < kHeaderBytes) {
    return DecodeError::TooShort;
  }
  if ((bytes[0] >> 4) != kWireVersion) {
    return DecodeError::BadVersion;
  }
  const uint8_t type = bytes[0] & 0x0F;
  if (!isKnownType(type)) {
    return DecodeError::UnknownType;
  }
  out = makePacket(static_cast<PacketType>(type), load16(bytes + 1), load16(bytes + 3),
                   load16(bytes + 5));
  if (length != lengthOf(out.header.type)) {
    return DecodeError::WrongLength;
  }
  if (!hasValidAddresses(out.header)) {
    return DecodeError::BadAddress;
  }
  const uint8_t* in = bytes + kHeaderBytes;
  switch (out.header.type) {
    case PacketType::Advertisement:
      break;
    case PacketType::Data:
      out.bootId = load16(in);
      out.record.takenMs = load32(in + 2);
      for (uint8_t i = 0; i < kSensorCount; ++i) {
        out.record.values[i] = static_cast<int32_t>(load32(in + 6 + 4 * i));
      }
      out.record.flags = in[6 + 4 * kSensorCount];
      break;
    case PacketType::Ack:
      out.bootId = load16(in);
      break;
    case PacketType::Done:
      out.bootId = load16(in);
      out.delivered = in[2];
      out.undelivered = in[3];
      break;
    case PacketType::Command:
      out.counter = load32(in);
      in = loadCommandBody(in + 4, out.command);
      for (uint8_t i = 0; i < kTagBytes; ++i) {
        out.tag[i] = in[i];
      }
      break;
    case PacketType::Beacon:
      out.bootId = load16(in);
      out.activity = static_cast<RobotActivity>(in[2]);
      out.lastRna = load16(in + 3);
      out.distanceCm = load16(in + 5);
      break;
  }
  return hasValidFields(out) ? DecodeError::None : DecodeError::FieldRange;
}

uint8_t encode(const Packet& packet, uint8_t* out) {
  if (!hasValidAddresses(packet.header) || !hasValidFields(packet)) {
    return 0;
  }
  out[0] = static_cast<uint8_t>((kWireVersion << 4) | static_cast<uint8_t>(packet.header.type));
  uint8_t* at = store16(packet.header.source, out + 1);
  at = store16(packet.header.destination, at);
  at = store16(packet.header.sequence, at);
  switch (packet.header.type) {
    case PacketType::Advertisement:
      break;
    case PacketType::Data:
      at = store16(packet.bootId, at);
      at = store32(packet.record.takenMs, at);
      for (uint8_t i = 0; i < kSensorCount; ++i) {
        at = store32(static_cast<uint32_t>(packet.record.values[i]), at);
      }
      *at++ = packet.record.flags;
      break;
    case PacketType::Ack:
      at = store16(packet.bootId, at);
      break;
    case PacketType::Done:
      at = store16(packet.bootId, at);
      *at++ = packet.delivered;
      *at++ = packet.undelivered;
      break;
    case PacketType::Command:
      at = store32(packet.counter, at);
      at = storeCommandBody(packet.command, at);
      for (uint8_t i = 0; i < kTagBytes; ++i) {
        *at++ = packet.tag[i];
      }
      break;
    case PacketType::Beacon:
      at = store16(packet.bootId, at);
      *at++ = static_cast<uint8_t>(packet.activity);
      at = store16(packet.lastRna, at);
      at = store16(packet.distanceCm, at);
      break;
  }
  return static_cast<uint8_t>(at - out);
}

}  // namespace session
