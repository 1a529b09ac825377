// drivers/link/include/link/codec.hpp — encode/decode of the HIL frames, radio-packet
// segmentation and reassembly, and the receiver that rejects and counts malformed frames.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "link/frames.hpp"

// Firmware-safe C++14 like frames.hpp: no heap, no exceptions, nothing blocks, every call is
// bounded (at most one frame's worth of work). Not ISR-safe: use one Receiver per task.

namespace hil {
namespace protocol {

/// Why a frame was refused. Every rejection in a Receiver is counted per kind.
enum class Error : uint8_t {
  None = 0,
  UnknownId,            ///< id not in the table, not 11 bits, or not the message asked for
  WrongDirection,       ///< a frame this side sends itself (a loop-back or a wiring mistake)
  WrongLength,          ///< DLC outside the message's range, or a short inner segment
  ValueOutOfRange,      ///< a field outside its rawMin..rawMax
  VersionMismatch,      ///< TimeSync/TickAck with a protocolVersion other than ours
  SegmentWithoutStart,  ///< a segment while no packet is being reassembled
  UnexpectedPacketId,   ///< a segment of another packet than the one being reassembled
  DuplicateSegment,     ///< a segment already received (discarded, the packet goes on)
  OutOfOrderSegment,    ///< a segment after a gap: one is missing (the packet is dropped)
  OverlongSegment,      ///< a segment beyond the announced length (the packet is dropped)
  OversizePacket,       ///< a packet longer than kMaxPacketBytes
  SegmentTimeout,       ///< the next segment did not come within the gap timeout (dropped)
  PacketAborted,        ///< a new start before the previous packet was complete (dropped)
};
constexpr uint8_t kErrorKindCount = static_cast<uint8_t>(Error::PacketAborted) + 1;

/// Per-kind rejection counters, saturating at 65535.
class ErrorCounters {
 public:
  /// Counts one `error`; Error::None is not counted.
  void record(Error error);
  uint16_t count(Error error) const { return counts_[static_cast<uint8_t>(error)]; }
  /// All rejections (saturates).
  uint16_t total() const { return total_; }
  void clear();

 private:
  uint16_t counts_[kErrorKindCount] = {};
  uint16_t total_ = 0;
};

// One encode and one decode per message of the table, e.g.
//   Error encode(const ImuGyro& message, Frame& frame);
//   Error decode(const Frame& frame, ImuGyro& message);
// encode fills id, dlc (the message's maxDlc) and data (unused bits zero) and returns
// ValueOutOfRange, with the frame not to be sent, if a field is outside its range. decode returns
// UnknownId for another id, WrongLength for a DLC outside minDlc..maxDlc, ValueOutOfRange for a
// field outside its range; fields beyond a shorter DLC decode as 0. These two count nothing: the
// Receiver does.
#define PN_HIL_DECLARE_CODEC(Type, member, canId, minDlc, maxDlc, sender, comment) \
  Error encode(const Type& message, Frame& frame);                                 \
  Error decode(const Frame& frame, Type& message);
#define PN_HIL_DECLARE_IGNORE(...)
PN_HIL_FRAMES(PN_HIL_DECLARE_CODEC, PN_HIL_DECLARE_IGNORE, PN_HIL_DECLARE_IGNORE,
              PN_HIL_DECLARE_IGNORE)
#undef PN_HIL_DECLARE_CODEC
#undef PN_HIL_DECLARE_IGNORE

/// Segment frames a packet of `lengthBytes` (0..128) needs after its start frame: 0..19.
constexpr uint8_t segmentCount(uint8_t lengthBytes) {
  return static_cast<uint8_t>((lengthBytes + kSegmentPayloadBytes - 1) / kSegmentPayloadBytes);
}

/// Splits one radio packet into its start frame and its segments, one frame per call, so a
/// small CAN transmit queue can be fed as it drains.
class PacketSegmenter {
 public:
  /// Begins a packet the robot transmits (RadioTxStart + RadioTxSegment). `bytes` must hold
  /// start.lengthBytes bytes and stay valid until the last frame is taken. OversizePacket if
  /// lengthBytes > 128, ValueOutOfRange for another bad start field; then no frame is produced.
  Error begin(const RadioTxStart& start, const uint8_t* bytes);
  /// Begins a packet the robot receives (RadioRxStart + RadioRxSegment); as above.
  Error begin(const RadioRxStart& start, const uint8_t* bytes);
  /// True while frames of the current packet remain.
  bool hasMore() const { return framesLeft_ > 0; }
  /// Writes the next frame (the start frame first) into `frame`; false if none is left.
  bool next(Frame& frame);

 private:
  Error beginCommon(Error startError, uint8_t packetId, uint8_t lengthBytes, const uint8_t* bytes);

