// tests/unit/hil/protocol_test.cpp — the HIL frame protocol: round trip of every message, bit
// placement against the table, counted rejection of malformed frames and segments, radio
// packets of every boundary length, and the generated .dbc against the table.
// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "link/codec.hpp"
#include "link/frames.hpp"

namespace {

using namespace hil::protocol;

#define IGNORE(...)

// Field-wise equality and fillers for every message, generated from the same table.
#define EQ_BEGIN(Type, member, canId, minDlc, maxDlc, sender, comment) \
  [[maybe_unused]] bool equal(const Type& a, const Type& b) {          \
    bool same = true;
#define EQ_SIGNAL(Type, field, ...) same = same && a.field == b.field;
#define EQ_ARRAY(Type, field, CType, start, bits, count, ...) \
  for (int i = 0; i < (count); ++i) {                         \
    same = same && a.field[i] == b.field[i];                  \
  }
#define EQ_END(Type) \
  return same;       \
  }
PN_HIL_FRAMES(EQ_BEGIN, EQ_SIGNAL, EQ_ARRAY, EQ_END)

/// Which value of its range each field gets: the minimum, the maximum, or one that varies per
/// field (so that swapped fields are noticed).
enum class Fill { Min, Max, Varied };

int64_t pick(Fill fill, int64_t rawMin, int64_t rawMax, int salt) {
  switch (fill) {
    case Fill::Min:
      return rawMin;
    case Fill::Max:
      return rawMax;
    case Fill::Varied:
      break;
  }
  const int64_t span = rawMax - rawMin + 1;
  return rawMin + (span / 3 + 37 * salt + 11) % span;
}

#define FILL_BEGIN(Type, member, canId, minDlc, maxDlc, sender, comment) \
  [[maybe_unused]] void fill(Type& message, Fill how) {                  \
    int salt = 0;
#define FILL_SIGNAL(Type, field, CType, start, bits, rawMin, rawMax, ...) \
  message.field = static_cast<CType>(pick(how, (rawMin), (rawMax), ++salt));
#define FILL_ARRAY(Type, field, CType, start, bits, count, rawMin, rawMax, ...)   \
  for (int i = 0; i < (count); ++i) {                                             \
    message.field[i] = static_cast<CType>(pick(how, (rawMin), (rawMax), ++salt)); \
  }
#define FILL_END(Type) }
PN_HIL_FRAMES(FILL_BEGIN, FILL_SIGNAL, FILL_ARRAY, FILL_END)

// The raw values of a message in table-row order (arrays element by element).
#define RAW_BEGIN(Type, member, canId, minDlc, maxDlc, sender, comment)  \
  [[maybe_unused]] std::vector<int64_t> rawValues(const Type& message) { \
    std::vector<int64_t> values;
#define RAW_SIGNAL(Type, field, ...) values.push_back(static_cast<int64_t>(message.field));
#define RAW_ARRAY(Type, field, CType, start, bits, count, ...) \
  for (int i = 0; i < (count); ++i) {                          \
    values.push_back(static_cast<int64_t>(message.field[i]));  \
  }
#define RAW_END(Type) \
  return values;      \
  }
PN_HIL_FRAMES(RAW_BEGIN, RAW_SIGNAL, RAW_ARRAY, RAW_END)

/// Independent reference: reads one field bit by bit as the .dbc describes it (@1 = little
/// endian, bit b is bit b%8 of byte b/8).
int64_t referenceField(const Frame& frame, int startBit, int bitLength, bool isSigned) {
  uint64_t raw = 0;
  for (int i = 0; i < bitLength; ++i) {
    const int bit = startBit + i;
    raw |= static_cast<uint64_t>((frame.data[bit / 8] >> (bit % 8)) & 1) << i;
  }
  if (isSigned && ((raw >> (bitLength - 1)) & 1) != 0) {
    return static_cast<int64_t>(raw) - (int64_t{1} << bitLength);
  }
  return static_cast<int64_t>(raw);
}

const MessageInfo& infoOf(MessageKind kind) {
  for (const MessageInfo& info : kMessageInfo) {
    if (info.kind == kind) {
      return info;
    }
  }
  ADD_FAILURE() << "no MessageInfo for kind " << static_cast<int>(kind);
  return kMessageInfo[0];
}

Frame makeFrame(uint16_t id, std::vector<uint8_t> bytes) {
  Frame frame = {};
  frame.id = id;
  frame.dlc = static_cast<uint8_t>(bytes.size());
  std::memcpy(frame.data, bytes.data(), bytes.size());
  return frame;
}

std::string hex(const Frame& frame) {
  std::ostringstream out;
  out << std::hex << frame.id << '#';
  for (int i = 0; i < frame.dlc; ++i) {
    char text[4];
    std::snprintf(text, sizeof text, "%02X", frame.data[i]);
    out << text;
  }
  return out.str();
}

// ---- Round trip of every message, table-driven -------------------------------------------------

template <typename T>
void checkRoundTrip(MessageKind kind, Fill how) {
  const MessageInfo& info = infoOf(kind);
  SCOPED_TRACE(std::string(info.name) + " fill " + std::to_string(static_cast<int>(how)));
  T sent = {};
  fill(sent, how);
  Frame frame = {};
  std::memset(frame.data, 0xA5, sizeof frame.data);  // encode must clear unused bits
  ASSERT_EQ(encode(sent, frame), Error::None);
  EXPECT_EQ(frame.id, info.id);
  EXPECT_EQ(frame.dlc, info.maxDlc);

  // Every field sits where the table (and so the .dbc) says, and nothing else is set.
  const std::vector<int64_t> values = rawValues(sent);
  size_t next = 0;
  Frame rebuilt = {};
  for (int16_t row = 0; row < info.signalCount; ++row) {
    const SignalInfo& signal = kSignalInfo[info.firstSignal + row];
    for (int element = 0; element < signal.count; ++element) {
      const int start = signal.startBit + element * signal.bitLength;
      ASSERT_LT(next, values.size());
      EXPECT_EQ(referenceField(frame, start, signal.bitLength, signal.isSigned), values[next])
          << signal.name << '[' << element << ']';
      for (int i = 0; i < signal.bitLength; ++i) {
        const int bit = start + i;
        rebuilt.data[bit / 8] |= static_cast<uint8_t>(frame.data[bit / 8] & (1 << (bit % 8)));
      }
      ++next;
    }
  }
  EXPECT_EQ(next, values.size());
  EXPECT_EQ(std::memcmp(rebuilt.data, frame.data, sizeof frame.data), 0) << "stray bits";

  T received = {};
  ASSERT_EQ(decode(frame, received), Error::None);
  EXPECT_TRUE(equal(sent, received));

  // The Receiver of the other side delivers it (starts and segments go through reassembly).
  if (kind != MessageKind::RadioRxStart && kind != MessageKind::RadioTxStart &&
      kind != MessageKind::RadioRxSegment && kind != MessageKind::RadioTxSegment) {
    const bool fromRig = info.sender == Node::Rig;
    Receiver receiver(fromRig ? Node::Firmware : Node::Rig);
    if (kind == MessageKind::TimeSync || kind == MessageKind::TickAck) {
      // Only our version is accepted: re-encode with it.
      frame.data[4] = kProtocolVersion;  // protocolVersion is byte 4 of both
    }
    Message message = {};
    EXPECT_EQ(receiver.accept(frame, 0, message), Error::None) << hex(frame);
    EXPECT_EQ(message.kind, kind);
    EXPECT_EQ(receiver.errors().total(), 0);
  }
}

TEST(HilProtocolRoundTrip, EveryMessageAtMinMaxAndVariedValues) {
  for (Fill how : {Fill::Min, Fill::Max, Fill::Varied}) {
#define ROUND_TRIP(Type, member, canId, minDlc, maxDlc, sender, comment) \
  checkRoundTrip<Type>(MessageKind::Type, how);
    PN_HIL_FRAMES(ROUND_TRIP, IGNORE, IGNORE, IGNORE)
#undef ROUND_TRIP
  }
}

TEST(HilProtocolRoundTrip, TimeSyncIsLittleEndian) {
  TimeSync sync = {};
  sync.simTimeMs = 0x12345678u;
  sync.protocolVersion = kProtocolVersion;
  sync.mode = 1;
  sync.stepMs = 0x0203;
  Frame frame = {};
  ASSERT_EQ(encode(sync, frame), Error::None);
  EXPECT_EQ(hex(frame), "10#7856341203010302");
}

TEST(HilProtocolRoundTrip, SignedFieldsAreTwosComplement) {
  ImuAccel accel = {};
  accel.sampleSeq = 9;
  accel.accelXMg = -1000;  // -1 g: 0xFC18
  accel.accelYMg = 1;
  accel.accelZMg = -32768;
  accel.dieTemperatureDegC = -40;  // 0xD8
  Frame frame = {};
  ASSERT_EQ(encode(accel, frame), Error::None);
  EXPECT_EQ(hex(frame), "100#0918FC01000080D8");
}

TEST(HilProtocolRoundTrip, AdcBatteryPacksTenBitFieldsAcrossBytes) {
  AdcBattery adc = {};
  adc.waterRaw[0] = 1023;  // bits 14..23
  adc.waterRaw[4] = 1023;  // bits 54..63
  Frame frame = {};
  ASSERT_EQ(encode(adc, frame), Error::None);
  EXPECT_EQ(hex(frame), "103#00C0FF000000C0FF");
  adc = {};
  adc.batteryMv = 16383;  // bits 0..13
  ASSERT_EQ(encode(adc, frame), Error::None);
  EXPECT_EQ(hex(frame), "103#FF3F000000000000");
}

TEST(HilProtocolRoundTrip, ControlCommandLayoutAndDelivery) {
  ControlCommand command = {};
  command.phase = 3;               // Turn
  command.speedMmps = -1500;       // 0xFA24
  command.turnAngleDeg = 135;      // 0x87
  command.turnAzimuthDeg = -90;    // 0xFFA6
  command.pipeDiameterMm = 559;    // 22 in: 0x22F in bits 48..57
  command.turnRadiusEighthD = 12;  // 1.5 D: 0b001100 in bits 58..63
  Frame frame = {};
  ASSERT_EQ(encode(command, frame), Error::None);
  EXPECT_EQ(hex(frame), "30#0324FA87A6FF2F32");
  Receiver firmware(Node::Firmware);
  Message message = {};
  ASSERT_EQ(firmware.accept(frame, 0, message), Error::None);
  ASSERT_EQ(message.kind, MessageKind::ControlCommand);
  EXPECT_EQ(message.controlCommand.phase, 3);
  EXPECT_EQ(message.controlCommand.speedMmps, -1500);
  EXPECT_EQ(message.controlCommand.turnAngleDeg, 135);
  EXPECT_EQ(message.controlCommand.turnAzimuthDeg, -90);
  EXPECT_EQ(message.controlCommand.pipeDiameterMm, 559);
  EXPECT_EQ(message.controlCommand.turnRadiusEighthD, 12);
  // A 6-byte frame from a version-2 rig is short and refused, not read with geometry 0.
  frame.dlc = 6;
  EXPECT_EQ(firmware.accept(frame, 0, message), Error::WrongLength);
  // The rig sends it; a rig-side receiver refuses it as its own.
  Receiver rig(Node::Rig);
  EXPECT_EQ(rig.accept(frame, 0, message), Error::WrongDirection);
  EXPECT_EQ(kControlCommandId, 0x030);
  EXPECT_LT(kPumpCommandId, kControlCommandId);
  EXPECT_LT(kControlCommandId, kImuAccelId);
}

TEST(HilProtocolRoundTrip, RadioStatusMatchesTheCc1200AppendedBytes) {
  RadioRxStart start = {};
  start.packetId = 5;
  start.lengthBytes = 20;
  start.rssiDbm = -81;
  start.lqi = 0x12;
  start.crcOk = 1;
  Frame frame = {};
  ASSERT_EQ(encode(start, frame), Error::None);
  // Byte 2 = RSSI as a signed byte, byte 3 = CRC_OK << 7 | LQI, as the CC1200 appends them.
  EXPECT_EQ(hex(frame), "180#0514AF92");
}

TEST(HilProtocolEncode, RefusesValuesOutsideTheirRange) {
  Frame frame = {};
  MotorCommand motors = {};
  motors.motor1DutyPermille = 1001;
  EXPECT_EQ(encode(motors, frame), Error::ValueOutOfRange);
  motors.motor1DutyPermille = -1001;
  EXPECT_EQ(encode(motors, frame), Error::ValueOutOfRange);
  motors.motor1DutyPermille = -1000;
  EXPECT_EQ(encode(motors, frame), Error::None);

  AdcBattery adc = {};
  adc.batteryMv = 16384;  // 14 bits
  EXPECT_EQ(encode(adc, frame), Error::ValueOutOfRange);
  adc.batteryMv = 0;
  adc.waterRaw[3] = 1024;  // 10 bits
  EXPECT_EQ(encode(adc, frame), Error::ValueOutOfRange);

  PumpCommand pump = {};
  pump.amplitudeVpp = 251;
  EXPECT_EQ(encode(pump, frame), Error::ValueOutOfRange);
  TimeSync sync = {};
  sync.stepMs = 0;
  EXPECT_EQ(encode(sync, frame), Error::ValueOutOfRange);

  ControlCommand command = {};
  command.phase = 4;  // MotionPhase has 0..3
  EXPECT_EQ(encode(command, frame), Error::ValueOutOfRange);
  command.phase = 1;
  command.speedMmps = 1501;
  EXPECT_EQ(encode(command, frame), Error::ValueOutOfRange);
  command.speedMmps = -1501;
  EXPECT_EQ(encode(command, frame), Error::ValueOutOfRange);
  command.speedMmps = 1500;
  EXPECT_EQ(encode(command, frame), Error::None);
  command.turnAngleDeg = 181;
  EXPECT_EQ(encode(command, frame), Error::ValueOutOfRange);
  command.turnAngleDeg = 180;
  command.turnAzimuthDeg = 181;
  EXPECT_EQ(encode(command, frame), Error::ValueOutOfRange);
  command.turnAzimuthDeg = -181;
  EXPECT_EQ(encode(command, frame), Error::ValueOutOfRange);
  command.turnAzimuthDeg = -180;
  EXPECT_EQ(encode(command, frame), Error::None);
  command.pipeDiameterMm = 1024;  // 10 bits
  EXPECT_EQ(encode(command, frame), Error::ValueOutOfRange);
  command.pipeDiameterMm = 1023;
  command.turnRadiusEighthD = 64;  // 6 bits
  EXPECT_EQ(encode(command, frame), Error::ValueOutOfRange);
  command.turnRadiusEighthD = 63;
  EXPECT_EQ(encode(command, frame), Error::None);
}

TEST(HilProtocolReceiver, RejectsOutOfRangeControlCommands) {
  Receiver firmware(Node::Firmware);
  Message message = {};
  // phase 4, then speedMmps = 1501 (0x05DD), turnAngleDeg = 181, turnAzimuthDeg = 181 (0x00B5).
  for (const std::vector<uint8_t>& bytes : {std::vector<uint8_t>{4, 0, 0, 0, 0, 0, 0, 0},
                                            std::vector<uint8_t>{1, 0xDD, 0x05, 0, 0, 0, 0, 0},
                                            std::vector<uint8_t>{3, 0, 0, 181, 0, 0, 0, 0},
                                            std::vector<uint8_t>{3, 0, 0, 90, 0xB5, 0, 0, 0}}) {
    EXPECT_EQ(firmware.accept(makeFrame(kControlCommandId, bytes), 0, message),
              Error::ValueOutOfRange);
    EXPECT_EQ(message.kind, MessageKind::None);
  }
  EXPECT_EQ(firmware.accept(makeFrame(kControlCommandId, {1, 0xC8, 0, 0, 0, 0}), 0, message),
            Error::WrongLength);
  EXPECT_EQ(firmware.errors().count(Error::ValueOutOfRange), 4);
  EXPECT_EQ(firmware.errors().count(Error::WrongLength), 1);
  // speedMmps = 200 (0x00C8): accepted.
  EXPECT_EQ(firmware.accept(makeFrame(kControlCommandId, {1, 0xC8, 0, 0, 0, 0, 0, 0}), 0, message),
            Error::None);
  EXPECT_EQ(message.controlCommand.speedMmps, 200);
}

// ---- Rejection of malformed frames, counted ----------------------------------------------------

TEST(HilProtocolReceiver, RejectsWrongLengthOfEveryMessageAndCountsIt) {
  for (const MessageInfo& info : kMessageInfo) {
    SCOPED_TRACE(info.name);
    Receiver receiver(info.sender == Node::Rig ? Node::Firmware : Node::Rig);
    uint16_t expected = 0;
    for (int dlc : {info.minDlc - 1, info.maxDlc + 1, 9, 15}) {
      if (dlc < 0 || dlc > 15) {
        continue;
      }
      Frame frame = {};
      frame.id = info.id;
      frame.dlc = static_cast<uint8_t>(dlc);
      Message message = {};
      if (dlc > kMaxDataBytes || dlc < info.minDlc || dlc > info.maxDlc) {
        EXPECT_EQ(receiver.accept(frame, 0, message), Error::WrongLength) << "dlc " << dlc;
        EXPECT_EQ(message.kind, MessageKind::None);
        ++expected;
      }
    }
    EXPECT_EQ(receiver.errors().count(Error::WrongLength), expected);
    EXPECT_EQ(receiver.errors().total(), expected);
  }
}

TEST(HilProtocolReceiver, RejectsUnknownIdsAndCountsThem) {
  Receiver receiver(Node::Firmware);
  Message message = {};
  uint16_t unknown = 0;
  for (uint16_t id : {0x000, 0x012, 0x0FF, 0x182, 0x7FF, 0x800, 0xFFFF}) {
    EXPECT_EQ(receiver.accept(makeFrame(id, {0, 0, 0, 0, 0, 0, 0, 0}), 0, message),
              Error::UnknownId)
        << std::hex << id;
    EXPECT_EQ(message.kind, MessageKind::None);
    ++unknown;
  }
  EXPECT_EQ(receiver.errors().count(Error::UnknownId), unknown);
  // And a per-message decoder refuses another message's frame.
  MotorCommand motors = {};
  EXPECT_EQ(decode(makeFrame(kPumpCommandId, {1, 0, 0, 0}), motors), Error::UnknownId);
}

TEST(HilProtocolReceiver, RejectsFramesOfItsOwnSide) {
  Receiver firmware(Node::Firmware);
  Message message = {};
  EXPECT_EQ(firmware.accept(makeFrame(kMotorCommandId, {0, 0, 0, 0, 0, 0}), 0, message),
            Error::WrongDirection);
  Receiver rig(Node::Rig);
  EXPECT_EQ(rig.accept(makeFrame(kEncoderCountsId, {0, 0, 0, 0, 0, 0}), 0, message),
            Error::WrongDirection);
  EXPECT_EQ(firmware.errors().count(Error::WrongDirection), 1);
  EXPECT_EQ(rig.errors().count(Error::WrongDirection), 1);
}

TEST(HilProtocolReceiver, RejectsOutOfRangeFieldsAndForeignVersions) {
  Receiver rig(Node::Rig);
  Message message = {};
  // motor0DutyPermille = 2000 (0x07D0) > 1000.
  EXPECT_EQ(rig.accept(makeFrame(kMotorCommandId, {0xD0, 0x07, 0, 0, 0, 0}), 0, message),
            Error::ValueOutOfRange);
  EXPECT_EQ(message.kind, MessageKind::None);
  // A TickAck of the next protocol version.
  EXPECT_EQ(rig.accept(makeFrame(kTickAckId, {1, 0, 0, 0, kProtocolVersion + 1, 0}), 0, message),
            Error::VersionMismatch);
  EXPECT_EQ(rig.accept(makeFrame(kTickAckId, {1, 0, 0, 0, kProtocolVersion, 3}), 0, message),
            Error::None);
  EXPECT_EQ(message.kind, MessageKind::TickAck);
  EXPECT_EQ(message.tickAck.simTimeMs, 1u);
  EXPECT_EQ(message.tickAck.framesSent, 3);

  Receiver firmware(Node::Firmware);
  EXPECT_EQ(firmware.accept(makeFrame(kTimeSyncId, {0, 0, 0, 0, 0, 0, 1, 0}), 0, message),
            Error::VersionMismatch);
  EXPECT_EQ(firmware.errors().count(Error::VersionMismatch), 1);
  EXPECT_EQ(rig.errors().count(Error::ValueOutOfRange), 1);
  EXPECT_EQ(rig.errors().count(Error::VersionMismatch), 1);
  EXPECT_EQ(rig.errors().total(), 2);
}

TEST(HilProtocolReceiver, ErrorCountersSaturate) {
  ErrorCounters counters;
  for (int i = 0; i < 70000; ++i) {
    counters.record(Error::UnknownId);
  }
  counters.record(Error::None);
  EXPECT_EQ(counters.count(Error::UnknownId), 65535);
  EXPECT_EQ(counters.count(Error::None), 0);
  EXPECT_EQ(counters.total(), 65535);
  counters.clear();
  EXPECT_EQ(counters.total(), 0);
  EXPECT_EQ(counters.count(Error::UnknownId), 0);
}

// ---- Radio packets: segmentation and reassembly ------------------------------------------------

std::vector<uint8_t> packetOf(size_t length) {
  std::vector<uint8_t> bytes(length);
  for (size_t i = 0; i < length; ++i) {
    bytes[i] = static_cast<uint8_t>(0x30 + 7 * i);
  }
  return bytes;
}

std::vector<Frame> segmentRx(const std::vector<uint8_t>& bytes, uint8_t packetId) {
  RadioRxStart start = {};
  start.packetId = packetId;
  start.lengthBytes = static_cast<uint8_t>(bytes.size());
  start.rssiDbm = -97;
  start.lqi = 33;
  start.crcOk = 1;
  PacketSegmenter segmenter;
  EXPECT_EQ(segmenter.begin(start, bytes.data()), Error::None);
  std::vector<Frame> frames;
  Frame frame = {};
  while (segmenter.next(frame)) {
    frames.push_back(frame);
  }
  EXPECT_FALSE(segmenter.hasMore());
  return frames;
}

class HilProtocolPacket : public ::testing::TestWithParam<int> {};

TEST_P(HilProtocolPacket, RxPacketSurvivesSegmentationAndReassembly) {
  const std::vector<uint8_t> bytes = packetOf(static_cast<size_t>(GetParam()));
  const std::vector<Frame> frames = segmentRx(bytes, 3);
  const size_t segments = (bytes.size() + 6) / 7;
  ASSERT_EQ(frames.size(), 1 + segments);
  EXPECT_EQ(segmentCount(static_cast<uint8_t>(bytes.size())), segments);
  EXPECT_EQ(frames[0].id, kRadioRxStartId);
  for (size_t i = 1; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].id, kRadioRxSegmentId);
    const size_t carried = std::min<size_t>(7, bytes.size() - 7 * (i - 1));
    EXPECT_EQ(frames[i].dlc, 1 + carried) << "segment " << i - 1;
    EXPECT_EQ(frames[i].data[0], (i - 1) | (3 << 5));
  }

