# tests/unit/hil/python/test_codec_bindings.py — the HIL frame codec through pipenav_hil with
# python-can messages: every frame type round-trips and matches the table's bit layout, malformed
# frames raise naming the error kind, radio packets segment and reassemble, bad segments count.
# SPDX-License-Identifier: Apache-2.0
"""Tests of the message, encode/decode, segment and Receiver bindings of pipenav_hil."""
from types import ModuleType
from typing import Any, Dict, List, Tuple

import can
import pytest

MESSAGE_NAMES = [
    "TimeSync", "TickAck", "MotorCommand", "PumpCommand", "ControlCommand", "ImuAccel",
    "ImuGyro", "EncoderCounts", "AdcBattery", "Rangefinder", "RadioRxStart", "RadioRxSegment",
    "RadioTxStart", "RadioTxSegment", "FirmwareStatus", "StateEstimate", "Attitude", "TaskStats",
]


def _values(signal: Dict[str, Any], pattern: str) -> Any:
    """A field value for `signal`: its raw minimum, maximum, or a spread of in-range values."""
    low, high = signal["raw_min"], signal["raw_max"]
    if pattern == "min":
        elements = [low] * signal["count"]
    elif pattern == "max":
        elements = [high] * signal["count"]
    else:
        span = high - low + 1
        elements = [low + (37 * i + 11 + span // 3) % span for i in range(signal["count"])]
    return elements if signal["count"] > 1 else elements[0]


def _message(message_type: Any, pattern: str) -> Any:
    """A message of `message_type` with every field set by `pattern`."""
    return message_type(**{s["name"]: _values(s, pattern) for s in message_type.SIGNALS})


def _packed(message: Any) -> bytes:
    """The frame bytes computed here from SIGNALS: little-endian bit fields (the .dbc's @1)."""
    bits = 0
    for signal in type(message).SIGNALS:
        value = getattr(message, signal["name"])
        elements = value if signal["count"] > 1 else [value]
        mask = (1 << signal["bit_length"]) - 1
        for index, element in enumerate(elements):
            bits |= (element & mask) << (signal["start_bit"] + index * signal["bit_length"])
    return bits.to_bytes(type(message).MAX_DLC, "little")


def _can(can_id: int, data: bytes) -> can.Message:
    """A classic CAN data frame as the rig's python-can bus gives it."""
    return can.Message(arbitration_id=can_id, data=data, is_extended_id=False)


def _frames(frames: List[Tuple[int, bytes]]) -> List[can.Message]:
    """(can_id, data) pairs as python-can messages."""
    return [_can(can_id, data) for can_id, data in frames]


def _packet(length: int) -> bytes:
    """A radio packet of `length` distinct-looking bytes."""
    return bytes((7 * i + 3) & 0xFF for i in range(length))


def test_protocol_constants(hil: ModuleType) -> None:
    """The protocol's constants and the message classes' table attributes."""
    assert hil.PROTOCOL_VERSION == 3
    assert (hil.MAX_PACKET_BYTES, hil.SEGMENT_PAYLOAD_BYTES, hil.MAX_SEGMENTS) == (128, 7, 19)
    assert hil.DEFAULT_SEGMENT_GAP_TIMEOUT_MS == 20
    assert [t.NAME for t in hil.MESSAGE_TYPES] == MESSAGE_NAMES
    assert [t.__name__ for t in hil.MESSAGE_TYPES] == MESSAGE_NAMES
    assert hil.message_type(0x102) is hil.EncoderCounts
    assert hil.message_type(0x555) is None
    assert (hil.TimeSync.ID, hil.TimeSync.MIN_DLC, hil.TimeSync.SENDER) == (0x010, 8, hil.Node.Rig)
    assert hil.TimeSync.FIELDS == ("simTimeMs", "protocolVersion", "mode", "stepMs")
    step = hil.TimeSync.SIGNALS[3]
    assert (step["name"], step["start_bit"], step["bit_length"]) == ("stepMs", 48, 16)
    assert (step["raw_min"], step["raw_max"], step["unit"]) == (1, 1000, "ms")
    assert hil.Attitude.SIGNALS[0]["factor"] == pytest.approx(0.01)


# Worked examples from docs/protocol.md's layout, byte by byte.
KNOWN_FRAMES = [
    (
        "TimeSync",
        {"simTimeMs": 0x12345678, "protocolVersion": 1, "mode": 1, "stepMs": 10},
        0x010,
        "78 56 34 12 01 01 0a 00",
    ),
    (
        "MotorCommand",
        {"motor0DutyPermille": -1000, "motor1DutyPermille": 500, "motor2DutyPermille": 0},
        0x020,
        "18 fc f4 01 00 00",
    ),
    (
        "AdcBattery",
        {"batteryMv": 12000, "waterRaw": [1023, 0, 1, 512, 3]},
        0x103,
        "e0 ee ff 00 04 00 e0 00",
    ),
    (
        "RadioRxStart",
        {"packetId": 5, "lengthBytes": 128, "rssiDbm": -70, "lqi": 20, "crcOk": 1},
        0x180,
        "05 80 ba 94",
    ),
    ("PumpCommand", {"enabled": 1, "amplitudeVpp": 250, "frequencyHz": 300}, 0x021, "01 fa 2c 01"),
]


@pytest.mark.parametrize("name,fields,can_id,data", KNOWN_FRAMES, ids=[k[0] for k in KNOWN_FRAMES])
def test_known_frames(
    hil: ModuleType, name: str, fields: Dict[str, Any], can_id: int, data: str
) -> None:
    """Worked examples encode to the documented bytes and decode back."""
    message = getattr(hil, name)(**fields)
    assert hil.encode(message) == (can_id, bytes.fromhex(data))
    assert hil.decode(can_id, bytes.fromhex(data)) == message


@pytest.mark.parametrize("pattern", ["min", "max", "spread"])
@pytest.mark.parametrize("name", MESSAGE_NAMES)
def test_every_frame_type_round_trips_through_python_can(
    hil: ModuleType, name: str, pattern: str
) -> None:
    """Each message at its raw minimum, maximum and a spread of values: encode matches the bit
    layout of SIGNALS, and a can.Message of it decodes to the same message.
    """
    message = _message(getattr(hil, name), pattern)
    can_id, data = hil.encode(message)
    assert can_id == type(message).ID
    assert data == _packed(message)
    frame = _can(can_id, data)
    assert frame.dlc == type(message).MAX_DLC and not frame.is_extended_id
    decoded = hil.decode(frame.arbitration_id, frame.data)
    assert type(decoded) is type(message)
    assert decoded == message
    assert decoded.as_dict() == message.as_dict()
    assert hil.decode(frame) == message


def test_message_objects_behave_like_dataclasses(hil: ModuleType) -> None:
    """Construction by position and name, equality, repr, as_dict and field checks."""
    sync = hil.TimeSync(100, hil.PROTOCOL_VERSION, stepMs=10)
    assert (sync.simTimeMs, sync.protocolVersion, sync.mode, sync.stepMs) == (
        100, hil.PROTOCOL_VERSION, 0, 10
    )
    assert repr(sync) == (
        f"TimeSync(simTimeMs=100, protocolVersion={hil.PROTOCOL_VERSION}, mode=0, stepMs=10)"
    )
    assert sync == hil.TimeSync(**sync.as_dict())
    assert sync != hil.TimeSync(101, hil.PROTOCOL_VERSION, 0, 10)
    sync.mode = 1
    assert sync.as_dict()["mode"] == 1
    segment = hil.RadioTxSegment(segmentIndex=2, packetId=1, payload=b"abcdefg")
    assert segment.payload == list(b"abcdefg")
    with pytest.raises(TypeError, match="no field 'speed'"):
        hil.TimeSync(speed=1)
    with pytest.raises(TypeError, match="given twice"):
        hil.TimeSync(1, simTimeMs=2)
    with pytest.raises(ValueError, match=r"TimeSync\.mode: 300 does not fit"):
        sync.mode = 300
    with pytest.raises(TypeError, match=r"TimeSync\.stepMs takes an integer"):
        sync.stepMs = 1.5
    with pytest.raises(ValueError, match=r"payload takes 7 values, not 3"):
        segment.payload = [1, 2, 3]
    with pytest.raises(TypeError, match="not <class 'dict'>"):
        hil.encode({"simTimeMs": 1})


def _protocol_error(hil: ModuleType, kind: str, call: Any, *args: Any) -> Any:
    """Calls `call(*args)`, expects ProtocolError of `kind` and returns it."""
    with pytest.raises(hil.ProtocolError) as caught:
        call(*args)
    assert caught.value.kind == getattr(hil.Error, kind)
    assert str(caught.value).startswith(kind + ": ")
    assert isinstance(caught.value, ValueError)
    return caught.value


@pytest.mark.parametrize("name", MESSAGE_NAMES)
def test_wrong_length_is_rejected(hil: ModuleType, name: str) -> None:
    """A DLC outside the message's range raises WrongLength for every frame type."""
    message_type = getattr(hil, name)
    _, data = hil.encode(_message(message_type, "min"))
    short = _can(message_type.ID, data[: message_type.MIN_DLC - 1])
    error = _protocol_error(hil, "WrongLength", hil.decode, short)
    assert f"DLC {message_type.MIN_DLC - 1} outside" in str(error)
    assert error.can_id == message_type.ID
    if message_type.MAX_DLC < 8:
        _protocol_error(hil, "WrongLength", hil.decode, message_type.ID, data + b"\x00")


def test_malformed_frames_raise_naming_the_error(hil: ModuleType) -> None:
    """Unknown, non-standard and extended ids, long frames and out-of-range fields raise."""
    error = _protocol_error(hil, "UnknownId", hil.decode, 0x555, b"\x00" * 8)
    assert "0x555 is not in the frame table" in str(error) and error.can_id == 0x555
    _protocol_error(hil, "UnknownId", hil.decode, 0x800, b"")
    _protocol_error(hil, "UnknownId", hil.decode, -1, b"")
    extended = can.Message(arbitration_id=0x010, data=bytes(8), is_extended_id=True)
    assert "extended" in str(_protocol_error(hil, "UnknownId", hil.decode, extended))
    _protocol_error(hil, "WrongLength", hil.decode, 0x010, bytes(9))
    # stepMs = 0 is outside 1..1000.
    error = _protocol_error(hil, "ValueOutOfRange", hil.decode, 0x010, bytes(8))
    assert "TimeSync.stepMs = 0 outside 1..1000" in str(error)
    error = _protocol_error(hil, "ValueOutOfRange", hil.decode, 0x104, b"\x00\x00\x03")
    assert "Rangefinder.status = 3 outside 0..2" in str(error)
    with pytest.raises(TypeError):
        hil.decode(0x010, [0] * 8)


def test_encode_refuses_out_of_range_fields(hil: ModuleType) -> None:
    """encode() names the field (and array element) outside its raw range."""
    error = _protocol_error(
        hil, "ValueOutOfRange", hil.encode, hil.MotorCommand(motor1DutyPermille=1001)
    )
    assert "MotorCommand.motor1DutyPermille = 1001 outside -1000..1000" in str(error)
    error = _protocol_error(
        hil, "ValueOutOfRange", hil.encode, hil.AdcBattery(waterRaw=[0, 0, 1024, 0, 0])
    )
    assert "AdcBattery.waterRaw[2] = 1024 outside 0..1023" in str(error)


def _receive(receiver: Any, frames: List[can.Message], now_ms: int = 0) -> List[Any]:
    """Feeds `frames` to `receiver` at `now_ms`; returns what it made of each."""
    return [receiver.accept(frame, now_ms) for frame in frames]


def test_a_128_byte_packet_segments_and_reassembles(hil: ModuleType) -> None:
    """A full FIFO packet is a start and 19 segments (the last DLC 3) and reassembles."""
    data = _packet(128)
    start = hil.RadioRxStart(packetId=5, lengthBytes=128, rssiDbm=-70, lqi=20, crcOk=1)
    frames = hil.segment(start, data)
    assert len(frames) == 1 + hil.segment_count(128) == 20
    assert frames[0] == hil.encode(start)
    assert {can_id for can_id, _ in frames[1:]} == {hil.RadioRxSegment.ID}
    assert [len(d) for _, d in frames[1:]] == [8] * 18 + [3]
    assert b"".join(d[1:] for _, d in frames[1:]) == data
    assert [hil.decode(*f).segmentIndex for f in frames[1:]] == list(range(19))

    firmware = hil.Receiver(hil.Node.Firmware)
    results = _receive(firmware, _frames(frames), now_ms=1000)
    assert all(r.error == hil.Error.NoError for r in results)
    assert all(r.message is None and r.packet is None for r in results[:-1])
    assert results[-1].message == start
    assert results[-1].packet == data
    assert firmware.errors.total == 0


def test_transmitted_packets_reassemble_at_the_rig(hil: ModuleType) -> None:
    """The robot's RadioTx frames reassemble at the rig; a zero-length packet is its start."""
    data = _packet(45)
    start = hil.RadioTxStart(packetId=7, lengthBytes=45, txPowerDbm=14)
    rig = hil.Receiver(hil.Node.Rig, segment_gap_timeout_ms=5)
    results = [
        rig.accept(can_id, data_bytes, ms)
        for ms, (can_id, data_bytes) in enumerate(hil.segment(start, data))
    ]
    assert results[-1].message == start and results[-1].packet == data
    empty = hil.segment(hil.RadioTxStart(packetId=0, lengthBytes=0), b"")
    assert len(empty) == 1
    delivered = rig.accept(*empty[0], 100)
    assert delivered.packet == b"" and isinstance(delivered.message, hil.RadioTxStart)


def test_out_of_order_segments_are_rejected_and_counted(hil: ModuleType) -> None:
    """A gap drops the packet (OutOfOrderSegment); its later segments have no start."""
    frames = _frames(hil.segment(hil.RadioRxStart(packetId=1, lengthBytes=30), _packet(30)))
    firmware = hil.Receiver(hil.Node.Firmware)
    start, first, skipping, late, after = _receive(
        firmware, [frames[0], frames[1], frames[3], frames[2], frames[4]]
    )
    assert start.error == first.error == hil.Error.NoError
    assert skipping.error == hil.Error.OutOfOrderSegment  # segment 2 right after segment 0
    assert late.error == after.error == hil.Error.SegmentWithoutStart  # the packet was dropped
    assert all(r.packet is None for r in (start, first, skipping, late, after))
    errors = firmware.errors
    assert errors.count(hil.Error.OutOfOrderSegment) == 1
    assert errors.count(hil.Error.SegmentWithoutStart) == 2
    assert errors.total == 3
    assert errors.as_dict()["OutOfOrderSegment"] == 1
    assert "OutOfOrderSegment=1" in repr(errors)


def test_receiver_counts_every_other_rejection(hil: ModuleType) -> None:
    """Duplicate, direction, version, id, length and timeout rejections are counted per kind."""
    firmware = hil.Receiver(hil.Node.Firmware)
    frames = _frames(hil.segment(hil.RadioRxStart(packetId=2, lengthBytes=10), _packet(10)))
    results = _receive(firmware, [frames[0], frames[1], frames[1], frames[2]])
    assert results[2].error == hil.Error.DuplicateSegment
    assert results[3].packet == _packet(10)

    assert firmware.accept(*hil.encode(hil.MotorCommand()), 0).error == hil.Error.WrongDirection
    wrong_version = hil.TimeSync(0, hil.PROTOCOL_VERSION + 1, 0, 1)
    assert firmware.accept(*hil.encode(wrong_version), 0).error == hil.Error.VersionMismatch
    sync = hil.TimeSync(0, hil.PROTOCOL_VERSION, 0, 1)
    assert firmware.accept(*hil.encode(sync), 0).message == sync
    assert firmware.accept(0x555, b"", 0).error == hil.Error.UnknownId
    assert firmware.accept(0x800, b"", 0).error == hil.Error.UnknownId
    extended = can.Message(arbitration_id=0x010, data=bytes(8), is_extended_id=True)
    assert firmware.accept(extended, 0).error == hil.Error.UnknownId
    assert firmware.accept(0x010, bytes(12), 0).error == hil.Error.WrongLength

    firmware.accept(frames[0], 10)
    assert firmware.poll(10 + hil.DEFAULT_SEGMENT_GAP_TIMEOUT_MS) == hil.Error.NoError
    assert firmware.poll(11 + hil.DEFAULT_SEGMENT_GAP_TIMEOUT_MS) == hil.Error.SegmentTimeout
    counts = firmware.errors.as_dict()
    expected = {"DuplicateSegment": 1, "WrongDirection": 1, "VersionMismatch": 1,
                "UnknownId": 3, "WrongLength": 1, "SegmentTimeout": 1}
    assert {kind: count for kind, count in counts.items() if count} == expected
    assert firmware.errors.total == 8


def test_segment_checks_its_arguments(hil: ModuleType) -> None:
    """segment() refuses a length mismatch, an oversize packet and a bad start field."""
    with pytest.raises(ValueError, match="lengthBytes is 4 but 5 bytes"):
        hil.segment(hil.RadioTxStart(lengthBytes=4), bytes(5))
    _protocol_error(hil, "OversizePacket", hil.segment, hil.RadioTxStart(), bytes(129))
    error = _protocol_error(
        hil, "ValueOutOfRange", hil.segment, hil.RadioTxStart(txPowerDbm=20), b""
    )
    assert "RadioTxStart.txPowerDbm = 20 outside -16..14" in str(error)
    with pytest.raises(TypeError, match="RadioRxStart or RadioTxStart"):
        hil.segment(hil.TimeSync(), b"")
