"""The motion controller on the AVR against the host: a sensor trace recorded on the host (the
controller in closed loop with hil/sim's World on a Table III start) is fed to the AVR build in
simavr step by step, and the AVR's motor commands must agree with the host's (docs/control.md,
"AVR against host"). The same traces replayed through the control sources compiled in double
give the precision reference of the float/fixed-point arithmetic (docs/control.md, "AVR
cost")."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import dataclasses
import struct
import subprocess
from pathlib import Path

import pytest

from conftest import BUILD, _require

STEPS = 800  # 4 s at 200 Hz: the gyro calibration (1.3 s), the hand-over and the tilt settling
# Both sides run the same C++ in IEEE binary32; they differ in the compiler (g++ on x86-64 SSE
# against avr-gcc 5.4's soft float, which rounds some operations differently) and in libm
# (sqrt, atan2, sin, cos: an ulp or so apart). Such differences are ~1e-7 relative per step; the
# observer's and PIDs' integrators carry them on, so the duties drift apart by far less than a
# duty of 1e-3 (0.1 % of the range, 12 mV on the 12-V bridge). A larger gap means the two builds
# computed something different (a 16-bit int, a double, a branch taken differently).
DUTY_TOLERANCE = 1e-3
# The product arithmetic (float multiplies, Q5.26 fixed-point sums and integrators) against the
# same sources in double, replaying the same inputs. Measured: 8.7e-7 (800 steps) and 9.7e-7
# (2000 steps); 2.9e-6 before the gyro calibration moved the hand-over (its blend weight is a
# 16-bit fraction) to another input. The bound still catches the ramp step rounded to the
# resolution (9.5e-6, measured); a 16-bit integrator or a truncating conversion gives 1e-4 and
# more.
REFERENCE_TOLERANCE = 8e-6
# simavr passes 500-kbaud bytes at about 41 us each: a 59-byte frame per 2.6 ms (measured).
SECONDS_PER_STEP = 0.0035


@dataclasses.dataclass
class Trace:
    frames: list[bytes]  # the input frame of each step, as the AVR reads it
    duties: list[tuple[float, float, float]]  # the host's outputs
    armed: list[int]
    phases: list[int]


@dataclasses.dataclass
class AvrAnswers:
    steps: dict[int, tuple[tuple[float, float, float], int, int]]  # step: (duties, arm, phase)
    errors: list[str]
    other: list[str]


def _read_trace(path: Path) -> Trace:
    data = path.read_bytes()
    assert data[:8] == b"PNCTRACE", data[:8]
    version, steps, frame_bytes, record_bytes = struct.unpack_from("<HHBB", data, 8)
    assert (version, frame_bytes, record_bytes) == (1, 59, 14)
    assert len(data) == 14 + steps * (frame_bytes + record_bytes)
    trace = Trace([], [], [], [])
    offset = 14
    for _ in range(steps):
        trace.frames.append(data[offset : offset + frame_bytes])
        offset += frame_bytes
        *duty, arm, phase = struct.unpack_from("<3fBB", data, offset)
        offset += record_bytes
        trace.duties.append(tuple(duty))
        trace.armed.append(arm)
        trace.phases.append(phase)
    return trace


def _float(hex_bits: str) -> float:
    return struct.unpack("<f", struct.pack("<I", int(hex_bits, 16)))[0]


def _parse(uart: str) -> AvrAnswers:
    answers = AvrAnswers({}, [], [])
    for line in uart.splitlines():
        fields = line.split()
        if len(fields) == 7 and fields[0] == "s":
            step = int(fields[1], 16)
            assert step not in answers.steps, f"step {step} answered twice"
            duties = tuple(_float(f) for f in fields[2:5])
            answers.steps[step] = (duties, int(fields[5]), int(fields[6]))
        elif fields and fields[0] == "e":
            answers.errors.append(line)
        elif line.strip():
            answers.other.append(line)
    return answers


@pytest.fixture(scope="module")
def trace_path(tmp_path_factory) -> Path:
    recorder = _require(BUILD / "host" / "tests" / "target" / "host" / "control_trace_recorder")
    path = tmp_path_factory.mktemp("trace") / "trace.bin"
    subprocess.run(
        [str(recorder), str(path), "--steps", str(STEPS), "--speed", "0.2", "--phi", "-13",
         "--psi", "-11"],
        check=True, timeout=60,
    )
    return path


def _record(path: Path, steps: int, speed: float, phi: float, psi: float) -> Path:
    recorder = _require(BUILD / "host" / "tests" / "target" / "host" / "control_trace_recorder")
    subprocess.run(
        [str(recorder), str(path), "--steps", str(steps), "--speed", str(speed), "--phi",
         str(phi), "--psi", str(psi)],
        check=True, timeout=60,
    )
    return path


def _replay(tool: str, trace: Path) -> list[tuple[float, float, float]]:
    """The duties of each step of `trace` stepped through control_trace_replay[_double]."""
    exe = _require(BUILD / "host" / "tests" / "target" / "host" / tool)
    out = subprocess.run([str(exe), str(trace)], check=True, capture_output=True, text=True,
                         timeout=60).stdout
    duties = []
    for k, line in enumerate(out.splitlines()):
        fields = line.split()
        assert int(fields[0]) == k, line
        duties.append(tuple(float(f) for f in fields[1:4]))
    return duties


def _as_float32(value: float) -> float:
    return struct.unpack("<f", struct.pack("<f", value))[0]


@pytest.mark.parametrize(
    "steps, speed, phi, psi",
    [(STEPS, 0.2, -13.0, -11.0), (2000, 0.35, -3.0, 3.0)],
    ids=["table3-2-800-steps", "table3-4-2000-steps"],
)
def test_duties_agree_with_the_double_precision_reference(tmp_path, steps, speed, phi, psi):
    trace = _read_trace(_record(tmp_path / "trace.bin", steps, speed, phi, psi))
    product = _replay("control_trace_replay", tmp_path / "trace.bin")
    reference = _replay("control_trace_replay_double", tmp_path / "trace.bin")
    assert len(product) == len(reference) == steps
    # The replay is the recorder's controller on the recorder's inputs: the same duties.
    for k in range(steps):
        assert tuple(_as_float32(d) for d in product[k]) == trace.duties[k], f"step {k}"
    assert max(abs(d) for duty in product for d in duty) > 0.05
    worst = _largest_deviation(product, reference)
    print(
        f"largest |duty - duty_double| = {worst[0]:.3g} at step {worst[1]} wheel {worst[2]} "
        f"over {steps} steps"
    )
    assert worst[0] <= REFERENCE_TOLERANCE, (
        f"largest |duty - duty_double| = {worst[0]:.3g} at step {worst[1]} wheel {worst[2]}, "
        f"above {REFERENCE_TOLERANCE}"
    )


def _largest_deviation(duties, reference) -> tuple[float, int, int]:
    """(largest |duty - reference|, its step, its wheel) over two runs' per-step duties."""
    worst = (0.0, 0, 0)
    for k, (ours, theirs) in enumerate(zip(duties, reference)):
        for wheel in range(3):
            deviation = abs(ours[wheel] - theirs[wheel])
            if deviation > worst[0]:
                worst = (deviation, k, wheel)
    return worst