  Receiver receiver(Node::Firmware);
  Message message = {};
  int delivered = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    ASSERT_EQ(receiver.accept(frames[i], static_cast<uint32_t>(i), message), Error::None);
    if (message.kind != MessageKind::None) {
      ++delivered;
      EXPECT_EQ(i, frames.size() - 1) << "delivered before the last frame";
      EXPECT_EQ(message.kind, MessageKind::RadioRxStart);
      EXPECT_EQ(message.radioRxStart.rssiDbm, -97);
      EXPECT_EQ(message.radioRxStart.lqi, 33);
      EXPECT_EQ(message.radioRxStart.crcOk, 1);
      EXPECT_EQ(message.radioRxStart.packetId, 3);
      ASSERT_EQ(receiver.packetLengthBytes(), bytes.size());
      EXPECT_EQ(std::vector<uint8_t>(receiver.packetBytes(),
                                     receiver.packetBytes() + receiver.packetLengthBytes()),
                bytes);
    }
  }
  EXPECT_EQ(delivered, 1);
  EXPECT_EQ(receiver.errors().total(), 0);
}

TEST_P(HilProtocolPacket, TxPacketSurvivesSegmentationAndReassembly) {
  const std::vector<uint8_t> bytes = packetOf(static_cast<size_t>(GetParam()));
  RadioTxStart start = {};
  start.packetId = 7;
  start.lengthBytes = static_cast<uint8_t>(bytes.size());
  start.txPowerDbm = -16;
  PacketSegmenter segmenter;
  ASSERT_EQ(segmenter.begin(start, bytes.data()), Error::None);
  Receiver rig(Node::Rig);
  Frame frame = {};
  Message message = {};
  int frames = 0;
  int delivered = 0;
  while (segmenter.next(frame)) {
    EXPECT_EQ(frame.id, frames == 0 ? kRadioTxStartId : kRadioTxSegmentId);
    ++frames;
    ASSERT_EQ(rig.accept(frame, 100, message), Error::None);
    if (message.kind == MessageKind::RadioTxStart) {
      ++delivered;
      EXPECT_EQ(message.radioTxStart.txPowerDbm, -16);
      EXPECT_EQ(
          std::vector<uint8_t>(rig.packetBytes(), rig.packetBytes() + rig.packetLengthBytes()),
          bytes);
    }
  }
  EXPECT_EQ(frames, 1 + segmentCount(start.lengthBytes));
  EXPECT_EQ(delivered, 1);
}

