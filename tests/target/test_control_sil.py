"""Motion control in closed loop: the robot firmware's controller (native build) against the
world model through the SIL runner, on the seed paper's Table III starts (phase 1: stabilise and
track a speed in a straight 14-in pipe) and beyond them (speeds to 1.0 m/s, 25 deg starts, flow
either way, 9 and 22 in, wet and dry). Bounds are the figures measured with margin; the measured
values are in docs/control.md."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import json
import subprocess

import pytest

from conftest import ROOT

SIL = ROOT / "hil" / "pipenav-sil"

# (scenario, Vd m/s) — Table III iterations 1..4.
TABLE3 = [("table3-1", 0.10), ("table3-2", 0.20), ("table3-3", 0.30), ("table3-4", 0.35)]


# Beyond Table III (hil/scenarios/phase1-*.yaml): (scenario, Vd, settle bound s, final tilt
# bound deg). Measured: settling 1.5..4.6 s (4.6 s: the ramp to 1.0 m/s; 4.4 s: the dry 22-in
# pipe, whose top wheel carries least, 5.4 s before the fixed-point rework of docs/control.md "AVR
# cost"), bands <= 0.20 deg, final tilt <= 3.0 deg (the dry sag).
BEYOND = [
    ("phase1-fast", 1.0, 7.0, 3.0),
    ("phase1-tilt-psi25", 0.3, 3.0, 3.0),
    ("phase1-tilt-phi25", 0.3, 3.0, 3.0),
    ("phase1-tilt-both", 0.3, 3.0, 3.0),
    ("phase1-flow-against", 0.5, 4.5, 3.5),
    ("phase1-flow-with", 0.5, 4.5, 3.5),
    ("phase1-pipe9", 0.3, 3.0, 3.0),
    ("phase1-pipe22", 0.3, 3.0, 3.0),
    ("phase1-pipe9-dry", 0.3, 3.0, 3.5),
    ("phase1-pipe22-dry", 0.3, 7.5, 3.5),
]


def run_control(tmp_path, scenario: str) -> tuple[dict, list[str]]:
    report_path = tmp_path / "report.json"
    proc = subprocess.run(
        [str(SIL), str(ROOT / "hil" / "scenarios" / f"{scenario}.yaml"),
         "--json", str(report_path), "--console", str(tmp_path / "console.log")],
        capture_output=True, text=True, timeout=120, cwd=ROOT,
    )
    assert proc.returncode == 0, proc.stderr
    console = (tmp_path / "console.log").read_text().splitlines()
    return json.loads(report_path.read_text()), console


@pytest.mark.parametrize("scenario,speed_mps", TABLE3)
def test_table3_iteration_tracks_speed_and_holds_attitude(tmp_path, scenario, speed_mps):
    report, console = run_control(tmp_path, scenario)
    control = report["control"]
    assert control["speed_setpoint_mps"] == pytest.approx(speed_mps)
    # Measured: RMS <= 0.0006 m/s, settling 0.5..1.7 s, bands <= 0.31 deg.
    assert control["speed_rms_error_mps"] < 0.003
    assert control["speed_settle_s"] is not None and control["speed_settle_s"] < 3.0
    assert control["phi_band_deg"] < 1.0, "steady-state half-band within the +-1 deg aim"
    assert control["psi_band_deg"] < 1.0
    truth = report["ground_truth"]
    assert truth["speed_mps"] == pytest.approx(speed_mps, abs=0.01)
    # The LQR has no integral action: the dry pipe leaves a sag of up to 2.2 deg (measured).
    assert abs(truth["phi_deg"]) < 3.0 and abs(truth["psi_deg"]) < 3.0
    assert truth["route_distance_m"] > 0.3 + 0.8 * speed_mps * 18, "it drove the distance"
    assert report["link"]["control_commands_to_firmware"] == 1
    last_devices = [line for line in console if line.startswith("devices ")][-1]
    assert " motors=armed phase=1 fault=0 " in last_devices, last_devices


@pytest.mark.parametrize("scenario,speed_mps,settle_s,final_tilt_deg", BEYOND)
def test_phase1_beyond_table3(tmp_path, scenario, speed_mps, settle_s, final_tilt_deg):
    report, _ = run_control(tmp_path, scenario)
    assert report["result"] == "pass", report["failures"]
    control = report["control"]
    assert control["speed_rms_error_mps"] < 0.003
    assert control["speed_settle_s"] is not None and control["speed_settle_s"] < settle_s
    assert control["phi_band_deg"] < 1.0 and control["psi_band_deg"] < 1.0
    truth = report["ground_truth"]
    assert truth["speed_mps"] == pytest.approx(speed_mps, abs=0.01)
    assert abs(truth["phi_deg"]) < final_tilt_deg and abs(truth["psi_deg"]) < final_tilt_deg


# The turn phase through 14-in bends (hil/scenarios/turn-bend*.yaml). Measured: every turn
# succeeded with a rotation error of -5.0 to -5.7 deg, in 2.8 s (45), 5.6 s (90), 8.4 s (135),
# and the controller went back to phase 1 with no fault.
@pytest.mark.parametrize("angle_deg,duration_s", [(45, 4.0), (90, 7.5), (135, 11.0)])
def test_turn_through_a_bend_succeeds_and_returns_to_phase1(tmp_path, angle_deg, duration_s):
    report, console = run_control(tmp_path, f"turn-bend{angle_deg}")
    assert report["result"] == "pass", report["failures"]
    turns = report["control"]["turns"]
    assert len(turns) == 1 and turns[0]["outcome"] == "succeeded", turns
    assert turns[0]["type"] == f"bend{angle_deg}"
    assert abs(turns[0]["rotation_error_deg"]) < 8.0
    assert turns[0]["duration_s"] < duration_s
    last_devices = [line for line in console if line.startswith("devices ")][-1]
    assert " phase=1 fault=0 " in last_devices, last_devices