@pytest.fixture(scope="module")
def trace_elf() -> Path:
    return _require(BUILD / "robot" / "pipenav-control-trace.elf")


def _run_avr(run_simavr, elf: Path, frames: bytes, steps: int, tmp_path: Path) -> AvrAnswers:
    uart_in = tmp_path / "uart-in.bin"
    uart_in.write_bytes(frames)
    run = run_simavr(elf, 0.05 + steps * SECONDS_PER_STEP, extra=("--uart-in-file", str(uart_in)))
    assert run.returncode == 0 and run.state == "limit", run
    return _parse(run.uart)


def test_avr_motor_commands_agree_with_the_host(run_simavr, trace_path, trace_elf, tmp_path):
    trace = _read_trace(trace_path)
    assert len(trace.frames) == STEPS
    # The trace must exercise the controller: the hand-over into TrackSpeed and real duties.
    assert 0 in trace.phases and 1 in trace.phases
    assert max(abs(d) for duty in trace.duties for d in duty) > 0.05
    avr = _run_avr(run_simavr, trace_elf, b"".join(trace.frames), STEPS, tmp_path)
    assert not avr.errors, avr.errors
    assert not avr.other, avr.other
    missing = [k for k in range(STEPS) if k not in avr.steps]
    assert not missing, f"steps without an answer: {missing[:10]}"
    identical = 0
    for k in range(STEPS):
        duties, arm, phase = avr.steps[k]
        identical += duties == trace.duties[k]
        assert phase == trace.phases[k], f"step {k}: AVR phase {phase}, host {trace.phases[k]}"
        assert arm == trace.armed[k], f"step {k}: AVR armBridges {arm}, host {trace.armed[k]}"
    worst = _largest_deviation([avr.steps[k][0] for k in range(STEPS)], trace.duties)
    print(
        f"largest |duty_avr - duty_host| = {worst[0]:.3g} at step {worst[1]} wheel {worst[2]}; "
        f"{identical} of {STEPS} steps bit-identical"
    )
    assert worst[0] <= DUTY_TOLERANCE, (
        f"largest |duty_avr - duty_host| = {worst[0]:.3g} at step {worst[1]} wheel {worst[2]}, "
        f"above {DUTY_TOLERANCE}"
    )