INSTANTIATE_TEST_SUITE_P(BoundaryLengths, HilProtocolPacket,
                         ::testing::Values(0, 1, 7, 8, 127, 128));

TEST(HilProtocolSegments, OutOfOrderSegmentDropsThePacket) {
  const std::vector<Frame> frames = segmentRx(packetOf(20), 1);  // start + 3 segments
  Receiver receiver(Node::Firmware);
  Message message = {};
  EXPECT_EQ(receiver.accept(frames[0], 0, message), Error::None);
  EXPECT_EQ(receiver.accept(frames[1], 0, message), Error::None);
  EXPECT_EQ(receiver.accept(frames[3], 0, message), Error::OutOfOrderSegment);  // 1 is missing
  EXPECT_EQ(receiver.accept(frames[2], 0, message), Error::SegmentWithoutStart);
  EXPECT_EQ(message.kind, MessageKind::None);
  EXPECT_EQ(receiver.errors().count(Error::OutOfOrderSegment), 1);
  EXPECT_EQ(receiver.errors().count(Error::SegmentWithoutStart), 1);
  EXPECT_EQ(receiver.errors().total(), 2);
}

TEST(HilProtocolSegments, DuplicateSegmentIsCountedAndDiscarded) {
  const std::vector<uint8_t> bytes = packetOf(20);
  const std::vector<Frame> frames = segmentRx(bytes, 2);
  Receiver receiver(Node::Firmware);
  Message message = {};
  EXPECT_EQ(receiver.accept(frames[0], 0, message), Error::None);
  EXPECT_EQ(receiver.accept(frames[1], 0, message), Error::None);
  Frame duplicate = frames[1];
  duplicate.data[1] = 0xEE;  // a changed copy must not overwrite what was taken
  EXPECT_EQ(receiver.accept(duplicate, 0, message), Error::DuplicateSegment);
  EXPECT_EQ(receiver.accept(frames[2], 0, message), Error::None);
  EXPECT_EQ(receiver.accept(frames[3], 0, message), Error::None);
  EXPECT_EQ(message.kind, MessageKind::RadioRxStart);
  EXPECT_EQ(std::vector<uint8_t>(receiver.packetBytes(), receiver.packetBytes() + 20), bytes);
  EXPECT_EQ(receiver.errors().count(Error::DuplicateSegment), 1);
  EXPECT_EQ(receiver.errors().total(), 1);
}

