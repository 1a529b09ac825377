// drivers/link/codec.cpp — the HIL frame codec generated from the table in frames.hpp, packet
// segmentation and reassembly, the counting receiver.
// SPDX-License-Identifier: Apache-2.0
#include "link/codec.hpp"

#include <string.h>

namespace hil {
namespace protocol {

namespace {

// Little-endian bit fields: bit b of the frame is bit (b % 8) of byte (b / 8), and a field's
// least significant bit sits at its start bit (Vector's Intel order, "@1" in a .dbc).
// Most fields are whole bytes at byte boundaries: those go byte by byte (on the AVR a 32-bit
// shift by a variable count is a loop of single-bit shifts, ~10 times the cost of the rest).
void putBits(uint8_t* data, uint8_t startBit, uint8_t bitLength, uint32_t raw) {
  if (((startBit | bitLength) & 7u) == 0) {
    uint8_t* byte = data + (startBit >> 3);
    for (uint8_t n = static_cast<uint8_t>(bitLength >> 3); n > 0; --n) {
      *byte++ = static_cast<uint8_t>(raw);
      raw >>= 8;
    }
    return;
  }
  uint8_t bit = startBit;
  uint8_t left = bitLength;
  while (left > 0) {
    const uint8_t index = static_cast<uint8_t>(bit >> 3);
    const uint8_t shift = static_cast<uint8_t>(bit & 7u);
    uint8_t chunk = static_cast<uint8_t>(8u - shift);
    if (chunk > left) {
      chunk = left;
    }
    const uint8_t mask = static_cast<uint8_t>(((1u << chunk) - 1u) << shift);
    const uint8_t part = static_cast<uint8_t>(static_cast<uint8_t>(raw) << shift);
    data[index] = static_cast<uint8_t>((data[index] & static_cast<uint8_t>(~mask)) | (part & mask));
    raw >>= chunk;
    bit = static_cast<uint8_t>(bit + chunk);
    left = static_cast<uint8_t>(left - chunk);
  }
}

uint32_t getBits(const uint8_t* data, uint8_t startBit, uint8_t bitLength, bool isSigned) {
  uint32_t raw = 0;
  uint8_t bit = startBit;
  uint8_t got = 0;
  if (((startBit | bitLength) & 7u) == 0) {
    const uint8_t* byte = data + (startBit >> 3) + (bitLength >> 3);
    for (uint8_t n = static_cast<uint8_t>(bitLength >> 3); n > 0; --n) {
      raw = (raw << 8) | *--byte;
    }
    got = bitLength;
  }
  while (got < bitLength) {
    const uint8_t index = static_cast<uint8_t>(bit >> 3);
    const uint8_t shift = static_cast<uint8_t>(bit & 7u);
    uint8_t chunk = static_cast<uint8_t>(8u - shift);
    if (chunk > bitLength - got) {
      chunk = static_cast<uint8_t>(bitLength - got);
    }
    const uint8_t part = static_cast<uint8_t>((data[index] >> shift) & ((1u << chunk) - 1u));
    raw |= static_cast<uint32_t>(part) << got;
    bit = static_cast<uint8_t>(bit + chunk);
    got = static_cast<uint8_t>(got + chunk);
  }
  if (isSigned && bitLength < 32 && ((raw >> (bitLength - 1)) & 1u) != 0) {
    raw |= ~((static_cast<uint32_t>(1) << bitLength) - 1u);  // sign extension
  }
  return raw;
}

template <typename T>
uint32_t toRaw(T value) {
  return detail::FieldTraits<T>::kSigned ? static_cast<uint32_t>(static_cast<int32_t>(value))
                                         : static_cast<uint32_t>(value);
}

template <typename T>
T fromRaw(uint32_t raw) {
  return detail::FieldTraits<T>::kSigned ? static_cast<T>(static_cast<int32_t>(raw))
                                         : static_cast<T>(raw);
}

// The comparisons live in a function so that a range reaching the type's own limit (0 for an
// unsigned field) does not trip -Wtype-limits in the generated code.
template <typename T>
bool inRange(T value, T rawMin, T rawMax) {
  return !(value < rawMin) && !(rawMax < value);
}

template <typename T>
bool putField(Frame& frame, T value, uint8_t startBit, uint8_t bitLength, T rawMin, T rawMax) {
  if (!inRange(value, rawMin, rawMax)) {
    return false;
  }
  putBits(frame.data, startBit, bitLength, toRaw(value));
  return true;
}

template <typename T>
bool getField(const Frame& frame, T& value, uint8_t startBit, uint8_t bitLength, T rawMin,
              T rawMax) {
  if (startBit + bitLength > 8 * frame.dlc) {
    value = 0;  // beyond a shorter DLC (the last segment of a packet)
    return true;
  }
  value = fromRaw<T>(getBits(frame.data, startBit, bitLength, detail::FieldTraits<T>::kSigned));
  return inRange(value, rawMin, rawMax);
}

}  // namespace

#define PN_HIL_IGNORE(...)

// encode(): one putField per field.
#define PN_HIL_ENCODE_BEGIN(Type, member, canId, minDlc, maxDlc, sender, comment) \
  Error encode(const Type& message, Frame& frame) {                               \
    frame.id = (canId);                                                           \
    frame.dlc = (maxDlc);                                                         \
    memset(frame.data, 0, sizeof frame.data);                                     \
    bool isValid = true;
#define PN_HIL_ENCODE_ARRAY(Type, field, CType, start, bits, count, rawMin, rawMax, factor, unit,  \
                            text)                                                                  \
  for (uint8_t i = 0; i < (count); ++i) {                                                          \
    isValid = putField<CType>(frame, message.field[i], static_cast<uint8_t>((start) + i * (bits)), \
                              (bits), static_cast<CType>(rawMin), static_cast<CType>(rawMax)) &&   \
              isValid;                                                                             \
  }
#define PN_HIL_ENCODE_SIGNAL(Type, field, CType, start, bits, rawMin, rawMax, factor, unit, text) \
  isValid = putField<CType>(frame, message.field, (start), (bits), static_cast<CType>(rawMin),    \
                            static_cast<CType>(rawMax)) &&                                        \
            isValid;
#define PN_HIL_ENCODE_END(Type)                          \
  return isValid ? Error::None : Error::ValueOutOfRange; \
  }
PN_HIL_FRAMES(PN_HIL_ENCODE_BEGIN, PN_HIL_ENCODE_SIGNAL, PN_HIL_ENCODE_ARRAY, PN_HIL_ENCODE_END)
#undef PN_HIL_ENCODE_BEGIN
#undef PN_HIL_ENCODE_ARRAY
#undef PN_HIL_ENCODE_SIGNAL
#undef PN_HIL_ENCODE_END

// decode(): id and DLC first, then one getField per field.
#define PN_HIL_DECODE_BEGIN(Type, member, canId, minDlc, maxDlc, sender, comment) \
  Error decode(const Frame& frame, Type& message) {                               \
    if (frame.id != (canId)) {                                                    \
      return Error::UnknownId;                                                    \
    }                                                                             \
    if (frame.dlc < (minDlc) || frame.dlc > (maxDlc)) {                           \
      return Error::WrongLength;                                                  \
    }                                                                             \
    bool isValid = true;
#define PN_HIL_DECODE_ARRAY(Type, field, CType, start, bits, count, rawMin, rawMax, factor, unit,  \
                            text)                                                                  \
  for (uint8_t i = 0; i < (count); ++i) {                                                          \
    isValid = getField<CType>(frame, message.field[i], static_cast<uint8_t>((start) + i * (bits)), \
                              (bits), static_cast<CType>(rawMin), static_cast<CType>(rawMax)) &&   \
              isValid;                                                                             \
  }
#define PN_HIL_DECODE_SIGNAL(Type, field, CType, start, bits, rawMin, rawMax, factor, unit, text) \
  isValid = getField<CType>(frame, message.field, (start), (bits), static_cast<CType>(rawMin),    \
                            static_cast<CType>(rawMax)) &&                                        \
            isValid;
#define PN_HIL_DECODE_END(Type)                          \
  return isValid ? Error::None : Error::ValueOutOfRange; \
  }
