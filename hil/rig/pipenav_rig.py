# hil/rig/pipenav_rig.py — the HIL rig: runs scenarios against a firmware target over python-can
# (SLCAN on a pty or serial device, SocketCAN), in lock-step with the world model.
# SPDX-License-Identifier: Apache-2.0
"""The python-can HIL rig behind ``hil/pipenav-hil`` (docs/hil-rig.md).

Lock-step loop, per simulated millisecond t: the rig sends the frames of step t (motion commands
due, sensors, radio) and TimeSync(t); the firmware runs the tick and answers with its actuator
frames and TickAck(t); the rig applies them and steps the world to t + 1.
"""
from __future__ import annotations

import dataclasses
import json
import os
import random
import re
import select
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import IO, Callable, Optional

import can
from can.interfaces.slcan import slcanBus

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("PIPENAV_BUILD_DIR", ROOT / "build"))
sys.path.insert(0, str(BUILD / "host" / "hil" / "python"))
import pipenav_hil as hil  # noqa: E402  (the module lives in the build tree)

TIME_SYNC = hil.TimeSync.ID
TICK_ACK = hil.TickAck.ID
NATIVE_BINARY = BUILD / "native" / "apps" / "pipenav-robot-native"
SIMAVR_RUNNER = BUILD / "host" / "hil" / "simavr" / "pipenav-simavr"
SIMAVR_IMAGE = BUILD / "robot_mega2560_hil" / "pipenav-robot-hil.elf"
#: The simavr run's own limit of simulated time; the rig stops it long before.
SIMAVR_LIMIT_S = 86400  # the runner's longest run (a simulated day)

#: Wall time the rig waits for the firmware's TickAck of a step before it gives up.
DEFAULT_STEP_TIMEOUT_S = 5.0
#: Wall time a target gets to come up (process start, pty or interface ready).
START_TIMEOUT_S = 10.0


class RigError(Exception):
    """A run that could not go on: the message names the target and what was last seen."""


class FastSlcanBus(slcanBus):
    """python-can's slcan interface, reading what the port has in one call instead of one byte
    per call (the per-byte read bounds a pty to ~3,000 frames/s on these machines), and writing
    a step's frames in one write."""

    def _read(self, timeout):  # noqa: D102 — same contract as slcanBus._read
        port = self.serialPortOrig
        deadline = None if timeout is None else time.monotonic() + timeout
        while ord(self._OK) not in self._buffer and ord(self._ERROR) not in self._buffer:
            waiting = port.in_waiting
            if waiting:
                self._buffer += port.read(waiting)
                continue
            left = None if deadline is None else deadline - time.monotonic()
            if left is not None and left <= 0:
                return None
            port.timeout = left
            self._buffer += port.read(1)
        for i, byte in enumerate(self._buffer):
            if byte in (0x0D, 0x07):
                line = self._buffer[: i + 1].decode("ascii", "replace")
                del self._buffer[: i + 1]
                return line
        return None

    def send_lines(self, lines: bytes) -> None:
        self.serialPortOrig.write(lines)
        self.serialPortOrig.flush()


def slcan_line(can_id: int, data: bytes) -> bytes:
    return b"t%03X%d%s\r" % (can_id, len(data), data.hex().upper().encode())


# ---- Fault injection ------------------------------------------------------------------------
@dataclasses.dataclass
class Faults:
    """What the wire does to the rig's frames (towards the firmware). Rates are per frame,
    drawn from one seeded generator so a run repeats exactly."""

    drop: float = 0.0        # the frame never arrives
    duplicate: float = 0.0   # it arrives twice
    corrupt: float = 0.0     # it arrives one byte short (a wrong DLC)
    delay: float = 0.0       # it arrives one step late (after the next TimeSync)
    cut_at_ms: Optional[int] = None  # from this step on nothing is sent, TimeSync included
    include_time_sync: bool = False  # whether TimeSync frames are subject to the rates
    seed: int = 1

    @staticmethod
    def parse(text: str) -> "Faults":
        faults = Faults()
        for item in filter(None, text.split(",")):
            key, _, value = item.partition("=")
            key = key.strip().replace("-", "_")
            if key == "cut_at_ms":
                faults.cut_at_ms = int(value)
            elif key == "seed":
                faults.seed = int(value)
            elif key == "include_time_sync":
                faults.include_time_sync = value not in ("0", "false", "no")
            elif key in ("drop", "duplicate", "corrupt", "delay"):
                rate = float(value)
                if not 0.0 <= rate <= 1.0:
                    raise ValueError(f"fault rate {key}={value} is not 0..1")
                setattr(faults, key, rate)
            else:
                raise ValueError(f"unknown fault '{key}' (drop, duplicate, corrupt, delay, "
                                 "cut_at_ms, include_time_sync, seed)")
        return faults

    def any(self) -> bool:
        return bool(self.drop or self.duplicate or self.corrupt or self.delay
                    or self.cut_at_ms is not None)


