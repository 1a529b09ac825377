// apps/session/wire.hpp — the radio session's packets inside the CC1200 variable-length frame:
// a 7-byte header (version and type, source, destination, sequence) and one body per type, with
// a decoder that rejects every malformed packet and counts why (docs/radio-session.md).
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/session/speck_cmac.hpp"

namespace session {

/// The format version in the high nibble of byte 0; a receiver refuses any other.
constexpr uint8_t kWireVersion = 1;

/// Addresses: the robot is 0, a relay node is its RNA (1..0xFFFE), 0xFFFF is everyone.
constexpr uint16_t kRobotAddress = 0x0000;
constexpr uint16_t kBroadcastAddress = 0xFFFF;
inline bool isRelayAddress(uint16_t address) {
  return address != kRobotAddress && address != kBroadcastAddress;
}

enum class PacketType : uint8_t {
  Advertisement = 1,  ///< AAT -> everyone: "RNA here" (the header is the whole packet)
  Data = 2,           ///< robot -> DET: one measurement record
  Ack = 3,            ///< DET -> robot: the data packet with this sequence arrived
  Done = 4,           ///< robot -> DET: done transmission; its (boot, sequence) is the challenge
  Command = 5,        ///< DET -> robot: the motion command for the junction, authenticated
  Beacon = 6,         ///< robot -> everyone: where the robot is and what it does
};

constexpr uint8_t kHeaderBytes = 7;
/// Sensors in a measurement record (seed paper: five water-quality sensors).
constexpr uint8_t kSensorCount = 5;
constexpr uint8_t kRecordBytes = 4 + 4 * kSensorCount + 1;
constexpr uint8_t kAdvertisementBytes = kHeaderBytes;
constexpr uint8_t kDataBytes = kHeaderBytes + 2 + kRecordBytes;  // 34
constexpr uint8_t kAckBytes = kHeaderBytes + 2;                  // 9
constexpr uint8_t kDoneBytes = kHeaderBytes + 2 + 2;             // 11
constexpr uint8_t kCommandBodyBytes = 9;
/// The part of a command the MAC covers: header, counter, body.
constexpr uint8_t kCommandAuthenticatedBytes = kHeaderBytes + 4 + kCommandBodyBytes;  // 20
constexpr uint8_t kCommandBytes = kCommandAuthenticatedBytes + kTagBytes;             // 28
constexpr uint8_t kBeaconBytes = kHeaderBytes + 2 + 1 + 2 + 2;                        // 14
/// The longest packet: what an outgoing buffer must hold (the link MTU is 125).
constexpr uint8_t kMaxPacketBytes = kDataBytes;

struct Header {
  PacketType type;
  uint16_t source;
  uint16_t destination;
  uint16_t sequence;
};

/// One processed sample (seed paper Algorithm 3): values in each sensor's milli-unit.
struct Measurement {
  uint32_t takenMs;              ///< robot clock when sampled
  int32_t values[kSensorCount];  ///< analyte, milli-units of the sensor's quantity
  uint8_t flags;                 ///< bit i: sensor i out of range or failed
};

/// What a command tells the robot: the fields and ranges of the rig's ControlCommand frame
/// (docs/protocol.md, 0x030), so the robot checks it with takeControlCommandFrame().
struct MotionCommandBody {
  uint8_t phase;              ///< robot::MotionPhase, 0..3
  int16_t speedMmps;          ///< -1500..1500
  uint8_t turnAngleDeg;       ///< 0..180
  int16_t turnAzimuthDeg;     ///< -180..180
  uint16_t pipeDiameterMm;    ///< 0..1023
  uint8_t turnRadiusEighthD;  ///< 0..63
};

/// True when every field is within the ControlCommand frame's range (the decoder's check).
bool isCommandInRange(const MotionCommandBody& command);

/// What the robot is doing, in its beacon.
enum class RobotActivity : uint8_t {
  Moving = 0,   ///< travelling towards the next relay node
  Stopped = 1,  ///< stopped under lastRna, exchanging data
  Turning = 2,  ///< turning at lastRna
  Turned = 3,   ///< the turn at lastRna is complete: that node may leave service
  Failed = 4,   ///< stopped for good (safe reaction): come and find it
};
constexpr uint8_t kRobotActivityCount = 5;

struct Packet {
  Header header;
  uint16_t bootId;            ///< Data, Ack, Done, Beacon: the robot's boot number (see docs)
  Measurement record;         ///< Data
  uint8_t delivered;          ///< Done: records acknowledged in this exchange
  uint8_t undelivered;        ///< Done: records still held by the robot
  uint32_t counter;           ///< Command: the challenge it answers
  MotionCommandBody command;  ///< Command
  uint8_t tag[kTagBytes];     ///< Command: CMAC over the first 20 bytes
  RobotActivity activity;     ///< Beacon
  uint16_t lastRna;           ///< Beacon: the relay node last passed or stopped at
  uint16_t distanceCm;        ///< Beacon: odometry since lastRna, saturating
};

enum class DecodeError : uint8_t {
  None = 0,
  TooShort,     ///< fewer bytes than a header
  BadVersion,   ///< high nibble of byte 0 is not kWireVersion
  UnknownType,  ///< low nibble is no PacketType
  WrongLength,  ///< length is not the exact length of its type
  BadAddress,   ///< source or destination not allowed for the type
  FieldRange,   ///< a body field outside its range
};
constexpr uint8_t kDecodeErrorCount = 7;

/// Rejections by reason (index = DecodeError), saturating at 65535.
struct DecodeCounters {
  uint16_t byReason[kDecodeErrorCount];
  uint16_t total() const;
  void count(DecodeError error);
};

/// Decodes the frame's payload (the bytes after the CC1200 length byte; `length` is that byte).
/// On an error, `out` is unspecified.
DecodeError decode(const uint8_t* bytes, uint8_t length, Packet& out);

/// Encodes `packet` into `out` (at least kMaxPacketBytes). Returns the payload length (the
/// CC1200 length byte), or 0 when a field is out of range (nothing that decode() would refuse
/// is ever sent).
uint8_t encode(const Packet& packet, uint8_t* out);

/// A packet to send: the payload without the length byte (Cc1200::transmit adds it).
struct Outgoing {
  uint8_t length;
  uint8_t bytes[kMaxPacketBytes];
};

/// Builds packets with every unused field zeroed.
Packet makePacket(PacketType type, uint16_t source, uint16_t destination, uint16_t sequence);

/// RFC 1982 serial-number order on 16 bits: true when `a` is after `b` (less than half the
/// space ahead).
inline bool isSerialAfter(uint16_t a, uint16_t b) {
  return a != b && static_cast<uint16_t>(a - b) < 0x8000u;
}

}  // namespace session