PN_HIL_FRAMES(PN_HIL_DECODE_BEGIN, PN_HIL_DECODE_SIGNAL, PN_HIL_DECODE_ARRAY, PN_HIL_DECODE_END)
#undef PN_HIL_DECODE_BEGIN
#undef PN_HIL_DECODE_ARRAY
#undef PN_HIL_DECODE_SIGNAL
#undef PN_HIL_DECODE_END

namespace {

// A segment through the table's own layout; the DLC is cut to the bytes carried. It cannot fail:
// begin() checked packetId (0..7) and the index stays below segmentCount() <= 19.
template <typename Segment>
void encodeSegment(uint8_t packetId, uint8_t segmentIndex, const uint8_t* bytes, uint8_t carried,
                   Frame& frame) {
  Segment segment = {};
  segment.segmentIndex = segmentIndex;
  segment.packetId = packetId;
  memcpy(segment.payload, bytes, carried);
  encode(segment, frame);
  frame.dlc = static_cast<uint8_t>(1 + carried);
}

}  // namespace

void ErrorCounters::record(Error error) {
  if (error == Error::None) {
    return;
  }
  uint16_t& counter = counts_[static_cast<uint8_t>(error)];
  if (counter != 0xFFFFu) {
    ++counter;
  }
  if (total_ != 0xFFFFu) {
    ++total_;
  }
}