TEST(HilProtocolSegments, MissingLastSegmentTimesOutOnPoll) {
  const std::vector<Frame> frames = segmentRx(packetOf(20), 4);
  Receiver receiver(Node::Firmware, 10);
  Message message = {};
  EXPECT_EQ(receiver.accept(frames[0], 1000, message), Error::None);
  EXPECT_EQ(receiver.accept(frames[1], 1005, message), Error::None);
  EXPECT_EQ(receiver.accept(frames[2], 1015, message), Error::None);  // gap 10 ms: still in time
  EXPECT_EQ(receiver.poll(1025), Error::None);
  EXPECT_EQ(receiver.poll(1026), Error::SegmentTimeout);
  EXPECT_EQ(receiver.poll(1027), Error::None);  // counted once
  EXPECT_EQ(receiver.accept(frames[3], 1027, message), Error::SegmentWithoutStart);
  EXPECT_EQ(receiver.errors().count(Error::SegmentTimeout), 1);
  EXPECT_EQ(receiver.errors().total(), 2);
}

TEST(HilProtocolSegments, LateSegmentIsRejectedAsTimedOut) {
  const std::vector<Frame> frames = segmentRx(packetOf(20), 4);
  Receiver receiver(Node::Firmware, 10);
  Message message = {};
  EXPECT_EQ(receiver.accept(frames[0], 50, message), Error::None);
  EXPECT_EQ(receiver.accept(frames[1], 61, message), Error::SegmentTimeout);
  EXPECT_EQ(receiver.errors().count(Error::SegmentTimeout), 1);
  // The simulated clock may wrap: a gap across 2^32 ms is measured correctly.
  EXPECT_EQ(receiver.accept(frames[0], 0xFFFFFFFAu, message), Error::None);
  EXPECT_EQ(receiver.accept(frames[1], 2, message), Error::None);
}

