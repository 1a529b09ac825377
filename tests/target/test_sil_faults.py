"""World faults (a scenario's `faults:` list) reach the firmware through its device fakes and
real drivers in pipenav-sil: the battery ADC, the CC1200 RX FIFO, the MPU-6050 registers, the
encoder edges. The firmware's failsafes (docs/control.md, "Failsafes") answer each motion fault
with its fault code in the devices line and the bridges off, within the latency stated there;
the world's ground truth shows the robot held."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import csv
import json
import re
import subprocess
from pathlib import Path

import pytest

from conftest import BUILD, ROOT

SIL = BUILD / "host" / "hil" / "sil" / "pipenav-sil"
BENCH = ROOT / "hil" / "scenarios" / "single-junction.yaml"  # dry pipe, relay heard all along
# Driving: 0.2 m/s in a dry 14-in pipe from 0 s (moving from about 2 s, after the gyro
# calibration), wheel 1 on top; the drive comes from wheel 0 (wheels 1 and 2 near 0 duty).
DRIVING = ROOT / "hil" / "scenarios" / "table3-2.yaml"
BEND = ROOT / "hil" / "scenarios" / "turn-bend90.yaml"  # the turn command at 2 m, about 10 s
FAULT_AT_S = 8.0


def run_with_faults(tmp_path: Path, faults: str, base: Path = BENCH,
                    seconds: float = 5, seed: int | None = None) -> tuple[dict, str, list[dict]]:
    if not SIL.exists():
        pytest.fail(f"{SIL} is missing: run scripts/build host", pytrace=False)
    scenario = tmp_path / "faulty.yaml"
    scenario.write_text(base.read_text() + faults)
    report = tmp_path / "report.json"
    console = tmp_path / "console.log"
    proc = subprocess.run(
        [str(SIL), str(scenario), "--seconds", str(seconds), "--json", str(report), "--console",
         str(console), "--csv", str(tmp_path)] + ([] if seed is None else ["--seed", str(seed)]),
        capture_output=True, text=True, timeout=60, cwd=ROOT,
    )
    assert proc.returncode in (0, 1), proc.stderr
    with open(tmp_path / "trajectory.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return json.loads(report.read_text()), console.read_text(), rows


def last_devices(console: str) -> str:
    return [line for line in console.splitlines() if line.startswith("devices ")][-1]


def disarmed_from_s(rows: list[dict], after_s: float) -> float | None:
    """The time from which every duty the world got stayed 0 to the end (after `after_s`)."""
    since = None
    for row in rows:
        t = float(row["time_s"])
        if t < after_s:
            continue
        idle = all(float(row[f"duty{i}"]) == 0.0 for i in range(3))
        since = (since if since is not None else t) if idle else None
    return since


def test_radio_loss_halves_the_packets_reaching_the_rx_fifo(tmp_path):
    clean, _, _ = run_with_faults(tmp_path, "")
    lossy, _, _ = run_with_faults(tmp_path, "faults:\n  - {kind: radioLoss, atS: 0, lossRate: 0.5}\n")
    # The relay node's own firmware advertises every 92..107 ms: every one arrives when clean.
    sent = clean["relay_nodes"][0]["packets_sent"]
    assert 45 <= sent <= 55 and clean["link"]["radio_packets_into_rx_fifo"] == sent
    assert 0.3 * sent <= lossy["link"]["radio_packets_into_rx_fifo"] <= 0.7 * sent


def test_corrupt_packets_fail_the_firmware_crc_check(tmp_path):
    _, clean, _ = run_with_faults(tmp_path, "")
    report, corrupt, _ = run_with_faults(
        tmp_path, "faults:\n  - {kind: radioCorruption, atS: 0, bitErrorRate: 0.01}\n")
    # Every packet still reaches the FIFO; those with bit errors carry CRC_OK = 0 and the
    # firmware does not count them as received.
    assert report["link"]["radio_packets_into_rx_fifo"] == report["relay_nodes"][0]["packets_sent"]
    good = int(re.search(r"radio_rx=(\d+)", last_devices(clean)).group(1))
    kept = int(re.search(r"radio_rx=(\d+)", last_devices(corrupt)).group(1))
    assert kept < good - 3, (kept, good)


def test_battery_sag_shows_in_the_firmware_battery_reading(tmp_path):
    _, clean, _ = run_with_faults(tmp_path, "")
    _, sagging, _ = run_with_faults(tmp_path, "faults:\n  - {kind: batterySag, atS: 1, sagV: 2}\n")
    before = float(re.search(r"battery_v=([\d.]+)", last_devices(clean)).group(1))
    after = float(re.search(r"battery_v=([\d.]+)", last_devices(sagging)).group(1))
    assert after == pytest.approx(before - 2.0, abs=0.1)


def test_a_clean_drive_keeps_the_bridges_armed_without_a_fault(tmp_path):
    _, console, rows = run_with_faults(tmp_path, "", DRIVING, seconds=FAULT_AT_S + 6)
    assert " motors=armed phase=1 fault=0 " in last_devices(console)
    assert disarmed_from_s(rows, FAULT_AT_S) is None


# (fault, code, latency bound in s): docs/control.md, "Failsafes". A driven wheel's encoder
# fault is confirmed in 0.24 s; an undriven one's after 0.75 m of travel (3.75 s at 0.2 m/s);
# the battery after 2 s below 10.5 V (3.98 V: the case; 10.2 V: robot.yaml's pack at
# 0 % charge). With no voltage at all (the ADC at 0 reads as no reading: an open sense line) the
# wheels stop for want of it and the jam rule answers after 1 s.
MOTION_FAULTS = [
    ("encoderStuck, wheel: 0", 3, 0.5),
    ("encoderStuck, wheel: 1", 3, 4.3),
    ("encoderReversed, wheel: 0", 4, 0.5),
    ("encoderReversed, wheel: 2", 4, 4.3),
    ("batterySag, sagV: 8.9", 7, 2.5),
    ("batterySag, sagV: 2.7", 7, 4.5),  # in range: the channel's 1-s filter first
    ("batterySag, sagV: 13", 5, 2.0),
]


@pytest.mark.parametrize("fault,code,latency_s", MOTION_FAULTS,
                         ids=[f[0].replace(", ", "-").replace(": ", "") for f in MOTION_FAULTS])
def test_a_motion_fault_disarms_the_bridges_with_its_code(tmp_path, fault, code, latency_s):
    faults = f"faults:\n  - {{kind: {fault}, atS: {FAULT_AT_S}}}\n"
    report, console, rows = run_with_faults(tmp_path, faults, DRIVING, seconds=FAULT_AT_S + 6)
    assert f" motors=disarmed phase=0 fault={code} " in last_devices(console), last_devices(console)
    stopped = disarmed_from_s(rows, FAULT_AT_S)
    assert stopped is not None, "the duties stay 0 to the end"
    assert stopped - FAULT_AT_S <= latency_s, stopped
    assert report["ground_truth"]["speed_mps"] == pytest.approx(0.0, abs=0.01), "held"
    assert not report["ground_truth"]["jammed"]


def test_a_20_deg_s_gyro_bias_from_boot_refuses_to_move(tmp_path):
    report, console, rows = run_with_faults(
        tmp_path, "faults:\n  - {kind: imuBias, atS: 0, axis: z, gyroBiasDegps: 20}\n", DRIVING,
        seconds=8)
    assert " motors=disarmed phase=0 fault=6 " in last_devices(console), last_devices(console)
    assert disarmed_from_s(rows, 0.0) == pytest.approx(0.0, abs=0.02), "never driven"
    assert report["ground_truth"]["route_distance_m"] == pytest.approx(0.5, abs=0.01)


def test_an_imu_frozen_before_a_bend_stops_the_turn_instead_of_jamming(tmp_path):
    # The world repeats one sample (the native board's MPU-6050 fake adds its few LSB of noise,
    # so the driver's identical-burst rule does not see it): the gyro shows no rotation while
    # the wheels roll through the bend. Without the failsafe the robot jams at 30 deg of tilt.
    report, console, rows = run_with_faults(
        tmp_path, "faults:\n  - {kind: imuStuck, atS: 5}\n", BEND, seconds=20)
    assert " motors=disarmed phase=0 fault=8 " in last_devices(console), last_devices(console)
    assert not report["ground_truth"]["jammed"]
    stopped = disarmed_from_s(rows, 5.0)
    turn_at = next(float(r["time_s"]) for r in rows if r["turn_rotation_deg"] != "")
    assert stopped is not None and 0.0 <= stopped - turn_at <= 1.0, (turn_at, stopped)


# Motor faults act on the plant (a held wheel, a gearbox passing a share of the torque), not on
# a sensor: what the firmware sees of them is the encoders and the IMU responding to the body.
SEEDS = [1, 2, 3]


@pytest.mark.xfail(strict=True, reason=(
    "firmware gap (apps/robot/control/health_monitor.hpp, checkEncoder): a held driven wheel "
    "slides on the wall and pivots the body (phi 1.4 -> 25 deg in 0.6 s); the tilt-rate "
    "correction then explains the wheel's zero count (corrected wheel 3-5 rad/s, at least half "
    "the median), so neither EncoderStalled nor Jammed (the other wheels turn) trips and the "
    "body jams at 30 deg 0.67-0.75 s after the stall with the bridges armed, fault=0"))
@pytest.mark.parametrize("wheel", [0, 1])
@pytest.mark.parametrize("seed", SEEDS)
def test_a_stalled_motor_stops_the_robot_before_it_jams(tmp_path, wheel, seed):
    # docs/control.md, "Failsafes": a driven wheel that shows no count is a broken encoder or a
    # stalled motor after 0.24 s (code 3); the robot must be held, not wedged.
    faults = f"faults:\n  - {{kind: motorStalled, wheel: {wheel}, atS: {FAULT_AT_S}}}\n"
    report, console, rows = run_with_faults(tmp_path, faults, DRIVING, seconds=FAULT_AT_S + 6,
                                            seed=seed)
    assert not report["ground_truth"]["jammed"], "the held wheel pivoted the body into the wall"
    assert " motors=disarmed phase=0 fault=3 " in last_devices(console), last_devices(console)
    stopped = disarmed_from_s(rows, FAULT_AT_S)
    assert stopped is not None and stopped - FAULT_AT_S <= 0.5, stopped


@pytest.mark.parametrize("factor", [0.0, 0.3])
@pytest.mark.parametrize("seed", SEEDS)
def test_a_weak_driving_motor_is_made_up_by_the_speed_loop(tmp_path, factor, seed):
    # Wheel 0 carries the drive in the dry pipe (duty 0.35; wheels 1 and 2 near 0). With its
    # gearbox passing 30 % or none of the torque the wheel still rolls with the body, so the
    # encoders show nothing wrong; the speed PIDs raise the other wheels' duties and the robot
    # keeps its 0.2 m/s with no fault: no failsafe is due, and none trips.
    faults = (f"faults:\n  - {{kind: motorWeak, wheel: 0, torqueFactor: {factor}, "
              f"atS: {FAULT_AT_S}}}\n")
    report, console, rows = run_with_faults(tmp_path, faults, DRIVING, seconds=FAULT_AT_S + 6,
                                            seed=seed)
    assert " motors=armed phase=1 fault=0 " in last_devices(console), last_devices(console)
    assert not report["ground_truth"]["jammed"]
    late = [float(r["speed_mps"]) for r in rows if float(r["time_s"]) >= FAULT_AT_S + 3]
    assert sum(late) / len(late) == pytest.approx(0.2, abs=0.02)
    # The fault did act: the same speed takes more duty (the weak wheel's own PID raises it, and
    # with no torque at all the other wheels carry the drive).
    def total_duty(rs: list[dict]) -> float:
        return sum(abs(float(r[f"duty{i}"])) for r in rs for i in range(3)) / len(rs)
    before = [r for r in rows if FAULT_AT_S - 2 <= float(r["time_s"]) < FAULT_AT_S]
    after = [r for r in rows if float(r["time_s"]) >= FAULT_AT_S + 3]
    assert total_duty(after) > total_duty(before) + 0.1, (total_duty(before), total_duty(after))


# Water sensor faults act on the ADC inputs of the water-quality channels (the sensor's own output
# is unchanged). A mission takes the samples: the mission-faults network with the documented
# default water (docs/world-model.md: pH 7.6, 0.8 mg/L Cl, 1 NTU, 450 uS/cm, 14 degC), which
# every channel reads in range without a fault (flags=0).
MISSION = ROOT / "hil" / "scenarios" / "mission-faults-clean.yaml"
DEFAULT_WATER = "waterQualityV: [2.39, 0.90, 4.197, 1.90, 0.64]"
WATER_NAMES = ["ph", "cl_mgl", "turb_ntu", "cond_uscm", "temp_c"]


def run_mission_with_faults(tmp_path: Path, faults: str, seed: int) -> tuple[dict, str, list[dict]]:
    text = re.sub(r"^waterQualityV:.*$", DEFAULT_WATER, MISSION.read_text(), flags=re.M)
    scenario = tmp_path / "water.yaml"
    scenario.write_text(text + faults)
    report, console, log = (tmp_path / n for n in ("report.json", "console.log", "sil.log"))
    proc = subprocess.run(
        [str(SIL), str(scenario), "--mission", "--seed", str(seed), "--json", str(report),
         "--console", str(console), "--log", str(log)],
        capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert proc.returncode in (0, 1), proc.stderr
    records = [dict(f.split("=", 1) for f in line.split("PNU1 ", 1)[1].split())
               for line in log.read_text().splitlines() if "PNU1 " in line and " ev=data " in line]
    return json.loads(report.read_text()), console.read_text(), records


@pytest.mark.parametrize("kind,channel", [("waterSensorOpen", 1), ("waterSensorShort", 3)])
@pytest.mark.parametrize("seed", [3, 4, 5])
def test_a_water_sensor_open_or_short_is_flagged_in_every_record(tmp_path, kind, channel, seed):
    faults = f"faults:\n  - {{kind: {kind}, channel: {channel}, atS: 0}}\n"
    report, console, records = run_mission_with_faults(tmp_path, faults, seed)
    # The mission itself is not a water sensor's business: it completes as without the fault.
    assert report["mission_outcome"] == "completed", report["failures"]
    assert report["samples_delivered"] == report["samples_taken"] >= 3
    assert len(records) == report["samples_delivered"]
    for record in records:
        # Flagged (bit `channel` of the data packet's flags: sensor failed), never a plausible
        # value passed off as a measurement; the other four channels are in range and unflagged.
        assert int(record["flags"]) == 1 << channel, record
        milli = [int(record[f"s{i}_milli"]) for i in range(5)]
        assert 7000 <= milli[0] <= 8200 and 300000 <= milli[3] <= 600000 or channel == 3, milli
        assert 500 <= milli[1] <= 1100 or channel == 1, milli
    # The status line names the channel saturated (an ADC at 0 or at full scale) and shows values
    # on the others.
    water = [line for line in console.splitlines() if line.startswith("water ")][-1]
    fields = dict(f.split("=", 1) for f in water.split()[1:])
    assert fields[WATER_NAMES[channel]] == "sat", water
    for i, name in enumerate(WATER_NAMES):
        if i != channel:
            float(fields[name].rstrip("!"))
            assert not fields[name].endswith("!"), water


# A noisy IMU (the world's imuNoisy: extra white noise on every axis, from 0 s, through the
# MPU-6050 fake's registers) in the 90-degree bend. "Moderate": 1 deg/s on the gyro (30 times
# the chip's own 0.034 deg/s), 0.3 m/s^2 on the accelerometer. The defined outcome: the bend is
# passed, or the firmware flags the IMU and holds the robot. Measured (docs/world-model.md):
# no fault on any seed, the bend passed on seeds 1, 3, 5 and misaligned on 2 and 4.
NOISY_MISALIGNS = ("firmware gap: no IMU noise check and the turn's rotation feedback takes "
                   "the noise; seed 2 misaligned (rotation error 4.7 deg, tilt 6.5 deg), seed 4 "
                   "(-4.0 deg, 5.7 deg) with fault=0; both pass without the fault")


@pytest.mark.parametrize("seed", [1, pytest.param(2, marks=pytest.mark.xfail(
    strict=True, reason=NOISY_MISALIGNS)), 3, pytest.param(4, marks=pytest.mark.xfail(
        strict=True, reason=NOISY_MISALIGNS)), 5])
def test_a_moderately_noisy_imu_still_gets_through_a_bend_or_is_flagged(tmp_path, seed):
    report, console, rows = run_with_faults(
        tmp_path, "faults:\n  - {kind: imuNoisy, atS: 0, gyroNoiseDegps: 1, accelNoiseMps2: 0.3}\n",
        BEND, seconds=20, seed=seed)
    devices = last_devices(console)
    flagged = " motors=disarmed phase=0 " in devices and " fault=0 " not in devices
    turns = report["control"]["turns"]
    assert flagged or (len(turns) == 1 and turns[0]["outcome"] == "succeeded"), (devices, turns)
    assert not report["ground_truth"]["jammed"]