void ErrorCounters::clear() {
  memset(counts_, 0, sizeof counts_);
  total_ = 0;
}

Error PacketSegmenter::begin(const RadioTxStart& start, const uint8_t* bytes) {
  isTx_ = true;
  const Error error =
      start.lengthBytes > kMaxPacketBytes ? Error::OversizePacket : encode(start, startFrame_);
  return beginCommon(error, start.packetId, start.lengthBytes, bytes);
}

Error PacketSegmenter::begin(const RadioRxStart& start, const uint8_t* bytes) {
  isTx_ = false;
  const Error error =
      start.lengthBytes > kMaxPacketBytes ? Error::OversizePacket : encode(start, startFrame_);
  return beginCommon(error, start.packetId, start.lengthBytes, bytes);
}

Error PacketSegmenter::beginCommon(Error startError, uint8_t packetId, uint8_t lengthBytes,
                                   const uint8_t* bytes) {
  if (startError != Error::None) {
    framesLeft_ = 0;
    return startError;
  }
  bytes_ = bytes;
  lengthBytes_ = lengthBytes;
  packetId_ = packetId;
  nextSegment_ = 0;
  startSent_ = false;
  framesLeft_ = static_cast<uint8_t>(1 + segmentCount(lengthBytes));
  return Error::None;
}

bool PacketSegmenter::next(Frame& frame) {
  if (framesLeft_ == 0) {
    return false;
  }
  --framesLeft_;
  if (!startSent_) {
    startSent_ = true;
    frame = startFrame_;
    return true;
  }
  const uint8_t offset = static_cast<uint8_t>(nextSegment_ * kSegmentPayloadBytes);
  uint8_t carried = static_cast<uint8_t>(lengthBytes_ - offset);
  if (carried > kSegmentPayloadBytes) {
    carried = kSegmentPayloadBytes;
  }
  if (isTx_) {
    encodeSegment<RadioTxSegment>(packetId_, nextSegment_, bytes_ + offset, carried, frame);
  } else {
    encodeSegment<RadioRxSegment>(packetId_, nextSegment_, bytes_ + offset, carried, frame);
  }
  ++nextSegment_;
  return true;
}

Error PacketReassembler::begin(uint8_t packetId, uint8_t lengthBytes, uint32_t nowMs) {
  if (lengthBytes > kMaxPacketBytes) {
    return Error::OversizePacket;
  }
  Error previous = Error::None;
  if (state_ == State::Receiving) {
    previous = isOverdue(nowMs) ? Error::SegmentTimeout : Error::PacketAborted;
  }
  packetId_ = packetId;
  lengthBytes_ = lengthBytes;
  nextSegment_ = 0;
  lastMs_ = nowMs;
  state_ = lengthBytes == 0 ? State::Complete : State::Receiving;
  return previous;
}

Error PacketReassembler::addSegment(uint8_t packetId, uint8_t segmentIndex, const uint8_t* payload,
                                    uint8_t payloadBytes, uint32_t nowMs) {
  if (state_ != State::Receiving) {
    return Error::SegmentWithoutStart;
  }
  if (isOverdue(nowMs)) {
    state_ = State::Idle;
    return Error::SegmentTimeout;
  }
  if (packetId != packetId_) {
    return Error::UnexpectedPacketId;  // a stray segment: this packet may still complete
  }
  if (segmentIndex < nextSegment_) {
    return Error::DuplicateSegment;
  }
  const uint8_t segments = segmentCount(lengthBytes_);
  if (segmentIndex >= segments) {
    state_ = State::Idle;
    return Error::OverlongSegment;
  }
  if (segmentIndex > nextSegment_) {
    state_ = State::Idle;
    return Error::OutOfOrderSegment;
  }
  const uint8_t offset = static_cast<uint8_t>(segmentIndex * kSegmentPayloadBytes);
  const uint8_t remaining = static_cast<uint8_t>(lengthBytes_ - offset);
  const uint8_t expected = remaining < kSegmentPayloadBytes ? remaining : kSegmentPayloadBytes;
  if (payloadBytes != expected) {
    state_ = State::Idle;
    return payloadBytes > expected ? Error::OverlongSegment : Error::WrongLength;
  }
  memcpy(bytes_ + offset, payload, payloadBytes);
  lastMs_ = nowMs;
  ++nextSegment_;
  if (nextSegment_ == segments) {
    state_ = State::Complete;
  }
  return Error::None;
}