TEST(HilProtocolSegments, OverlongSegmentsAreRejected) {
  const std::vector<Frame> frames = segmentRx(packetOf(10), 0);  // start + 7 + 3 bytes
  Receiver receiver(Node::Firmware);
  Message message = {};
  // A last segment carrying 7 bytes where 3 remain.
  EXPECT_EQ(receiver.accept(frames[0], 0, message), Error::None);
  EXPECT_EQ(receiver.accept(frames[1], 0, message), Error::None);
  Frame tooLong = frames[2];
  tooLong.dlc = 8;
  EXPECT_EQ(receiver.accept(tooLong, 0, message), Error::OverlongSegment);
  // A segment number beyond the announced length.
  EXPECT_EQ(receiver.accept(frames[0], 0, message), Error::None);
  EXPECT_EQ(receiver.accept(frames[1], 0, message), Error::None);
  EXPECT_EQ(receiver.accept(makeFrame(kRadioRxSegmentId, {2, 1}), 0, message),
            Error::OverlongSegment);
  // A segment number no packet can have (19..31) fails the table's range.
  EXPECT_EQ(receiver.accept(makeFrame(kRadioRxSegmentId, {31, 1}), 0, message),
            Error::ValueOutOfRange);
  // A short inner segment.
  EXPECT_EQ(receiver.accept(frames[0], 0, message), Error::None);
  Frame tooShort = frames[1];
  tooShort.dlc = 4;
  EXPECT_EQ(receiver.accept(tooShort, 0, message), Error::WrongLength);
  EXPECT_EQ(receiver.errors().count(Error::OverlongSegment), 2);
  EXPECT_EQ(receiver.errors().count(Error::ValueOutOfRange), 1);
  EXPECT_EQ(receiver.errors().count(Error::WrongLength), 1);
  EXPECT_EQ(receiver.errors().total(), 4);
  EXPECT_EQ(message.kind, MessageKind::None);
}