class FaultyWire:
    """Applies Faults to each step's frames; counts what it did."""

    def __init__(self, faults: Faults):
        self.faults = faults
        self.random = random.Random(faults.seed)
        self.delayed: list[tuple[int, bytes]] = []
        self.counts = {"dropped": 0, "duplicated": 0, "corrupted": 0, "delayed": 0}

    def is_cut(self, now_ms: int) -> bool:
        return self.faults.cut_at_ms is not None and now_ms >= self.faults.cut_at_ms

    def apply(self, frames: list[tuple[int, bytes]], now_ms: int) -> list[tuple[int, bytes]]:
        f = self.faults
        if f.cut_at_ms is not None and now_ms >= f.cut_at_ms:
            return []
        out = self.delayed
        self.delayed = []
        for can_id, data in frames:
            if can_id == TIME_SYNC and not f.include_time_sync:
                out.append((can_id, data))
                continue
            r = self.random.random
            if f.drop and r() < f.drop:
                self.counts["dropped"] += 1
                continue
            if f.delay and r() < f.delay:
                self.counts["delayed"] += 1
                self.delayed.append((can_id, data))
                continue
            if f.corrupt and r() < f.corrupt and data:
                # A frame that lost its last byte: what a receiver must detect (CAN's CRC catches
                # flipped bits on a real bus before software sees them; a short frame is the
                # damage that reaches the decoder).
                self.counts["corrupted"] += 1
                data = data[:-1]
            out.append((can_id, data))
            if f.duplicate and r() < f.duplicate:
                self.counts["duplicated"] += 1
                out.append((can_id, data))
        return out


# ---- Targets --------------------------------------------------------------------------------
class Target:
    """A firmware to run against: start() gives a python-can bus; stop() ends it."""

    name = "target"
    transport = "slcan"
    bus: can.BusABC

    def start(self, log_dir: Optional[Path]) -> None:
        raise NotImplementedError

    def send_step(self, frames: list[tuple[int, bytes]]) -> None:
        if isinstance(self.bus, FastSlcanBus):
            self.bus.send_lines(b"".join(slcan_line(i, d) for i, d in frames))
        else:
            for can_id, data in frames:
                self.bus.send(can.Message(arbitration_id=can_id, data=data, is_extended_id=False))

    def alive(self) -> Optional[str]:
        """None while the target runs, else why it is gone."""
        return None

    def stop(self) -> None:
        self.bus.shutdown()


