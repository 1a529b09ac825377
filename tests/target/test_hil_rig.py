"""The HIL rig (hil/pipenav-hil) against the native firmware over SLCAN on a pty: the same
results as the SIL, the traffic log decoded with the .dbc, the errors a missing link gives, and
the firmware's reactions to faults on the wire (docs/hil-rig.md)."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import json
import os
import re
import select
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import BUILD, ROOT
from fitting_cases import FittingCase

HIL = ROOT / "hil" / "pipenav-hil"
SIL = BUILD / "host" / "hil" / "sil" / "pipenav-sil"
NATIVE = BUILD / "native" / "apps" / "pipenav-robot-native"
DBC = BUILD / "host" / "hil" / "protocol" / "pipenav_hil.dbc"
TABLE3_1 = ROOT / "hil" / "scenarios" / "table3-1.yaml"
sys.path.insert(0, str(BUILD / "host" / "hil" / "python"))

#: Control metrics that must agree between the SIL and a HIL target, with the tolerance each
#: may differ by. The native firmware is the same code on the same compiler as the SIL and runs
#: the same frames in the same order, so it must agree to rounding; the AVR image (simavr,
#: avr-gcc's float) is allowed the differences a compiler's float arithmetic makes.
NATIVE_TOLERANCE = {"speed_rms_error_mps": 1e-6, "speed_settle_s": 1e-6, "phi_band_deg": 1e-6,
                    "psi_band_deg": 1e-6, "attitude_settle_s": 1e-6}


def run_hil(tmp_path: Path, *args: str, scenario: Path = TABLE3_1, timeout: float = 120,
            name: str = "report") -> tuple[subprocess.CompletedProcess, dict | None]:
    report = tmp_path / f"{name}.json"
    done = subprocess.run([str(HIL), "run", str(scenario), "--json", str(report), *args],
                          capture_output=True, text=True, timeout=timeout)
    return done, (json.loads(report.read_text()) if report.exists() else None)


@pytest.fixture(scope="module", autouse=True)
def builds() -> None:
    for path in (NATIVE, SIL, DBC):
        if not path.exists():
            pytest.fail(f"{path} is missing: run scripts/build native host", pytrace=False)


def assert_metrics_agree(sil: dict, hil_report: dict, tolerance: dict[str, float]) -> None:
    for key, allowed in tolerance.items():
        a, b = sil["control"][key], hil_report["control"][key]
        if a is None or b is None:
            assert a is None and b is None, f"{key}: SIL {a}, HIL {b}"
        else:
            assert abs(a - b) <= allowed, f"{key}: SIL {a}, HIL {b}, allowed {allowed}"


def test_native_run_matches_the_sil_field_by_field(tmp_path: Path) -> None:
    sil_json = tmp_path / "sil.json"
    subprocess.run([str(SIL), str(TABLE3_1), "--json", str(sil_json), "--console", os.devnull],
                   check=True, capture_output=True, timeout=120)
    sil = json.loads(sil_json.read_text())
    done, hil_report = run_hil(tmp_path, "--target", "native")
    assert done.returncode == 0, done.stderr
    assert hil_report["result"] == "pass" and sil["result"] == "pass"
    # Same keys as the SIL report (plus the target), same link keys plus the wire's.
    assert set(sil) <= set(hil_report), set(sil) - set(hil_report)
    assert set(sil["link"]) <= set(hil_report["link"])
    assert set(sil["control"]) == set(hil_report["control"])
    assert set(sil["ground_truth"]) == set(hil_report["ground_truth"])
    assert_metrics_agree(sil, hil_report, NATIVE_TOLERANCE)
    assert hil_report["control"]["window"] == sil["control"]["window"]
    assert hil_report["sim_time_s"] == pytest.approx(sil["sim_time_s"])
    assert hil_report["ground_truth"]["route_distance_m"] == pytest.approx(
        sil["ground_truth"]["route_distance_m"], abs=1e-6)
    link = hil_report["link"]
    assert link["tick_acks"] == 20000 and link["unacknowledged_ticks"] == 0
    # The SIL also hands over the frames of the step after its last (IMU x2, encoders, ADC).
    assert sil["link"]["frames_to_firmware"] - link["frames_to_firmware"] == 4
    assert link["frames_sent"] == link["frames_to_firmware"] + link["tick_acks"]  # + TimeSyncs
    assert link["frames_received"] == link["frames_from_firmware"]
    assert link["worst_round_trip_ms"] >= link["mean_round_trip_ms"] > 0


def test_the_log_is_candump_format_and_the_dbc_decodes_it(tmp_path: Path) -> None:
    canmatrix_formats = pytest.importorskip("canmatrix.formats")
    import can
    import pipenav_hil as hil

    log = tmp_path / "traffic.log"
    done, report = run_hil(tmp_path, "--target", "native", "--seconds", "0.3", "--log", str(log))
    assert done.returncode == 0, done.stderr
    lines = log.read_text().splitlines()
    assert all(re.fullmatch(r"\(\d+\.\d{6}\) \S+ [0-9A-F]{3}#[0-9A-F]* [RT]", l) for l in lines)
    assert len(lines) == report["link"]["frames_sent"] + report["link"]["frames_received"]
    matrix = next(iter(canmatrix_formats.loadp(str(DBC)).values()))
    decoded = 0
    for message in can.CanutilsLogReader(str(log)):
        frame = matrix.frame_by_id(canmatrix_formats.canmatrix.ArbitrationId(
            message.arbitration_id))
        assert frame is not None, hex(message.arbitration_id)
        if message.arbitration_id not in (hil.MotorCommand.ID, hil.TimeSync.ID,
                                          hil.ImuGyro.ID):
            continue
        by_dbc = frame.decode(bytes(message.data))
        ours = hil.decode(message.arbitration_id, bytes(message.data))
        for name, field in by_dbc.items():
            raw = getattr(ours, name)
            assert float(field.raw_value) == raw, (name, field.raw_value, raw)
        decoded += 1
    assert decoded > 600  # 0.3 s: ~300 TimeSync, ~300 ImuGyro, ~300 MotorCommand


def test_a_missing_link_is_a_clear_error(tmp_path: Path) -> None:
    for spec, expected in (("slcan:/dev/pipenav-no-such-tty", "cannot open the serial device"),
                           ("socketcan:nosuchcan0", "SocketCAN"),
                           ("carrier-pigeon", "unknown link")):
        done = subprocess.run([str(NATIVE), "--link", spec], capture_output=True, text=True,
                              timeout=10)
        assert done.returncode == 4, (spec, done.stderr)
        assert expected in done.stderr, done.stderr
    done, _ = run_hil(tmp_path, "--target", "serial:/dev/pipenav-no-such-tty")
    assert done.returncode == 2 and "no such device" in done.stderr, done.stderr
    done, _ = run_hil(tmp_path, "--target", "socketcan:nosuchcan0")
    assert done.returncode == 2 and "nosuchcan0" in done.stderr, done.stderr
    done, _ = run_hil(tmp_path, "--target", "bluetooth")
    assert done.returncode == 2 and "unknown target" in done.stderr, done.stderr


def read_until(fd: int, terminators: bytes, timeout: float = 5.0) -> bytes:
    data = b""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if select.select([fd], [], [], 0.1)[0]:
            data += os.read(fd, 256)
            if data and data[-1:] in [bytes([t]) for t in terminators]:
                return data
    raise AssertionError(f"no reply; got {data!r}")


def test_the_firmware_answers_bad_slcan_lines_with_bel() -> None:
    import pipenav_hil as hil

    process = subprocess.Popen([str(NATIVE), "--seconds", "0", "--link", "slcan:pty"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        line = process.stderr.readline().decode()
        pty = re.search(r"link (\S+)", line).group(1)
        fd = os.open(pty, os.O_RDWR | os.O_NOCTTY)
        import termios
        import tty
        tty.setraw(fd, termios.TCSANOW)
        for sent, reply in ((b"t0100\r", b"\a"),        # a frame before O: the channel is closed
                            (b"O\r", b"\r"), (b"V\r", b"V0103\r"), (b"X\r", b"\a"),
                            (b"t01\r", b"\a"), (b"T0000001000\r", b"\a"), (b"t0109\r", b"\a"),
                            (b"t" + b"7" * 40 + b"\r", b"\a"), (b"S8\r", b"\r")):
            os.write(fd, sent)
            assert read_until(fd, b"\r\a") == reply, sent
        # Then a good step: sensors and TimeSync(0) get the firmware's frames and TickAck(0).
        can_id, data = hil.encode(hil.TimeSync(simTimeMs=0, protocolVersion=hil.PROTOCOL_VERSION,
                                               mode=0, stepMs=1))
        os.write(fd, b"t%03X%d%s\r" % (can_id, len(data), data.hex().upper().encode()))
        got = b""
        end = time.monotonic() + 10
        while b"t011" not in got and time.monotonic() < end:
            if select.select([fd], [], [], 0.1)[0]:
                got += os.read(fd, 4096)
        assert b"t0116" in got, got  # TickAck, DLC 6
        os.close(fd)
    finally:
        process.kill()
        process.wait()


def test_a_cut_link_cuts_the_motors_within_the_watchdog(tmp_path: Path) -> None:
    # Cut at 3.5 s: the robot drives from the end of the gyro calibration (at most 3 s).
    done, report = run_hil(tmp_path, "--target", "native", "--seconds", "5",
                           "--faults", "cut_at_ms=3500")
    assert done.returncode == 1, done.stderr
    cut = report["link"]["after_cut"]
    assert report["stop_reason"] == "link cut"
    assert report["ground_truth"]["speed_mps"] > 0.05  # the robot was driving when it was cut
    assert cut["motor_commands"] > 100  # the firmware ran on by itself and kept reporting
    assert cut["last_duties_permille"] == [0, 0, 0]
    # kLinkLossMs = 50 of the firmware's simulated time after the last TimeSync.
    assert cut["motors_off_after_ms"] is not None and 0 < cut["motors_off_after_ms"] <= 50, cut
    assert any("cut at 3500 ms" in f for f in report["failures"])


def test_a_failed_fitting_fails_the_run_as_in_the_sil(tmp_path: Path) -> None:
    # The same verdict as pipenav-sil's (hil/sil/report.cpp): a dry 9-in tee passed straight by
    # leaves the robot misaligned (docs/control.md, "Lost contact").
    scenario = FittingCase("tee", 9, False, "left", into_branch=False).write(tmp_path)
    done, report = run_hil(tmp_path, "--target", "native", scenario=scenario, timeout=300)
    assert done.returncode == 1, done.stderr
    assert report["result"] == "fail"
    assert any(f.startswith("fitting f1 (teeRun): misaligned") for f in report["failures"]), \
        report["failures"]


def test_dropped_delayed_and_duplicated_frames_leave_the_run_going(tmp_path: Path) -> None:
    done, report = run_hil(tmp_path, "--target", "native", "--seconds", "4", "--faults",
                           "drop=0.02,delay=0.02,duplicate=0.02,include_time_sync=0,seed=5")
    assert done.returncode == 0, done.stderr
    faults = report["link"]["faults"]
    assert min(faults["dropped"], faults["delayed"], faults["duplicated"]) > 100, faults
    assert report["link"]["tick_acks"] == 4000
    assert report["link"]["firmware_protocol_errors"] == 0  # lost sensor frames are no errors
    assert report["ground_truth"]["speed_mps"] > 0.05


def test_duplicated_time_syncs_are_ignored_as_out_of_step(tmp_path: Path) -> None:
    done, report = run_hil(tmp_path, "--target", "native", "--seconds", "1", "--faults",
                           "duplicate=0.05,include_time_sync=1,seed=2")
    assert done.returncode == 0, done.stderr
    assert report["link"]["faults"]["duplicated"] > 50
    assert report["link"]["tick_acks"] == 1000 and report["link"]["unacknowledged_ticks"] == 0


def test_corrupted_frames_are_counted_by_the_firmware_and_fail_the_run(tmp_path: Path) -> None:
    done, report = run_hil(tmp_path, "--target", "native", "--seconds", "2", "--faults",
                           "corrupt=0.01,seed=3")
    assert done.returncode == 1, done.stderr
    corrupted = report["link"]["faults"]["corrupted"]
    counted = report["link"]["firmware_protocol_errors"]  # FirmwareStatus, every 100 ms
    assert corrupted > 20
    assert 0.8 * corrupted <= counted <= corrupted, (counted, corrupted)
    assert "protocol errors on the link" in report["failures"]


def test_a_dropped_time_sync_is_diagnosed_by_name(tmp_path: Path) -> None:
    done, report = run_hil(tmp_path, "--target", "native", "--seconds", "2", "--step-timeout",
                           "0.5", "--faults", "drop=0.01,include_time_sync=1,seed=1")
    assert done.returncode == 1, done.stderr
    assert re.search(r"target native: no TickAck for step \d+ ms within 0.5 s wall; last frame "
                     r"from the firmware: TickAck", report["link"]["error"]), report["link"]
    assert report["link"]["unacknowledged_ticks"] == 1


def test_socketcan_needs_an_interface_or_is_skipped(tmp_path: Path) -> None:
    if not Path("/sys/class/net/vcan0").exists():
        pytest.skip("no vcan0 on this machine (scripts/with-vcan is not there yet)")
    done, report = run_hil(tmp_path, "--target", "native-socketcan:vcan0", "--seconds", "2")
    assert done.returncode == 0, done.stderr
    assert report["link"]["transport"] == "socketcan"


def bench_targets(config) -> list[str]:
    return config.getoption("--hil-target") if config else []


@pytest.mark.parametrize("index", range(4))
def test_bench_target_runs_the_regression(request, tmp_path: Path, index: int) -> None:
    targets = request.config.getoption("--hil-target")
    if index >= len(targets):
        pytest.skip("no bench target given (pytest --hil-target serial:/dev/ttyACM0 ...)")
    target = targets[index]
    device = target.partition(":")[2].partition("@")[0]
    if target.startswith("serial:") and not Path(device).exists():
        pytest.skip(f"bench target {target}: {device} is absent")
    if target.startswith("socketcan:") and not Path(f"/sys/class/net/{device}").exists():
        pytest.skip(f"bench target {target}: interface {device} is absent")
    done, report = run_hil(tmp_path, "--target", target, timeout=600)
    assert done.returncode == 0, done.stderr
    assert report["result"] == "pass"


def test_several_scenarios_and_plots(tmp_path: Path) -> None:
    straight = ROOT / "hil" / "scenarios" / "straight.yaml"
    report = tmp_path / "runs.json"
    done = subprocess.run([str(HIL), "run", str(TABLE3_1), str(straight), "--target", "native",
                           "--seconds", "0.5", "--json", str(report), "--plots",
                           str(tmp_path / "plots")], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    runs = json.loads(report.read_text())
    assert runs["result"] == "pass" and len(runs["runs"]) == 2
    assert [r["scenario_file"] for r in runs["runs"]] == [str(TABLE3_1), str(straight)]
    for run in runs["runs"]:
        name = run["scenario"]
        assert (tmp_path / "plots" / f"{name}.png").stat().st_size > 10000
        rows = (tmp_path / "plots" / name / "trajectory.csv").read_text().splitlines()
        assert rows[0] == "time_s,route_distance_m,speed_mps,psi_deg,phi_deg"
        assert len(rows) == 1 + 50  # every 10 ms of 0.5 s
    # A bad scenario file is refused with the loader's message and status 2.
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [unclosed\n")
    done = subprocess.run([str(HIL), "run", str(bad), "--target", "native"], capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 2 and "bad.yaml" in done.stderr, done.stderr


SIMAVR_IMAGE = BUILD / "robot_mega2560_hil" / "pipenav-robot-hil.elf"


def test_simavr_follows_the_sil(tmp_path: Path) -> None:
    """The AVR image in simavr drives table3-1 as the SIL does. Breaks when the HIL board's
    lock-step gate gives the kernel a wrong time base (the wheel speeds divide by cycles(): a
    frozen or restarted Timer1 made the robot run away at 1.67 m/s), or when its boot meets the
    world at another tick than the native board's (the first move waits for a gyro calibration
    over a window of kernel time: 0.65 s later, 6.6 cm short after 5 s). docs/hil-rig.md."""
    if not SIMAVR_IMAGE.exists():
        pytest.skip(f"{SIMAVR_IMAGE} is missing: cmake --preset robot_mega2560_hil && "
                    "cmake --build --preset robot_mega2560_hil")
    sil_json = tmp_path / "sil.json"
    # 5 s: the first move waits for the gyro calibration (up to 3 s: docs/control.md, "Gyro
    # bias"), and the comparison means something only once the robot drives.
    subprocess.run([str(SIL), str(TABLE3_1), "--seconds", "5", "--json", str(sil_json),
                    "--console", os.devnull], check=True, capture_output=True, timeout=60)
    sil_report = json.loads(sil_json.read_text())
    sil = sil_report["ground_truth"]
    assert sil["speed_mps"] > 0.05, sil
    done, report = run_hil(tmp_path, "--target", "simavr", "--seconds", "5", timeout=300)
    assert done.returncode == 0, done.stderr
    assert report["result"] == "pass", report["failures"]
    assert report["link"]["tick_acks"] == 5000
    assert report["link"]["firmware_protocol_errors"] == 0
    # The settle time counts from the command at 0 s and so includes the wait for the gyro
    # calibration: a boot that meets the world at another tick passes it a half window (0.64 s)
    # later or earlier.
    settle_s = report["control"]["speed_settle_s"]
    assert settle_s is not None, report["control"]
    assert abs(settle_s - sil_report["control"]["speed_settle_s"]) <= 0.1, report["control"]
    truth = report["ground_truth"]
    # The AVR's float and the link-fed IMU (no fake-chip quantisation or noise) differ from
    # the native build's: allowed 0.02 m/s, 5 cm and 2 deg after 5 s.
    assert abs(truth["speed_mps"] - sil["speed_mps"]) <= 0.02, (truth, sil)
    assert abs(truth["route_distance_m"] - sil["route_distance_m"]) <= 0.05, (truth, sil)
    assert abs(truth["phi_deg"] - sil["phi_deg"]) <= 2.0, (truth, sil)