TEST(HilProtocolSegments, OversizePacketIsRefusedOnBothSides) {
  const std::vector<uint8_t> bytes = packetOf(129);
  RadioRxStart start = {};
  start.lengthBytes = 129;
  PacketSegmenter segmenter;
  EXPECT_EQ(segmenter.begin(start, bytes.data()), Error::OversizePacket);
  Frame frame = {};
  EXPECT_FALSE(segmenter.next(frame));

  Receiver receiver(Node::Firmware);
  Message message = {};
  EXPECT_EQ(receiver.accept(makeFrame(kRadioRxStartId, {0, 129, 0, 0}), 0, message),
            Error::OversizePacket);
  EXPECT_EQ(receiver.accept(makeFrame(kRadioRxStartId, {0, 255, 0, 0}), 0, message),
            Error::OversizePacket);
  EXPECT_EQ(receiver.accept(makeFrame(kRadioRxSegmentId, {0, 1, 2, 3, 4, 5, 6, 7}), 0, message),
            Error::SegmentWithoutStart);
  EXPECT_EQ(receiver.errors().count(Error::OversizePacket), 2);
  EXPECT_EQ(receiver.errors().total(), 3);

  PacketReassembler reassembler(10);
  EXPECT_EQ(reassembler.begin(0, 129, 0), Error::OversizePacket);
  EXPECT_FALSE(reassembler.isReceiving());
}

TEST(HilProtocolSegments, SegmentOfAnotherPacketIsCountedAndIgnored) {
  const std::vector<uint8_t> bytes = packetOf(14);
  const std::vector<Frame> frames = segmentRx(bytes, 6);
  const std::vector<Frame> stray = segmentRx(packetOf(14), 5);
  Receiver receiver(Node::Firmware);
  Message message = {};
  EXPECT_EQ(receiver.accept(frames[0], 0, message), Error::None);
  EXPECT_EQ(receiver.accept(stray[1], 0, message), Error::UnexpectedPacketId);
  EXPECT_EQ(receiver.accept(frames[1], 0, message), Error::None);
  EXPECT_EQ(receiver.accept(frames[2], 0, message), Error::None);
  EXPECT_EQ(message.kind, MessageKind::RadioRxStart);
  EXPECT_EQ(receiver.errors().count(Error::UnexpectedPacketId), 1);
  EXPECT_EQ(receiver.errors().total(), 1);
}

