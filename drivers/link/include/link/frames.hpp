// drivers/link/include/link/frames.hpp — the HIL frame set (classic CAN, 11-bit ids) between the
// firmware and the rig, defined once as a table from which the structs, the codec and the .dbc
// are generated.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

// Firmware-safe C++14: avr-gcc 5.4 has no standard C++ headers, so only <stdint.h> is used and
// no limit macros (avr-libc hides them from C++). The descriptive tables at the end are
// constexpr with internal linkage: an image that does not use them carries none of them.
// Contract and rationale: docs/protocol.md.

namespace hil {
namespace protocol {

/// Protocol version carried by TimeSync and TickAck; bump it on any change of the table below.
constexpr uint8_t kProtocolVersion = 3;

/// Classic CAN limits.
constexpr uint8_t kMaxDataBytes = 8;
constexpr uint16_t kMaxStandardId = 0x7FF;

/// Radio packets (CC1200 FIFO size) travel as a start frame and up to kMaxSegments segments.
constexpr uint8_t kMaxPacketBytes = 128;
/// Payload bytes per segment frame (byte 0 is the segment header).
constexpr uint8_t kSegmentPayloadBytes = 7;
constexpr uint8_t kMaxSegments =
    (kMaxPacketBytes + kSegmentPayloadBytes - 1) / kSegmentPayloadBytes;  // 19
/// Packet ids are 3 bits: a sender numbers its packets 0..7 and wraps.
constexpr uint8_t kPacketIdCount = 8;

/// One classic CAN data frame. Bytes at and beyond `dlc` are ignored by every decoder.
struct Frame {
  uint16_t id;                  ///< 11-bit standard identifier, 0..0x7FF
  uint8_t dlc;                  ///< data length code, 0..8 bytes
  uint8_t data[kMaxDataBytes];  ///< payload, little-endian fields (Intel byte order in the .dbc)
};

/// Which side transmits a message.
enum class Node : uint8_t { Rig, Firmware };

// The frame table. Each message is MESSAGE(Type, member, canId, minDlc, maxDlc, sender, comment),
// then its signals, then END(Type). A signal is
//   SIGNAL(Type, field, CType, startBit, bitLength, rawMin, rawMax, factor, unit, comment)
//   ARRAY (Type, field, CType, startBit, bitLength, count, rawMin, rawMax, factor, unit, comment)
// Fields are little-endian bit fields counted from bit 0 of byte 0 (the .dbc's @1 layout).
// The struct field holds the raw integer whose unit is in its name; `factor` and `unit` give the
// physical value that tools show (physical = raw * factor). rawMin..rawMax is the valid range:
// encoders refuse and decoders reject (and count) values outside it. Lower id = higher priority
// on the bus: time first, then actuator commands, motion commands, sensors, radio, status.
// clang-format off
#define PN_HIL_FRAMES(MESSAGE, SIGNAL, ARRAY, END) \
  MESSAGE(TimeSync, timeSync, 0x010, 8, 8, Rig, \
          "Starts a simulated step; in lock-step the firmware runs stepMs ticks, then answers TickAck") \
    SIGNAL(TimeSync, simTimeMs, uint32_t, 0, 32, 0, 4294967295u, "1", "ms", \
           "Simulated time at the start of the step") \
    SIGNAL(TimeSync, protocolVersion, uint8_t, 32, 8, 0, 255, "1", "", \
           "Rig protocol version; must equal the firmware's") \
    SIGNAL(TimeSync, mode, uint8_t, 40, 8, 0, 1, "1", "", "0 = lock-step, 1 = real time") \
    SIGNAL(TimeSync, stepMs, uint16_t, 48, 16, 1, 1000, "1", "ms", \
           "Length of the step the firmware may run before its TickAck") \
  END(TimeSync) \
  MESSAGE(TickAck, tickAck, 0x011, 6, 6, Firmware, \
          "Firmware finished the step that started at simTimeMs; sent after its other frames") \
    SIGNAL(TickAck, simTimeMs, uint32_t, 0, 32, 0, 4294967295u, "1", "ms", \
           "simTimeMs of the TimeSync being answered") \
    SIGNAL(TickAck, protocolVersion, uint8_t, 32, 8, 0, 255, "1", "", \
           "Firmware protocol version") \
    SIGNAL(TickAck, framesSent, uint8_t, 40, 8, 0, 255, "1", "frames", \
           "Frames the firmware sent in this step before this one (saturates at 255)") \
  END(TickAck) \
  MESSAGE(MotorCommand, motorCommand, 0x020, 6, 6, Firmware, \
          "H-bridge duty of the three wheel motors; positive drives the robot forward") \
    SIGNAL(MotorCommand, motor0DutyPermille, int16_t, 0, 16, -1000, 1000, "0.1", "%", \
           "Wheel 0 duty") \
    SIGNAL(MotorCommand, motor1DutyPermille, int16_t, 16, 16, -1000, 1000, "0.1", "%", \
           "Wheel 1 duty") \
    SIGNAL(MotorCommand, motor2DutyPermille, int16_t, 32, 16, -1000, 1000, "0.1", "%", \
           "Wheel 2 duty") \
  END(MotorCommand) \
  MESSAGE(PumpCommand, pumpCommand, 0x021, 4, 4, Firmware, \
          "Micro-pump (mp6) drive: enable, amplitude and frequency") \
    SIGNAL(PumpCommand, enabled, uint8_t, 0, 1, 0, 1, "1", "", "1 = pump runs") \
    SIGNAL(PumpCommand, amplitudeVpp, uint8_t, 8, 8, 0, 250, "1", "Vpp", \
           "Piezo drive amplitude") \
    SIGNAL(PumpCommand, frequencyHz, uint16_t, 16, 16, 0, 300, "1", "Hz", \
           "Piezo drive frequency") \
  END(PumpCommand) \
  MESSAGE(ControlCommand, controlCommand, 0x030, 8, 8, Rig, \
          "Motion command to the robot's controller (robot::MotionCommand): phase, set-points, fitting geometry") \
    SIGNAL(ControlCommand, phase, uint8_t, 0, 8, 0, 3, "1", "", \
           "0 = idle, 1 = track speed, 2 = hold still, 3 = turn (robot::MotionPhase)") \
    SIGNAL(ControlCommand, speedMmps, int16_t, 8, 16, -1500, 1500, "0.001", "m/s", \
           "Track-speed set-point along the pipe, + = forward") \
    SIGNAL(ControlCommand, turnAngleDeg, uint8_t, 24, 8, 0, 180, "1", "deg", \
           "Turn: the fitting's angle") \
    SIGNAL(ControlCommand, turnAzimuthDeg, int16_t, 32, 16, -180, 180, "1", "deg", \
           "Turn: direction about the pipe axis from up towards the robot's right") \
    SIGNAL(ControlCommand, pipeDiameterMm, uint16_t, 48, 10, 0, 1023, "1", "mm", \
           "Inner diameter of the pipe at the fitting; 0 = keep the one in force") \
    SIGNAL(ControlCommand, turnRadiusEighthD, uint8_t, 58, 6, 0, 63, "0.125", "D", \
           "Turn: the fitting's centreline radius in pipe diameters (bend 1.5 D = 12, tee branch 0.75 D = 6); 0 = keep") \
  END(ControlCommand) \
  MESSAGE(ImuAccel, imuAccel, 0x100, 8, 8, Rig, \
          "Accelerometer half of one IMU sample (body frame) and the die temperature") \
    SIGNAL(ImuAccel, sampleSeq, uint8_t, 0, 8, 0, 255, "1", "", \
           "Sample number, equal in the ImuAccel and ImuGyro of one sample") \
    SIGNAL(ImuAccel, accelXMg, int16_t, 8, 16, -32768, 32767, "0.001", "g", "Acceleration x") \
    SIGNAL(ImuAccel, accelYMg, int16_t, 24, 16, -32768, 32767, "0.001", "g", "Acceleration y") \
    SIGNAL(ImuAccel, accelZMg, int16_t, 40, 16, -32768, 32767, "0.001", "g", "Acceleration z") \
    SIGNAL(ImuAccel, dieTemperatureDegC, int8_t, 56, 8, -40, 85, "1", "degC", \
           "IMU die temperature") \
  END(ImuAccel) \
  MESSAGE(ImuGyro, imuGyro, 0x101, 7, 7, Rig, "Gyroscope half of one IMU sample (body frame)") \
    SIGNAL(ImuGyro, sampleSeq, uint8_t, 0, 8, 0, 255, "1", "", "Sample number, see ImuAccel") \
    SIGNAL(ImuGyro, gyroXCdps, int16_t, 8, 16, -32768, 32767, "0.01", "deg/s", "Rate about x") \
    SIGNAL(ImuGyro, gyroYCdps, int16_t, 24, 16, -32768, 32767, "0.01", "deg/s", "Rate about y") \
    SIGNAL(ImuGyro, gyroZCdps, int16_t, 40, 16, -32768, 32767, "0.01", "deg/s", "Rate about z") \
  END(ImuGyro) \
  MESSAGE(EncoderCounts, encoderCounts, 0x102, 6, 6, Rig, \
          "Cumulative quadrature counts of the three wheels; they wrap, take differences") \
    SIGNAL(EncoderCounts, wheel0Counts, int16_t, 0, 16, -32768, 32767, "1", "counts", \
           "Wheel 0 position") \
    SIGNAL(EncoderCounts, wheel1Counts, int16_t, 16, 16, -32768, 32767, "1", "counts", \
           "Wheel 1 position") \
    SIGNAL(EncoderCounts, wheel2Counts, int16_t, 32, 16, -32768, 32767, "1", "counts", \
           "Wheel 2 position") \
  END(EncoderCounts) \
  MESSAGE(AdcBattery, adcBattery, 0x103, 8, 8, Rig, \
          "Battery voltage and the five 10-bit water-quality ADC readings") \
    SIGNAL(AdcBattery, batteryMv, uint16_t, 0, 14, 0, 16383, "0.001", "V", "Battery voltage") \
    ARRAY(AdcBattery, waterRaw, uint16_t, 14, 10, 5, 0, 1023, "1", "LSB", \
          "Water-quality sensor ADC reading") \
  END(AdcBattery) \
  MESSAGE(Rangefinder, rangefinder, 0x104, 3, 3, Rig, "Forward rangefinder reading") \
    SIGNAL(Rangefinder, distanceMm, uint16_t, 0, 16, 0, 65535, "0.001", "m", \
           "Distance to the nearest target ahead") \
    SIGNAL(Rangefinder, status, uint8_t, 16, 8, 0, 2, "1", "", \
           "0 = valid, 1 = no target in range, 2 = sensor fault") \
  END(Rangefinder) \
  MESSAGE(RadioRxStart, radioRxStart, 0x180, 4, 4, Rig, \
          "A radio packet received by the robot's CC1200 begins; RadioRxSegment frames follow") \
    SIGNAL(RadioRxStart, packetId, uint8_t, 0, 3, 0, 7, "1", "", "Packet number, wraps") \
    SIGNAL(RadioRxStart, lengthBytes, uint8_t, 8, 8, 0, 128, "1", "bytes", "Packet length") \
    SIGNAL(RadioRxStart, rssiDbm, int8_t, 16, 8, -128, 127, "1", "dBm", \
           "RSSI at sync (CC1200 appended status byte 1)") \
    SIGNAL(RadioRxStart, lqi, uint8_t, 24, 7, 0, 127, "1", "", \
           "Link quality indicator, lower is better (status byte 2 bits 6:0)") \
    SIGNAL(RadioRxStart, crcOk, uint8_t, 31, 1, 0, 1, "1", "", "CRC_OK (status byte 2 bit 7)") \
  END(RadioRxStart) \
  MESSAGE(RadioRxSegment, radioRxSegment, 0x181, 2, 8, Rig, \
          "7 bytes of the received packet; DLC = 1 + bytes carried (the last one may be short)") \
    SIGNAL(RadioRxSegment, segmentIndex, uint8_t, 0, 5, 0, 18, "1", "", \
           "Segment number; carries packet bytes 7*segmentIndex and on") \
    SIGNAL(RadioRxSegment, packetId, uint8_t, 5, 3, 0, 7, "1", "", "Packet number of the start") \
    ARRAY(RadioRxSegment, payload, uint8_t, 8, 8, 7, 0, 255, "1", "", "Packet byte") \
  END(RadioRxSegment) \
  MESSAGE(RadioTxStart, radioTxStart, 0x1A0, 3, 3, Firmware, \
          "The robot transmits a radio packet; RadioTxSegment frames follow") \
    SIGNAL(RadioTxStart, packetId, uint8_t, 0, 3, 0, 7, "1", "", "Packet number, wraps") \
    SIGNAL(RadioTxStart, lengthBytes, uint8_t, 8, 8, 0, 128, "1", "bytes", "Packet length") \
    SIGNAL(RadioTxStart, txPowerDbm, int8_t, 16, 8, -16, 14, "1", "dBm", \
           "CC1200 output power setting") \
  END(RadioTxStart) \
  MESSAGE(RadioTxSegment, radioTxSegment, 0x1A1, 2, 8, Firmware, \
          "7 bytes of the transmitted packet; DLC = 1 + bytes carried") \
    SIGNAL(RadioTxSegment, segmentIndex, uint8_t, 0, 5, 0, 18, "1", "", "Segment number") \
    SIGNAL(RadioTxSegment, packetId, uint8_t, 5, 3, 0, 7, "1", "", "Packet number of the start") \
    ARRAY(RadioTxSegment, payload, uint8_t, 8, 8, 7, 0, 255, "1", "", "Packet byte") \
  END(RadioTxSegment) \
  MESSAGE(FirmwareStatus, firmwareStatus, 0x300, 8, 8, Firmware, \
          "Navigator phase, relay node in reach and health of the firmware") \
    SIGNAL(FirmwareStatus, phase, uint8_t, 0, 8, 0, 5, "1", "", \
           "Operation-procedure step 1..5, 0 = not started") \
    SIGNAL(FirmwareStatus, rna, uint8_t, 8, 8, 0, 255, "1", "", \
           "Relay node address last heard, 0 = none") \
    SIGNAL(FirmwareStatus, flags, uint8_t, 16, 8, 0, 255, "1", "", \
           "bit 0 failsafe, bit 1 low battery, bit 2 mission loaded") \
    SIGNAL(FirmwareStatus, cpuLoadPercent, uint8_t, 24, 8, 0, 100, "1", "%", \
           "Share of the last second spent in tasks and ISRs") \
    SIGNAL(FirmwareStatus, lastAssertId, uint16_t, 32, 16, 0, 65535, "1", "", \
           "Id of the assertion that caused the last reset, 0 = none") \
    SIGNAL(FirmwareStatus, protocolErrors, uint16_t, 48, 16, 0, 65535, "1", "frames", \
           "Frames the firmware's decoder rejected since start (saturates)") \
  END(FirmwareStatus) \
  MESSAGE(StateEstimate, stateEstimate, 0x301, 6, 6, Firmware, \
          "Observer output along the pipe") \
    SIGNAL(StateEstimate, distanceMm, int32_t, 0, 32, -2147483647 - 1, 2147483647, "0.001", "m", \
           "Distance travelled from the launch point") \
    SIGNAL(StateEstimate, speedMmps, int16_t, 32, 16, -32768, 32767, "0.001", "m/s", \
           "Linear speed along the pipe") \
  END(StateEstimate) \
  MESSAGE(Attitude, attitude, 0x302, 8, 8, Firmware, \
          "Observer output: the stabilising states phi (about z) and psi (about y) of frame B") \
    SIGNAL(Attitude, phiCdeg, int16_t, 0, 16, -18000, 18000, "0.01", "deg", "Tilt about z of frame B") \
    SIGNAL(Attitude, psiCdeg, int16_t, 16, 16, -18000, 18000, "0.01", "deg", "Tilt about y of frame B") \
    SIGNAL(Attitude, phiRateCdps, int16_t, 32, 16, -32768, 32767, "0.01", "deg/s", \
           "Rate of phi") \
    SIGNAL(Attitude, psiRateCdps, int16_t, 48, 16, -32768, 32767, "0.01", "deg/s", \
           "Rate of psi") \
  END(Attitude) \
  MESSAGE(TaskStats, taskStats, 0x303, 8, 8, Firmware, \
          "Timing of one kernel task; the firmware cycles through its task table") \
    SIGNAL(TaskStats, taskIndex, uint8_t, 0, 8, 0, 15, "1", "", "Row of the task table") \
    SIGNAL(TaskStats, lastUs, uint16_t, 8, 16, 0, 65535, "1", "us", \
           "Execution time of the latest run (saturates)") \
    SIGNAL(TaskStats, maxUs, uint16_t, 24, 16, 0, 65535, "1", "us", \
           "Longest execution time seen (saturates)") \
    SIGNAL(TaskStats, budgetOverruns, uint16_t, 40, 16, 0, 65535, "1", "runs", \
           "Runs longer than the budget (saturates)") \
    SIGNAL(TaskStats, deadlineMisses, uint8_t, 56, 8, 0, 255, "1", "runs", \
           "Releases completed late (saturates)") \
  END(TaskStats)
// clang-format on

/// Identifiers, named k<Type>Id.
#define PN_HIL_ID(Type, member, canId, minDlc, maxDlc, sender, comment) \
  constexpr uint16_t k##Type##Id = (canId);
#define PN_HIL_IGNORE_SIGNAL(...)
#define PN_HIL_IGNORE_END(Type)
PN_HIL_FRAMES(PN_HIL_ID, PN_HIL_IGNORE_SIGNAL, PN_HIL_IGNORE_SIGNAL, PN_HIL_IGNORE_END)
#undef PN_HIL_ID

/// One struct per message, fields as in the table (raw integers, units in the names).
#define PN_HIL_STRUCT_BEGIN(Type, member, canId, minDlc, maxDlc, sender, comment) struct Type {
#define PN_HIL_STRUCT_FIELD(Type, field, CType, start, bits, rawMin, rawMax, factor, unit, text) \
  CType field;
#define PN_HIL_STRUCT_ARRAY(Type, field, CType, start, bits, count, rawMin, rawMax, factor, unit, \
                            text)                                                                 \
  CType field[count];
#define PN_HIL_STRUCT_END(Type) \
  }                             \
  ;