class ProcessTarget(Target):
    """A firmware process on this machine whose link the rig opens."""

    argv: list[str]
    link_pattern = re.compile(r"link (\S+)")

    def __init__(self) -> None:
        self.process: Optional[subprocess.Popen] = None
        self.stderr_lines: list[str] = []
        self.console: Optional[IO[bytes]] = None

    def launch(self, log_dir: Optional[Path]) -> str:
        """Starts the process; returns what it says its link is (a pty path, an interface)."""
        self.console = open(log_dir / f"{self.name}-console.txt", "wb") if log_dir else None
        self.process = subprocess.Popen(self.argv, stdin=subprocess.DEVNULL,
                                        stdout=self.console or subprocess.DEVNULL,
                                        stderr=subprocess.PIPE)
        deadline = time.monotonic() + START_TIMEOUT_S
        assert self.process.stderr is not None
        while time.monotonic() < deadline:
            ready, _, _ = select.select([self.process.stderr], [], [], 0.2)
            if ready:
                line = self.process.stderr.readline().decode(errors="replace")
                if not line:
                    break
                self.stderr_lines.append(line.rstrip())
                match = self.link_pattern.search(line)
                if match:
                    os.set_blocking(self.process.stderr.fileno(), False)
                    return match.group(1)
            elif self.process.poll() is not None:
                break
        self.process.poll()
        raise RigError(f"target {self.name}: did not report its link within {START_TIMEOUT_S} s "
                       f"(exit status {self.process.returncode}): "
                       + " | ".join(self.stderr_lines[-5:]))

    def drain_stderr(self) -> None:
        if self.process and self.process.stderr:
            try:
                data = self.process.stderr.read()
            except (BlockingIOError, ValueError):
                data = None
            if data:
                self.stderr_lines += data.decode(errors="replace").splitlines()

    def alive(self) -> Optional[str]:
        if self.process is None or self.process.poll() is None:
            return None
        self.drain_stderr()
        return (f"the firmware process ended with status {self.process.returncode}: "
                + " | ".join(self.stderr_lines[-3:]))

    def stop(self) -> None:
        try:
            self.bus.shutdown()
        finally:
            if self.process and self.process.poll() is None:
                self.process.send_signal(signal.SIGTERM)
                try:
                    self.process.wait(5)
                except subprocess.TimeoutExpired:
                    self.process.kill()
                    self.process.wait()
            self.drain_stderr()
            if self.console:
                self.console.close()


class NativeTarget(ProcessTarget):
    """The native firmware on a pty it makes; python-can slcan on the other side."""

    name = "native"

    def start(self, log_dir):
        if not NATIVE_BINARY.exists():
            raise RigError(f"target native: {NATIVE_BINARY} is missing: scripts/build native")
        self.argv = [str(NATIVE_BINARY), "--seconds", "0", "--link", "slcan:pty"]
        pty = self.launch(log_dir)
        self.bus = FastSlcanBus(channel=pty, ttyBaudrate=1000000, sleep_after_open=0)


class NativeSocketcanTarget(ProcessTarget):
    """The native firmware on a SocketCAN interface; python-can socketcan."""

    transport = "socketcan"

    def __init__(self, iface: str = "vcan0"):
        super().__init__()
        self.iface = iface
        self.name = f"native-socketcan:{iface}"

    def start(self, log_dir):
        if not NATIVE_BINARY.exists():
            raise RigError(f"target {self.name}: {NATIVE_BINARY} is missing: scripts/build native")
        self.argv = [str(NATIVE_BINARY), "--seconds", "0", "--link", f"socketcan:{self.iface}"]
        # The rig's socket first, so that no frame of the firmware's is sent before it listens.
        self.bus = open_socketcan(self.iface, self.name)
        try:
            self.launch(log_dir)
        except Exception:
            self.bus.shutdown()
            raise