TEST(HilProtocolSegments, NewStartAbortsAnUnfinishedPacket) {
  const std::vector<Frame> first = segmentRx(packetOf(30), 0);
  const std::vector<uint8_t> bytes = packetOf(8);
  const std::vector<Frame> second = segmentRx(bytes, 1);
  Receiver receiver(Node::Firmware);
  Message message = {};
  EXPECT_EQ(receiver.accept(first[0], 0, message), Error::None);
  EXPECT_EQ(receiver.accept(first[1], 0, message), Error::None);
  EXPECT_EQ(receiver.accept(second[0], 0, message), Error::PacketAborted);
  EXPECT_EQ(receiver.accept(second[1], 0, message), Error::None);
  EXPECT_EQ(receiver.accept(second[2], 0, message), Error::None);
  ASSERT_EQ(message.kind, MessageKind::RadioRxStart);
  EXPECT_EQ(std::vector<uint8_t>(receiver.packetBytes(), receiver.packetBytes() + 8), bytes);
  EXPECT_EQ(receiver.errors().count(Error::PacketAborted), 1);
  // A zero-length start that aborts is delivered and counted at once.
  EXPECT_EQ(receiver.accept(first[0], 0, message), Error::None);
  EXPECT_EQ(receiver.accept(segmentRx({}, 2)[0], 0, message), Error::PacketAborted);
  EXPECT_EQ(message.kind, MessageKind::RadioRxStart);
  EXPECT_EQ(receiver.packetLengthBytes(), 0);
  EXPECT_EQ(receiver.errors().count(Error::PacketAborted), 2);
}

// ---- The table itself ---------------------------------------------------------------------------

TEST(HilProtocolTable, IdsAreUniqueAscendingAndTimeComesFirst) {
  ASSERT_GT(kMessageCount, 0);
  EXPECT_EQ(kMessageInfo[0].kind, MessageKind::TimeSync);
  for (int i = 1; i < kMessageCount; ++i) {
    EXPECT_LT(kMessageInfo[i - 1].id, kMessageInfo[i].id) << kMessageInfo[i].name;
  }
  int16_t rows = 0;
  for (const MessageInfo& info : kMessageInfo) {
    EXPECT_EQ(info.firstSignal, rows) << info.name;
    rows = static_cast<int16_t>(rows + info.signalCount);
  }
  EXPECT_EQ(rows, kSignalRowCount);
}

TEST(HilProtocolTable, SignalsDoNotOverlapAndFitTheFrame) {
  for (const MessageInfo& info : kMessageInfo) {
    SCOPED_TRACE(info.name);
    uint64_t used = 0;
    for (int16_t row = 0; row < info.signalCount; ++row) {
      const SignalInfo& signal = kSignalInfo[info.firstSignal + row];
      const int bits = signal.bitLength * signal.count;
      ASSERT_LE(signal.startBit + bits, 8 * info.maxDlc) << signal.name;
      const uint64_t mask = (bits == 64 ? ~uint64_t{0} : ((uint64_t{1} << bits) - 1))
                            << signal.startBit;
      EXPECT_EQ(used & mask, 0u) << signal.name << " overlaps";
      used |= mask;
    }
    // The fixed-length messages' minimum DLC covers all their fields.
    if (info.minDlc == info.maxDlc) {
      EXPECT_GT(used >> (8 * info.maxDlc - 8), 0u) << "last byte unused: DLC too long";
    }
  }
}

// ---- The generated .dbc
// ---------------------------------------------------------------------------

std::string runDbcGenerator() {
  std::string text;
  FILE* pipe = popen(PIPENAV_DBC_GEN_PATH, "r");
  if (pipe == nullptr) {
    ADD_FAILURE() << "cannot run " << PIPENAV_DBC_GEN_PATH;
    return text;
  }
  char buffer[4096];
  size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) {
    text.append(buffer, got);
  }
  EXPECT_EQ(pclose(pipe), 0);
  return text;
}

struct DbcSignal {
  int startBit;
  int bitLength;
  char byteOrder;
  char sign;
  std::string factor;
  std::string offset;
  std::string minimum;
  std::string maximum;
  std::string unit;
  std::string receiver;
};

struct DbcMessage {
  std::string name;
  int dlc;
  std::string sender;
  std::map<std::string, DbcSignal> signals;
};