PN_HIL_FRAMES(PN_HIL_STRUCT_BEGIN, PN_HIL_STRUCT_FIELD, PN_HIL_STRUCT_ARRAY, PN_HIL_STRUCT_END)
#undef PN_HIL_STRUCT_BEGIN
#undef PN_HIL_STRUCT_FIELD
#undef PN_HIL_STRUCT_ARRAY
#undef PN_HIL_STRUCT_END

/// Every message type, in table order; None marks "no message".
#define PN_HIL_KIND(Type, member, canId, minDlc, maxDlc, sender, comment) Type,
enum class MessageKind : uint8_t {
  None,
  PN_HIL_FRAMES(PN_HIL_KIND, PN_HIL_IGNORE_SIGNAL, PN_HIL_IGNORE_SIGNAL, PN_HIL_IGNORE_END)
};
#undef PN_HIL_KIND

namespace detail {
// Signal rows are numbered in table order; each message's rows are [kFirst<T>, kEnd<T>).
#define PN_HIL_INDEX_BEGIN(Type, member, canId, minDlc, maxDlc, sender, comment) \
  kFirst##Type, kBefore##Type = kFirst##Type - 1,
#define PN_HIL_INDEX_SIGNAL(Type, field, ...) kRow##Type##_##field,
#define PN_HIL_INDEX_END(Type) kEnd##Type, kAfter##Type = kEnd##Type - 1,
enum SignalRow : int16_t {
  PN_HIL_FRAMES(PN_HIL_INDEX_BEGIN, PN_HIL_INDEX_SIGNAL, PN_HIL_INDEX_SIGNAL, PN_HIL_INDEX_END)
      kSignalRowCount
};
#undef PN_HIL_INDEX_BEGIN
#undef PN_HIL_INDEX_SIGNAL
#undef PN_HIL_INDEX_END

/// True if the raw range fits `bits` bits of the given signedness (compile-time check only).
constexpr bool rangeFits(int64_t rawMin, int64_t rawMax, uint8_t bits, bool isSigned) {
  return rawMin <= rawMax && (isSigned ? (rawMin >= -(int64_t{1} << (bits - 1)) &&
                                          rawMax <= (int64_t{1} << (bits - 1)) - 1)
                                       : (rawMin >= 0 && rawMax <= (int64_t{1} << bits) - 1));
}

template <typename T>
struct FieldTraits;
template <>
struct FieldTraits<uint8_t> {
  static constexpr bool kSigned = false;
  static constexpr uint8_t kBits = 8;
};
template <>
struct FieldTraits<int8_t> {
  static constexpr bool kSigned = true;
  static constexpr uint8_t kBits = 8;
};
template <>
struct FieldTraits<uint16_t> {
  static constexpr bool kSigned = false;
  static constexpr uint8_t kBits = 16;
};
template <>
struct FieldTraits<int16_t> {
  static constexpr bool kSigned = true;
  static constexpr uint8_t kBits = 16;
};
template <>
struct FieldTraits<uint32_t> {
  static constexpr bool kSigned = false;
  static constexpr uint8_t kBits = 32;
};
template <>
struct FieldTraits<int32_t> {
  static constexpr bool kSigned = true;
  static constexpr uint8_t kBits = 32;
};
}  // namespace detail