class SimavrTarget(ProcessTarget):
    """The AVR HIL image (robot_mega2560_hil preset) in the project's simavr runner, UART0 on a
    pty the runner makes; python-can slcan at the image's 1 Mbaud. With `profile` the runner
    also profiles where the AVR's cycles go (per-instruction work: slower); after stop(),
    link_cost() gives the link's share per lock-step step."""

    name = "simavr"
    link_pattern = re.compile(r"uart0-pty (\S+)")
    #: The link's interrupt vectors (boards/robot_mega2560_hil/board.cpp); the line handling
    #: runs inside USART0_RX with interrupts on, so the other two nest in it.
    LINK_VECTORS = ("USART0_RX", "USART0_UDRE", "TIMER0_COMPB")

    def __init__(self, profile: bool = False):
        super().__init__()
        self.profile = profile

    def start(self, log_dir):
        for path, preset in ((SIMAVR_RUNNER, "host"), (SIMAVR_IMAGE, "robot_mega2560_hil")):
            if not path.exists():
                raise RigError(f"target simavr: {path} is missing: scripts/build {preset}")
        self.argv = [str(SIMAVR_RUNNER), str(SIMAVR_IMAGE), "--link-pty", "--seconds",
                     str(SIMAVR_LIMIT_S)]
        if self.profile:
            self.argv += ["--profile-from", "0", "--read", "pnHilSteps",
                          "--read", "pnHilLateGates", "--read", "pnHilUartErrors",
                          "--read", "pnHilBadLines"]
        pty = self.launch(log_dir)
        self.bus = FastSlcanBus(channel=pty, ttyBaudrate=1000000, sleep_after_open=0)

    def link_cost(self) -> Optional[dict]:
        """The link's AVR cycles per lock-step step, from the runner's profile (SIGTERM ends the
        runner with its report): per vector (cycles counted to the innermost running one) the
        entries and cycles per step, their sum, and the profile's summary line. None without
        `profile` or when the runner gave no report."""
        text = "\n".join(self.stderr_lines)
        reads = dict(re.findall(r"^read (\w+)=(\d+)$", text, re.M))
        span = re.search(r"^profile from_s=([\d.]+) to_s=([\d.]+) ", text, re.M)
        steps = int(reads.get("pnHilSteps", 0))
        if not self.profile or steps == 0 or span is None:
            return None
        cycles = (float(span.group(2)) - float(span.group(1))) * 16e6
        cost: dict = {"steps": steps, "late_gates": int(reads.get("pnHilLateGates", 0)),
                      "uart_errors": int(reads.get("pnHilUartErrors", 0)),
                      "bad_lines": int(reads.get("pnHilBadLines", 0)), "isr": {}}
        for match in re.finditer(r"^profile_isr vector=\d+ name=(\w+) pct=([\d.]+) "
                                 r"per_s=([\d.]+) mean_cyc=([\d.]+)$", text, re.M):
            name = match.group(1)
            if name in self.LINK_VECTORS:
                seconds = cycles / 16e6
                cost["isr"][name] = {
                    "cycles_per_step": float(match.group(2)) / 100.0 * cycles / steps,
                    "runs_per_step": float(match.group(3)) * seconds / steps,
                    "mean_cycles": float(match.group(4))}
        cost["cycles_per_step"] = sum(v["cycles_per_step"] for v in cost["isr"].values())
        cost["profile"] = next((l for l in self.stderr_lines if l.startswith("profile ")), None)
        return cost


class SerialTarget(Target):
    """A board running the HIL image behind a serial device (SLCAN)."""

    def __init__(self, device: str, baud: int = 1000000):
        self.device, self.baud = device, baud
        self.name = f"serial:{device}"

    def start(self, log_dir):
        if not Path(self.device).exists():
            raise RigError(f"target {self.name}: no such device {self.device}")
        # The Mega resets when its port opens: its bootloader waits ~1.5 s.
        self.bus = FastSlcanBus(channel=self.device, ttyBaudrate=self.baud, sleep_after_open=2.0)


class SocketcanTarget(Target):
    """A board behind slcand or a CAN adapter (python-can socketcan)."""

    transport = "socketcan"

    def __init__(self, iface: str):
        self.iface = iface
        self.name = f"socketcan:{iface}"

    def start(self, log_dir):
        self.bus = open_socketcan(self.iface, self.name)


def open_socketcan(iface: str, name: str) -> can.BusABC:
    try:
        return can.Bus(interface="socketcan", channel=iface, receive_own_messages=False)
    except (OSError, can.CanError) as error:
        raise RigError(f"target {name}: cannot open SocketCAN interface {iface}: {error} "
                       "(no vcan here? run under scripts/with-vcan)") from error


def make_target(spec: str, avr_profile: bool = False) -> Target:
    """The target TARGET names; `avr_profile` (simavr only) times the AVR's link ISRs."""
    if avr_profile and spec != "simavr":
        raise ValueError("--avr-profile needs --target simavr")
    if spec == "native":
        return NativeTarget()
    if spec == "native-socketcan" or spec.startswith("native-socketcan:"):
        return NativeSocketcanTarget(spec.partition(":")[2] or "vcan0")
    if spec == "simavr":
        return SimavrTarget(profile=avr_profile)
    if spec.startswith("serial:") and len(spec) > 7:
        device, _, baud = spec[7:].partition("@")
        return SerialTarget(device, int(baud) if baud else 1000000)
    if spec.startswith("socketcan:") and len(spec) > 10:
        return SocketcanTarget(spec[10:])
    raise ValueError(f"unknown target '{spec}' (native, native-socketcan[:IFACE], simavr, "
                     "serial:DEVICE[@BAUD], socketcan:IFACE)")