def test_a_corrupted_trace_byte_is_reported_not_used(run_simavr, trace_path, trace_elf, tmp_path):
    trace = _read_trace(trace_path)
    steps = 60
    frames = [bytearray(f) for f in trace.frames[:steps]]
    bad = 40
    frames[bad][20] ^= 0x01  # one bit of accelMps2[1]: the checksum must catch it
    avr = _run_avr(run_simavr, trace_elf, b"".join(frames), steps, tmp_path)
    assert f"e {bad:04x} crc" in avr.errors, avr.errors
    assert bad not in avr.steps, "the corrupted frame was used"
    # The frame after it is taken again, and reported as a gap in the step counter.
    assert f"e {bad:04x} seq {bad + 1:04x}" in avr.errors, avr.errors
    assert sorted(avr.steps) == [k for k in range(steps) if k != bad]
    assert not avr.other, avr.other


def test_the_cost_bench_times_the_straight_and_the_turn_step(run_simavr):
    """The bench behind scripts/bench's control_step_cycles and control_turn_step_cycles lines:
    it must time what it says (512 straight steps, 256 turn steps that stay in the turn) and
    give figures of the right order. Not a timing bound: the figures are in docs/control.md."""
    elf = _require(BUILD / "robot" / "pipenav-control-bench.elf")
    names = ("pnControlStepCount", "pnControlStepsArmed", "pnControlStepWorstCycles",
             "pnControlStepMedianCycles", "pnTurnStepsInTurn", "pnTurnStepWorstCycles", "pnTurnStepMedianCycles",
             "pnTurnEntryCycles")
    run = run_simavr(elf, 1.0, reads=names)
    r = run.reads
    assert r["pnControlStepCount"] == 512
    assert r["pnControlStepsArmed"] == 512, "no failsafe stopped the straight section"
    assert r["pnTurnStepsInTurn"] == 256, "the turn section ran in the turn phase"
    assert 0 < r["pnControlStepMedianCycles"] <= r["pnControlStepWorstCycles"] + 64
    assert 0 < r["pnTurnStepMedianCycles"] <= r["pnTurnStepWorstCycles"] + 64
    assert r["pnTurnEntryCycles"] > r["pnTurnStepMedianCycles"], "the entry has sin and cos"