// Table consistency, checked by the compiler on both targets.
#define PN_HIL_CHECK_MESSAGE(Type, member, canId, minDlc, maxDlc, sender, comment)           \
  static_assert((canId) <= kMaxStandardId, #Type ": id must be 11 bits");                    \
  static_assert((minDlc) <= (maxDlc) && (maxDlc) <= kMaxDataBytes, #Type ": DLC range bad"); \
  static_assert(detail::kEnd##Type - detail::kFirst##Type > 0, #Type ": no signals");
#define PN_HIL_CHECK_ARRAY(Type, field, CType, start, bits, count, rawMin, rawMax, factor, unit, \
                           text)                                                                 \
  static_assert((bits) >= 1 && (bits) <= detail::FieldTraits<CType>::kBits,                      \
                #Type "." #field ": bit length exceeds its type");                               \
  static_assert((start) + (bits) * (count) <= 8 * (kMaxDlc##Type),                               \
                #Type "." #field ": beyond the frame");                                          \
  static_assert(                                                                                 \
      detail::rangeFits((rawMin), (rawMax), (bits), detail::FieldTraits<CType>::kSigned),        \
      #Type "." #field ": raw range does not fit its bits");
#define PN_HIL_CHECK_SIGNAL(Type, field, CType, start, bits, rawMin, rawMax, factor, unit, text) \
  PN_HIL_CHECK_ARRAY(Type, field, CType, start, bits, 1, rawMin, rawMax, factor, unit, text)
#define PN_HIL_MAX_DLC(Type, member, canId, minDlc, maxDlc, sender, comment) \
  constexpr uint8_t kMaxDlc##Type = (maxDlc);
namespace detail {
PN_HIL_FRAMES(PN_HIL_MAX_DLC, PN_HIL_IGNORE_SIGNAL, PN_HIL_IGNORE_SIGNAL, PN_HIL_IGNORE_END)
PN_HIL_FRAMES(PN_HIL_CHECK_MESSAGE, PN_HIL_CHECK_SIGNAL, PN_HIL_CHECK_ARRAY, PN_HIL_IGNORE_END)
}  // namespace detail
#undef PN_HIL_MAX_DLC
#undef PN_HIL_CHECK_MESSAGE
#undef PN_HIL_CHECK_SIGNAL
#undef PN_HIL_CHECK_ARRAY

/// One signal row of the table, for the .dbc generator, the tests and host tools.
struct SignalInfo {
  const char* name;     ///< field name; an array row stands for name0..name<count-1>
  uint8_t startBit;     ///< first bit, counted from bit 0 of byte 0 (little-endian)
  uint8_t bitLength;    ///< bits per element, 1..32
  uint8_t count;        ///< elements (1 for a scalar); element i starts at startBit + i*bitLength
  bool isSigned;        ///< two's complement
  int64_t rawMin;       ///< smallest valid raw value
  int64_t rawMax;       ///< largest valid raw value
  const char* factor;   ///< physical = raw * factor, as a decimal literal ("0.01")
  const char* unit;     ///< unit of the physical value ("deg/s"), may be empty
  const char* comment;  ///< one line
};

/// One message row of the table.
struct MessageInfo {
  const char* name;     ///< type name, also the .dbc message name
  MessageKind kind;     ///< the matching MessageKind
  uint16_t id;          ///< 11-bit identifier
  uint8_t minDlc;       ///< shortest valid DLC
  uint8_t maxDlc;       ///< longest valid DLC (the DLC in the .dbc)
  Node sender;          ///< transmitting side
  int16_t firstSignal;  ///< index of its first row in kSignalInfo
  int16_t signalCount;  ///< number of its rows
  const char* comment;  ///< one line
};

#define PN_HIL_SIGNAL_INFO_ARRAY(Type, field, CType, start, bits, count, rawMin, rawMax, factor, \
                                 unit, text)                                                     \
  {#field,   (start),  (bits),   (count), detail::FieldTraits<CType>::kSigned,                   \
   (rawMin), (rawMax), (factor), (unit),  (text)},
#define PN_HIL_SIGNAL_INFO(Type, field, CType, start, bits, rawMin, rawMax, factor, unit, text) \
  PN_HIL_SIGNAL_INFO_ARRAY(Type, field, CType, start, bits, 1, rawMin, rawMax, factor, unit, text)
#define PN_HIL_IGNORE_MESSAGE(...)
/// Every signal row in table order.
constexpr SignalInfo kSignalInfo[] = {PN_HIL_FRAMES(PN_HIL_IGNORE_MESSAGE, PN_HIL_SIGNAL_INFO,
                                                    PN_HIL_SIGNAL_INFO_ARRAY, PN_HIL_IGNORE_END)};
#undef PN_HIL_SIGNAL_INFO_ARRAY
#undef PN_HIL_SIGNAL_INFO

#define PN_HIL_MESSAGE_INFO(Type, member, canId, minDlc, maxDlc, sender, text) \
  {#Type,                                                                      \
   MessageKind::Type,                                                          \
   (canId),                                                                    \
   (minDlc),                                                                   \
   (maxDlc),                                                                   \
   Node::sender,                                                               \
   detail::kFirst##Type,                                                       \
   detail::kEnd##Type - detail::kFirst##Type,                                  \
   (text)},
/// Every message in table order (ascending id, so ascending priority number).
constexpr MessageInfo kMessageInfo[] = {PN_HIL_FRAMES(PN_HIL_MESSAGE_INFO, PN_HIL_IGNORE_SIGNAL,
                                                      PN_HIL_IGNORE_SIGNAL, PN_HIL_IGNORE_END)};
#undef PN_HIL_MESSAGE_INFO

constexpr uint8_t kMessageCount = sizeof(kMessageInfo) / sizeof(kMessageInfo[0]);
constexpr int16_t kSignalRowCount = detail::kSignalRowCount;
static_assert(sizeof(kSignalInfo) / sizeof(kSignalInfo[0]) == detail::kSignalRowCount,
              "signal rows and their index disagree");

#undef PN_HIL_IGNORE_MESSAGE
#undef PN_HIL_IGNORE_SIGNAL
#undef PN_HIL_IGNORE_END

}  // namespace protocol
}  // namespace hil