# ---- One run --------------------------------------------------------------------------------
def describe(can_id: int, data: bytes) -> str:
    try:
        return repr(hil.decode(can_id, data))
    except Exception:  # a frame the codec refuses is still worth naming
        return f"0x{can_id:03X}#{data.hex().upper()}"


class Progress:
    """One status line on a terminal (simulated time, ticks/s); silent otherwise and in CI."""

    def __init__(self, label: str, enabled: Optional[bool] = None):
        if enabled is None:
            enabled = sys.stderr.isatty() and not os.environ.get("CI")
        self.enabled, self.label, self.last = enabled, label, 0.0

    def update(self, sim_s: float, ticks: int, wall_s: float) -> None:
        now = time.monotonic()
        if self.enabled and now - self.last >= 0.5:
            self.last = now
            rate = ticks / wall_s if wall_s > 0 else 0.0
            sys.stderr.write(f"\r{self.label}: {sim_s:7.2f} s simulated, {rate:7.0f} ticks/s")
            sys.stderr.flush()

    def done(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")


def run_scenario(scenario_path: str, target: Target, *, seconds: Optional[float] = None,
                 seed: Optional[int] = None, log: Optional[can.Listener] = None,
                 faults: Optional[Faults] = None, step_timeout_s: float = DEFAULT_STEP_TIMEOUT_S,
                 log_dir: Optional[Path] = None, plots: Optional[Path] = None,
                 observer: Optional[Callable[[int, int, bytes], None]] = None,
                 progress: Optional[bool] = None) -> dict:
    """Runs one scenario on `target` and returns its report (the SIL's keys plus link details).
    `observer(now_ms, can_id, data)` sees every firmware frame (tests use it)."""
    scenario = hil.load_scenario(scenario_path)
    session = hil.RigSession(scenario, seed, seconds)
    wire = FaultyWire(faults or Faults())
    failures: list[str] = []
    frames_sent = frames_received = timeouts = 0
    round_trips: list[float] = []
    last_frame = "none"
    trajectory: list[tuple] = []
    error: Optional[str] = None
    after_cut: Optional[dict] = None
    loop_wall_s: Optional[float] = None
    time_sync = hil.TimeSync(simTimeMs=0, protocolVersion=hil.PROTOCOL_VERSION, mode=0, stepMs=1)
    bar = Progress(f"{target.name} {scenario.name}", progress)

    def record(can_id: int, data: bytes, now_ms: int, from_firmware: bool) -> None:
        # candump -L lines stamped with simulated time; R = from the firmware, T = to it.
        if log is not None:
            log.on_message_received(can.Message(timestamp=now_ms / 1000.0, arbitration_id=can_id,
                                                data=data, is_extended_id=False,
                                                is_rx=from_firmware))

    target.start(log_dir)
    wall_start = time.monotonic()
    now = 0
    try:
        while True:
            time_sync.simTimeMs = now
            step = session.frames(now) + [hil.encode(time_sync)]
            step = wire.apply(step, now)
            if wire.is_cut(now):
                loop_wall_s = time.monotonic() - wall_start
                after_cut = listen_after_cut(target, now, observer)
                break
            step_start = time.monotonic()
            if step:
                target.send_step(step)
                frames_sent += len(step)
                for can_id, data in step:
                    record(can_id, data, now, False)
            deadline = step_start + step_timeout_s
            while not session.is_acknowledged(now):
                left = deadline - time.monotonic()
                message = target.bus.recv(timeout=max(0.0, min(left, 0.5))) if left > 0 else None
                if message is None:
                    gone = target.alive()
                    if gone:
                        raise RigError(f"target {target.name}: {gone} (step {now} ms, "
                                       f"last frame from the firmware: {last_frame})")
                    if time.monotonic() >= deadline:
                        timeouts += 1
                        raise RigError(f"target {target.name}: no TickAck for step {now} ms "
                                       f"within {step_timeout_s} s wall; last frame from the "
                                       f"firmware: {last_frame}")
                    continue
                if message.is_extended_id or message.is_remote_frame or message.is_error_frame:
                    continue
                data = bytes(message.data)
                frames_received += 1
                session.accept(message.arbitration_id, data, now)
                record(message.arbitration_id, data, now, True)
                if observer is not None:
                    observer(now, message.arbitration_id, data)
                last_frame = f"{describe(message.arbitration_id, data)} in step {now} ms"
            round_trips.append(time.monotonic() - step_start)
            reason = session.advance(now)
            now += 1
            if plots is not None and now % 10 == 0:
                trajectory.append(session.truth_sample())
            bar.update(now / 1000.0, now, time.monotonic() - wall_start)
            if reason:
                break
    except RigError as e:
        error = str(e)
        failures.append(error)
    finally:
        wall_s = loop_wall_s if loop_wall_s is not None else time.monotonic() - wall_start
        bar.done()
        target.stop()
    counters = session.counters()
    if counters["rig_protocol_errors"] or counters["firmware_protocol_errors"]:
        failures.append("protocol errors on the link")
    if session.jammed:
        failures.append("the robot jammed")
    failures.extend(session.fitting_failures())
    failures.extend(f"relay node {rna}'s firmware stopped" for rna in session.failed_relay_nodes())
    if after_cut is not None:
        failures.append(f"the link was cut at {after_cut['cut_at_ms']} ms (fault injection)")
        if after_cut["motors_off_after_ms"] is None:
            failures.append("the motors were still commanded after the link was cut")
    sections = json.loads(session.sections())
    ticks = len(round_trips)
    link = {
        "frames_to_firmware": counters["frames_to_firmware"],
        "frames_from_firmware": counters["frames_from_firmware"],
        "tick_acks": counters["tick_acks"],
        "unacknowledged_ticks": timeouts,
        "rig_protocol_errors": counters["rig_protocol_errors"],
        "firmware_protocol_errors": counters["firmware_protocol_errors"],
        "radio_packets_to_firmware": counters["radio_packets_to_firmware"],
        "radio_packets_into_rx_fifo": None,   # inside the firmware: not on the wire
        "radio_packets_refused_by_chip": None,
        "radio_packets_from_firmware": counters["radio_packets_from_firmware"],
        "encoder_edges": None,
        "control_commands_sent": counters["control_commands_sent"],
        "control_commands_to_firmware": None,
        "control_commands_dropped": None,
        # the wire
        "target": target.name,
        "transport": target.transport,
        "frames_sent": frames_sent,
        "frames_received": frames_received,
        "worst_round_trip_ms": max(round_trips) * 1000.0 if round_trips else None,
        "mean_round_trip_ms": sum(round_trips) / ticks * 1000.0 if ticks else None,
        "ticks_per_s": ticks / wall_s if wall_s > 0 else None,
        "faults": wire.counts,
        "error": error,
        "after_cut": after_cut,
    }
    sim_s = session.time_s
    report = {
        "result": "pass" if not failures else "fail",
        "failures": failures,
        "scenario": scenario.name,
        "scenario_file": scenario_path,
        "seed": session.seed,
        "stop_reason": ("link cut" if after_cut is not None
                        else session.stop_reason or ("link error" if error else "")),
        "sim_time_s": sim_s,
        "wall_time_s": wall_s,
        "realtime_factor": sim_s / wall_s if wall_s > 0 else 0.0,
        "ground_truth": sections["ground_truth"],
        "link": link,
        "control": sections["control"],
        "relay_nodes": sections["relay_nodes"],
        # The mission's keys as far as the world and the relay nodes show them; the robot's own
        # (navigator, samples made, commands refused, kernel) are inside the board under test.
        "relay_nodes_planned": sections["mission"]["relay_nodes_planned"],
        "relay_nodes_visited": None,
        "samples_taken": None,
        "samples_delivered": None,
        "duplicates_delivered": None,
        "stop_error_m": sections["mission"]["stop_error_m"],
        "turns_completed": sections["mission"]["turns_completed"],
        "commands_refused": None,
        "battery_used_ah": sections["mission"]["battery_used_ah"],
        "tick_overruns": None,
        "navigator_state": None,
        "uplink_lines_malformed": None,
        # The SIL's mission-fault keys (docs/sil.md, "Mission faults"): the robot's side of them
        # is inside the board under test; the world's fault counters are not in the rig's sections.
        "mission_outcome": None,
        "navigator_failure": None,
        "relay_nodes_skipped": None,
        "samples_held": None,
        "samples_store_refused": None,
        "samples_given_up": None,
        "samples_lost_unreported": None,
        "command_verdicts": None,
        "robot_session": None,
        "beacons_sent": None,
        "failed_beacons_sent": None,
        "at_rest": None,
        "failed_at_s": None,
        "moved_after_failure_m": None,
        "moved_after_braking_m": None,
        "faults": None,
        "mission": sections["mission"],
        "firmware": {"ticks": counters["tick_acks"], "tick_overruns": None,
                     "watchdog_withheld": None, "watchdog_expired": None},
        "target": target.name,
    }
    if plots is not None:
        write_plot(plots, scenario.name, trajectory, report)
    return report


#: Wall time the rig listens after cutting the link: the firmware's wait for a TimeSync
#: (boards/native/link_transport.hpp, kSyncWaitMs = 1 s) plus its watchdog, with margin.
CUT_LISTEN_S = 3.0


def listen_after_cut(target: Target, cut_ms: int,
                     observer: Optional[Callable[[int, int, bytes], None]]) -> dict:
    """After the link is cut at `cut_ms` (nothing more sent), what the firmware still says:
    its motor commands by its own simulated time (TickAck), and when the motors went off."""
    end = time.monotonic() + CUT_LISTEN_S
    firmware_ms = cut_ms
    frames = 0
    motor_commands = []
    while time.monotonic() < end:
        message = target.bus.recv(timeout=0.1)
        if message is None or message.is_extended_id or message.is_remote_frame:
            continue
        data = bytes(message.data)
        frames += 1
        if observer is not None:
            observer(firmware_ms, message.arbitration_id, data)
        try:
            decoded = hil.decode(message.arbitration_id, data)
        except ValueError:
            continue
        if message.arbitration_id == TICK_ACK:
            firmware_ms = decoded.simTimeMs
        elif message.arbitration_id == hil.MotorCommand.ID:
            motor_commands.append((firmware_ms, (decoded.motor0DutyPermille,
                                                 decoded.motor1DutyPermille,
                                                 decoded.motor2DutyPermille)))
    off_at = None
    for at_ms, duties in motor_commands:
        if any(duties):
            off_at = None
        elif off_at is None:
            off_at = at_ms
    return {"cut_at_ms": cut_ms, "frames": frames, "motor_commands": len(motor_commands),
            "firmware_time_ms": firmware_ms,
            "last_duties_permille": list(motor_commands[-1][1]) if motor_commands else None,
            "motors_off_at_ms": off_at,
            "motors_off_after_ms": None if off_at is None else off_at - cut_ms}


def write_plot(directory: Path, name: str, trajectory: list[tuple], report: dict) -> None:
    run_dir = directory / name
    run_dir.mkdir(parents=True, exist_ok=True)
    with open(run_dir / "trajectory.csv", "w") as out:
        out.write("time_s,route_distance_m,speed_mps,psi_deg,phi_deg\n")
        for row in trajectory:
            out.write(",".join(f"{v:.6g}" for v in row) + "\n")
    (run_dir / "report.json").write_text(json.dumps(report, indent=2))
    subprocess.run(["/usr/bin/python3", str(ROOT / "hil" / "tools" / "plot_run.py"),
                    str(directory / f"{name}.png"), str(run_dir), "--report",
                    str(run_dir / "report.json"), "--title", f"{name} on {report['target']}"],
                   check=False)