// A strict reader of the BO_/SG_ subset the generator writes; any other line must be a known
// section keyword.
std::map<int, DbcMessage> parseDbc(const std::string& text) {
  std::map<int, DbcMessage> messages;
  std::istringstream lines(text);
  std::string line;
  DbcMessage* current = nullptr;
  while (std::getline(lines, line)) {
    char name[64];
    char sender[64];
    unsigned id = 0;
    int dlc = 0;
    if (std::sscanf(line.c_str(), "BO_ %u %63[^:]: %d %63s", &id, name, &dlc, sender) == 4) {
      EXPECT_EQ(messages.count(static_cast<int>(id)), 0u) << "duplicate BO_ " << id;
      current = &messages[static_cast<int>(id)];
      *current = DbcMessage{name, dlc, sender, {}};
      continue;
    }
    if (line.rfind(" SG_ ", 0) == 0) {
      EXPECT_NE(current, nullptr) << line;
      if (current == nullptr) {
        continue;
      }
      char signalName[64], factor[32], offset[32], minimum[32], maximum[32], unit[32];
      char receiver[64];
      DbcSignal signal = {};
      unit[0] = '\0';
      const int fields = std::sscanf(
          line.c_str(),
          " SG_ %63s : %d|%d@%c%c (%31[^,],%31[^)]) [%31[^|]|%31[^]]] \"%31[^\"]\" %63s",
          signalName, &signal.startBit, &signal.bitLength, &signal.byteOrder, &signal.sign, factor,
          offset, minimum, maximum, unit, receiver);
      if (fields != 11) {
        // An empty unit ("") does not match %[^"]: read the line again without it.
        const int withoutUnit = std::sscanf(
            line.c_str(), " SG_ %63s : %d|%d@%c%c (%31[^,],%31[^)]) [%31[^|]|%31[^]]] \"\" %63s",
            signalName, &signal.startBit, &signal.bitLength, &signal.byteOrder, &signal.sign,
            factor, offset, minimum, maximum, receiver);
        EXPECT_EQ(withoutUnit, 10) << line;
        if (withoutUnit != 10) {
          continue;
        }
        unit[0] = '\0';
      }
      signal.factor = factor;
      signal.offset = offset;
      signal.minimum = minimum;
      signal.maximum = maximum;
      signal.unit = unit;
      signal.receiver = receiver;
      EXPECT_EQ(current->signals.count(signalName), 0u) << "duplicate SG_ " << signalName;
      current->signals[signalName] = signal;
      continue;
    }
    current = nullptr;
    static const char* const kKnown[] = {
        "VERSION ", "NS_ ", "\t", "BS_:", "BU_: ", "CM_ ", "BA_DEF_ ", "BA_DEF_DEF_ ", "BA_ "};
    bool known = line.empty();
    for (const char* prefix : kKnown) {
      known = known || line.rfind(prefix, 0) == 0;
    }
    EXPECT_TRUE(known) << "unexpected .dbc line: " << line;
  }
  return messages;
}

std::string physical(int64_t raw, const char* factor) {
  char text[40];
  std::snprintf(text, sizeof text, "%.12g",
                static_cast<double>(raw) * std::strtod(factor, nullptr));
  return text;
}

TEST(HilProtocolDbc, EveryMessageAndSignalOfTheTableIsInTheDbc) {
  const std::string text = runDbcGenerator();
  ASSERT_FALSE(text.empty());
  EXPECT_NE(text.find("BU_: Rig Firmware\n"), std::string::npos);
  EXPECT_NE(text.find("BA_ \"ProtocolVersion\" " + std::to_string(kProtocolVersion) + ";"),
            std::string::npos);
  const std::map<int, DbcMessage> messages = parseDbc(text);
  ASSERT_EQ(messages.size(), static_cast<size_t>(kMessageCount));
  size_t signalCount = 0;
  for (const MessageInfo& info : kMessageInfo) {
    SCOPED_TRACE(info.name);
    const auto found = messages.find(info.id);
    ASSERT_NE(found, messages.end());
    const DbcMessage& message = found->second;
    EXPECT_EQ(message.name, info.name);
    EXPECT_EQ(message.dlc, info.maxDlc);
    EXPECT_EQ(message.sender, info.sender == Node::Rig ? "Rig" : "Firmware");
    EXPECT_NE(text.find("CM_ BO_ " + std::to_string(info.id) + " \""), std::string::npos);
    for (int16_t row = 0; row < info.signalCount; ++row) {
      const SignalInfo& signal = kSignalInfo[info.firstSignal + row];
      for (int element = 0; element < signal.count; ++element) {
        const std::string name =
            signal.count == 1 ? signal.name : signal.name + std::to_string(element);
        SCOPED_TRACE(name);
        const auto sg = message.signals.find(name);
        ASSERT_NE(sg, message.signals.end());
        EXPECT_EQ(sg->second.startBit, signal.startBit + element * signal.bitLength);
        EXPECT_EQ(sg->second.bitLength, signal.bitLength);
        EXPECT_EQ(sg->second.byteOrder, '1');  // little endian
        EXPECT_EQ(sg->second.sign, signal.isSigned ? '-' : '+');
        EXPECT_EQ(sg->second.factor, signal.factor);
        EXPECT_EQ(sg->second.offset, "0");
        EXPECT_EQ(sg->second.minimum, physical(signal.rawMin, signal.factor));
        EXPECT_EQ(sg->second.maximum, physical(signal.rawMax, signal.factor));
        EXPECT_EQ(sg->second.unit, signal.unit);
        EXPECT_EQ(sg->second.receiver, info.sender == Node::Rig ? "Firmware" : "Rig");
        ++signalCount;
      }
    }
    EXPECT_EQ(message.signals.size(), [&info] {
      size_t elements = 0;
      for (int16_t row = 0; row < info.signalCount; ++row) {
        elements += kSignalInfo[info.firstSignal + row].count;
      }
      return elements;
    }());
  }
  EXPECT_GT(signalCount, static_cast<size_t>(kSignalRowCount));  // arrays add elements
}

TEST(HilProtocolDbc, ScaledLimitsPrintWithoutBinaryNoise) {
  const std::map<int, DbcMessage> messages = parseDbc(runDbcGenerator());
  const DbcSignal& battery = messages.at(kAdcBatteryId).signals.at("batteryMv");
  EXPECT_EQ(battery.maximum, "16.383");
  const DbcSignal& roll = messages.at(kAttitudeId).signals.at("phiCdeg");
  EXPECT_EQ(roll.minimum, "-180");
  EXPECT_EQ(roll.maximum, "180");
  EXPECT_EQ(messages.at(kTimeSyncId).signals.at("simTimeMs").maximum, "4294967295");
}

}  // namespace