Error PacketReassembler::poll(uint32_t nowMs) {
  if (state_ == State::Receiving && isOverdue(nowMs)) {
    state_ = State::Idle;
    return Error::SegmentTimeout;
  }
  return Error::None;
}

Receiver::Receiver(Node localNode, uint16_t segmentGapTimeoutMs)
    : reassembler_(segmentGapTimeoutMs), pendingStart_(), localNode_(localNode) {
  pendingStart_.kind = MessageKind::None;
}

Error Receiver::reject(Error error) {
  errors_.record(error);
  return error;
}

Error Receiver::poll(uint32_t nowMs) { return reject(reassembler_.poll(nowMs)); }

Error Receiver::accept(const Frame& frame, uint32_t nowMs, Message& message) {
  message.kind = MessageKind::None;
  if (frame.dlc > kMaxDataBytes) {
    return reject(Error::WrongLength);
  }
  Node sender = Node::Rig;
  MessageKind kind = MessageKind::None;
  Error error = Error::None;
  switch (frame.id) {
#define PN_HIL_CASE(Type, member, canId, minDlc, maxDlc, from, comment) \
  case (canId):                                                         \
    sender = Node::from;                                                \
    kind = MessageKind::Type;                                           \
    error = decode(frame, message.member);                              \
    break;
#define PN_HIL_CASE_IGNORE(...)
    PN_HIL_FRAMES(PN_HIL_CASE, PN_HIL_CASE_IGNORE, PN_HIL_CASE_IGNORE, PN_HIL_CASE_IGNORE)
#undef PN_HIL_CASE
#undef PN_HIL_CASE_IGNORE
    default:
      return reject(Error::UnknownId);
  }
  if (sender == localNode_) {
    return reject(Error::WrongDirection);
  }
  switch (kind) {
    case MessageKind::RadioRxStart:
      return acceptStart(frame, error, message.radioRxStart.packetId,
                         message.radioRxStart.lengthBytes, nowMs, message);
    case MessageKind::RadioTxStart:
      return acceptStart(frame, error, message.radioTxStart.packetId,
                         message.radioTxStart.lengthBytes, nowMs, message);
    case MessageKind::RadioRxSegment:
      return acceptSegment(frame, error, message.radioRxSegment.packetId,
                           message.radioRxSegment.segmentIndex, message.radioRxSegment.payload,
                           nowMs, message);
    case MessageKind::RadioTxSegment:
      return acceptSegment(frame, error, message.radioTxSegment.packetId,
                           message.radioTxSegment.segmentIndex, message.radioTxSegment.payload,
                           nowMs, message);
    default:
      break;
  }
  if (error == Error::None &&
      ((kind == MessageKind::TimeSync && message.timeSync.protocolVersion != kProtocolVersion) ||
       (kind == MessageKind::TickAck && message.tickAck.protocolVersion != kProtocolVersion))) {
    error = Error::VersionMismatch;
  }
  if (error != Error::None) {
    return reject(error);
  }
  message.kind = kind;
  return Error::None;
}

Error Receiver::acceptStart(const Frame& frame, Error decodeError, uint8_t packetId,
                            uint8_t lengthBytes, uint32_t nowMs, Message& message) {
  if (decodeError != Error::None) {
    // Byte 1 is lengthBytes in both start frames; more than the FIFO holds is its own kind.
    if (decodeError == Error::ValueOutOfRange && frame.data[1] > kMaxPacketBytes) {
      return reject(Error::OversizePacket);
    }
    return reject(decodeError);
  }
  const Error previous = reassembler_.begin(packetId, lengthBytes, nowMs);
  pendingStart_ = message;
  pendingStart_.kind =
      frame.id == kRadioRxStartId ? MessageKind::RadioRxStart : MessageKind::RadioTxStart;
  if (reassembler_.isComplete()) {
    message.kind = pendingStart_.kind;
  }
  return reject(previous);
}

Error Receiver::acceptSegment(const Frame& frame, Error decodeError, uint8_t packetId,
                              uint8_t segmentIndex, const uint8_t* payload, uint32_t nowMs,
                              Message& message) {
  if (decodeError != Error::None) {
    return reject(decodeError);
  }
  const Error error = reassembler_.addSegment(packetId, segmentIndex, payload,
                                              static_cast<uint8_t>(frame.dlc - 1), nowMs);
  if (error != Error::None) {
    return reject(error);
  }
  if (reassembler_.isComplete()) {
    message = pendingStart_;
  }
  return Error::None;
}

}  // namespace protocol
}  // namespace hil