  Frame startFrame_ = {};
  const uint8_t* bytes_ = nullptr;
  uint8_t lengthBytes_ = 0;
  uint8_t packetId_ = 0;
  uint8_t nextSegment_ = 0;
  uint8_t framesLeft_ = 0;
  bool isTx_ = false;
  bool startSent_ = false;
};

/// Reassembles one packet from its segments: a small state machine that takes segments only in
/// order, for the packet id and length its start announced, with at most `gapTimeoutMs` between
/// the start and the first segment and between segments (caller's clock, simulated time).
class PacketReassembler {
 public:
  explicit PacketReassembler(uint16_t gapTimeoutMs) : gapTimeoutMs_(gapTimeoutMs) {}

  /// A start frame at `nowMs`. OversizePacket (and no change) if lengthBytes > 128. Otherwise
  /// the new packet begins (complete at once if lengthBytes is 0) and the result says what
  /// happened to an unfinished previous one: SegmentTimeout if it was overdue, else
  /// PacketAborted; None if there was none.
  Error begin(uint8_t packetId, uint8_t lengthBytes, uint32_t nowMs);
  /// One segment at `nowMs` carrying `payloadBytes` bytes (1..7) of `payload`. None if taken.
  Error addSegment(uint8_t packetId, uint8_t segmentIndex, const uint8_t* payload,
                   uint8_t payloadBytes, uint32_t nowMs);
  /// Drops an unfinished packet whose next segment is overdue: SegmentTimeout, else None.
  Error poll(uint32_t nowMs);

  bool isReceiving() const { return state_ == State::Receiving; }
  /// True from the last segment (or a zero-length start) until the next begin().
  bool isComplete() const { return state_ == State::Complete; }
  /// The packet bytes; valid while isComplete().
  const uint8_t* bytes() const { return bytes_; }
  uint8_t lengthBytes() const { return lengthBytes_; }
  uint8_t packetId() const { return packetId_; }

 private:
  enum class State : uint8_t { Idle, Receiving, Complete };
  bool isOverdue(uint32_t nowMs) const { return nowMs - lastMs_ > gapTimeoutMs_; }

  uint8_t bytes_[kMaxPacketBytes] = {};
  uint32_t lastMs_ = 0;
  uint16_t gapTimeoutMs_;
  State state_ = State::Idle;
  uint8_t packetId_ = 0;
  uint8_t lengthBytes_ = 0;
  uint8_t nextSegment_ = 0;
};

/// A decoded message: `kind` says which member is valid.
struct Message {
  MessageKind kind;
#define PN_HIL_MEMBER(Type, member, canId, minDlc, maxDlc, sender, comment) Type member;
#define PN_HIL_MEMBER_IGNORE(...)
  union {
    PN_HIL_FRAMES(PN_HIL_MEMBER, PN_HIL_MEMBER_IGNORE, PN_HIL_MEMBER_IGNORE, PN_HIL_MEMBER_IGNORE)
  };
#undef PN_HIL_MEMBER
#undef PN_HIL_MEMBER_IGNORE
};

/// The segment gap a Receiver allows by default, in ms of the caller's clock.
constexpr uint16_t kDefaultSegmentGapTimeoutMs = 20;

/// Decodes the frames one side receives, reassembles radio packets and counts every rejection.
/// RAM on the AVR: 182 bytes (the 128-byte packet buffer, one pending start, the counters).
class Receiver {
 public:
  /// `localNode` is the side this receiver runs on: it takes only frames the other side sends.
  explicit Receiver(Node localNode, uint16_t segmentGapTimeoutMs = kDefaultSegmentGapTimeoutMs);

  /// Takes one frame received at `nowMs`. Returns the error it counted, or None. `message.kind`
  /// is the message delivered, or None (a rejected frame; a start or segment of a packet that is
  /// not complete yet). A complete radio packet is delivered as its start message
  /// (RadioRxStart or RadioTxStart) with the bytes in packetBytes(); a start that abandons an
  /// unfinished packet counts PacketAborted and may still deliver (a zero-length packet).
  Error accept(const Frame& frame, uint32_t nowMs, Message& message);
  /// Drops an unfinished packet whose next segment is overdue (counts SegmentTimeout). Call it
  /// once a tick so that a lost last segment is noticed without further frames.
  Error poll(uint32_t nowMs);

  const ErrorCounters& errors() const { return errors_; }
  /// Bytes of the packet delivered last; valid until the next accept().
  const uint8_t* packetBytes() const { return reassembler_.bytes(); }
  uint8_t packetLengthBytes() const { return reassembler_.lengthBytes(); }

 private:
  Error reject(Error error);
  Error acceptStart(const Frame& frame, Error decodeError, uint8_t packetId, uint8_t lengthBytes,
                    uint32_t nowMs, Message& message);
  Error acceptSegment(const Frame& frame, Error decodeError, uint8_t packetId, uint8_t segmentIndex,
                      const uint8_t* payload, uint32_t nowMs, Message& message);

  PacketReassembler reassembler_;
  Message pendingStart_;
  ErrorCounters errors_;
  Node localNode_;
};

}  // namespace protocol
}  // namespace hil
