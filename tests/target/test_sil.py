"""The software-in-the-loop runner: the robot firmware against the world model in lock-step."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import csv
import json
import math
import os
import struct
import subprocess
from pathlib import Path

import pytest

from conftest import BUILD, ROOT

# The wrapper builds build/host first; with PIPENAV_BUILD_DIR the runner of that build is used.
SIL = (
    BUILD / "host" / "hil" / "sil" / "pipenav-sil"
    if "PIPENAV_BUILD_DIR" in os.environ
    else ROOT / "hil" / "pipenav-sil"
)
SCENARIOS = ROOT / "hil" / "scenarios"
PLOT_RUN = ROOT / "hil" / "tools" / "plot_run.py"
METRICS = ("speed_rms_error_mps", "speed_settle_s", "attitude_settle_s", "phi_band_deg",
           "psi_band_deg")


def run_sil(*args: str, timeout: float = 120) -> subprocess.CompletedProcess[str]:
    """Runs pipenav-sil with `args` from the repository root."""
    return subprocess.run(
        [str(SIL), *args], capture_output=True, text=True, timeout=timeout, cwd=ROOT
    )


def run_report(tmp_path: Path, scenario: str, *args: str) -> dict:
    """Runs a scenario (a name under hil/scenarios or a path) and returns its JSON report."""
    path = Path(scenario) if scenario.endswith(".yaml") else SCENARIOS / f"{scenario}.yaml"
    scenario = path.stem
    report = tmp_path / f"{scenario}.json"
    proc = run_sil(
        str(path),
        "--json", str(report),
        "--console", str(tmp_path / f"{scenario}-console.log"),
        *args,
    )
    assert proc.returncode == 0, proc.stderr
    return json.loads(report.read_text())


def test_single_junction_runs_lock_step_and_hears_the_relay(tmp_path):
    report = run_report(tmp_path, "single-junction", "--seconds", "5")
    assert report["result"] == "pass", report["failures"]
    assert report["sim_time_s"] == 5
    assert report["wall_time_s"] > 0
    link = report["link"]
    assert link["tick_acks"] == 5000, "the firmware answered every millisecond of the world"
    assert link["unacknowledged_ticks"] == 0
    assert link["rig_protocol_errors"] == 0 and link["firmware_protocol_errors"] == 0
    # Dry pipe: the one relay node's advertisements (its own firmware's AAT, every 92-107 ms)
    # reach the robot's CC1200 all along (paper V-C).
    adverts = report["relay_nodes"][0]["packets_sent"]
    assert 45 <= adverts <= 55, report["relay_nodes"]
    assert link["radio_packets_into_rx_fifo"] == adverts
    console = (tmp_path / "single-junction-console.log").read_text()
    assert "radio=ok imu=ok" in console.splitlines()[0]
    last_devices = [line for line in console.splitlines() if line.startswith("devices ")][-1]
    assert int(last_devices.split("radio_rx=")[1].split()[0]) >= 40, last_devices
    truth = report["ground_truth"]
    assert truth["jammed"] is False
    assert truth["route_distance_m"] == pytest.approx(0.3, abs=0.01), "motors stay disarmed"
    assert report["firmware"]["watchdog_expired"] is False


def test_every_relay_node_runs_its_own_firmware_in_lock_step(tmp_path):
    report = run_report(tmp_path, "network-bend-tee", "--seconds", "3")
    assert report["result"] == "pass", report["failures"]
    nodes = report["relay_nodes"]
    assert [n["rna"] for n in nodes] == [1, 2, 3], "one firmware per relay node of the network"
    # Each node's kernel ticked every millisecond of the world (its boot takes none).
    assert all(n["firmware_ticks"] >= 2990 for n in nodes), nodes
    mission = report["mission"]
    assert mission["relay_nodes_planned"] == 2, "rna 3 is on the run not taken"
    assert [s["configuration"] for s in mission["stops"]] == ["bend90", "teeBranch"]


def test_mission_log_tells_each_fitting_passage(tmp_path):
    log = tmp_path / "mission.log"
    run_report(tmp_path, "turn-tee-pipe9", "--log", str(log))
    lines = log.read_text().splitlines()
    assert any("world: enters tee1 (teeBranch)" in line for line in lines), lines
    leaves = [line for line in lines if "world: leaves tee1: succeeded" in line]
    assert len(leaves) == 1, lines


def test_buried_network_beacons_do_not_reach_the_robot_at_the_launch(tmp_path):
    report = run_report(tmp_path, "network-bend-tee", "--seconds", "2")
    assert report["result"] == "pass"
    assert all(node["packets_sent"] > 0 for node in report["relay_nodes"]), report["relay_nodes"]
    assert report["link"]["radio_packets_into_rx_fifo"] == 0


def test_same_seed_gives_identical_runs(tmp_path):
    first = run_report(tmp_path, "single-junction", "--seconds", "2", "--seed", "11",
                       "--csv", str(tmp_path / "a"))
    second = run_report(tmp_path, "single-junction", "--seconds", "2", "--seed", "11",
                        "--csv", str(tmp_path / "b"))
    assert first["seed"] == 11
    for key in ("ground_truth", "link", "firmware", "sim_time_s"):
        assert first[key] == second[key], key
    assert (tmp_path / "a" / "trajectory.csv").read_bytes() == (
        tmp_path / "b" / "trajectory.csv"
    ).read_bytes()


def test_csv_log_has_a_row_every_10_ms(tmp_path):
    run_report(tmp_path, "straight", "--seconds", "1", "--csv", str(tmp_path / "log"))
    with open(tmp_path / "log" / "trajectory.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 100
    assert {"time_s", "route_distance_m", "speed_mps", "psi_deg", "phi_deg", "duty0"} <= set(
        rows[0]
    )


def test_bad_scenario_names_file_line_and_field(tmp_path):
    bad = ROOT / "tests" / "unit" / "hil" / "sim" / "data" / "bad-diameter.yaml"
    proc = run_sil(str(bad))
    assert proc.returncode == 2
    assert "bad-diameter.yaml:13:" in proc.stderr
    assert "diameterIn" in proc.stderr


def test_missing_scenario_and_bad_arguments_are_refused():
    proc = run_sil("/no/such/scenario.yaml")
    assert proc.returncode == 2 and "cannot open" in proc.stderr
    proc = run_sil(str(SCENARIOS / "straight.yaml"), "--seconds", "-3")
    assert proc.returncode == 2 and "usage:" in proc.stderr


def test_table3_scenario_reports_control_metrics(tmp_path):
    """A control block gives numbers; durationS is the run length without --seconds."""
    report = run_report(tmp_path, "table3-2")
    assert report["result"] == "pass", report["failures"]
    assert report["sim_time_s"] == 20 and report["stop_reason"] == "time limit"
    control = report["control"]
    assert control["commands"] == [{
        "at_s": 0, "at_route_m": None, "phase": "trackSpeed", "speed_mps": 0.2,
        "turn_angle_deg": 0, "turn_azimuth_deg": 0, "pipe_diameter_in": 0,
        "turn_radius_diameters": 0, "sent_at_s": 0,
    }]
    assert control["evaluated_command"] == 0
    assert control["speed_setpoint_mps"] == pytest.approx(0.2)
    assert control["window"] == {
        "command_at_s": 0, "interval_end_s": 20, "steady_state_from_s": 10,
        "steady_state_to_s": 20, "steady_state_samples": 10001,
    }
    assert control["speed_band_mps"] == pytest.approx(0.02)
    assert control["attitude_band_deg"] == 2
    # The figures the firmware's controller reaches (test_control_sil.py holds the bounds over
    # the other runs): it tracks 0.2 m/s within a few mm/s and holds the band.
    assert 0 <= control["speed_rms_error_mps"] < 0.003
    assert 0 <= control["phi_band_deg"] < 1.0 and 0 <= control["psi_band_deg"] < 1.0
    for key in ("speed_settle_s", "attitude_settle_s"):
        assert control[key] is not None and 0 < control[key] < 5.0, key
    assert control["turns"] == []
    assert report["link"]["control_commands_sent"] == 1
    assert report["link"]["control_commands_to_firmware"] == 1


def test_seconds_overrides_the_duration_and_a_window_beyond_the_run_is_null(tmp_path):
    report = run_report(tmp_path, "table3-1", "--seconds", "3")
    assert report["sim_time_s"] == 3
    control = report["control"]
    assert control["window"]["interval_end_s"] == 3
    assert control["window"]["steady_state_samples"] == 0
    assert control["speed_rms_error_mps"] is None
    assert control["phi_band_deg"] is None and control["psi_band_deg"] is None


def test_scenario_without_control_reports_null_metrics(tmp_path):
    report = run_report(tmp_path, "straight", "--seconds", "1")
    control = report["control"]
    assert control["commands"] == []
    for key in (*METRICS, "evaluated_command", "speed_setpoint_mps", "window"):
        assert control[key] is None, key
    assert report["link"]["control_commands_sent"] == 0
    assert report["link"]["control_commands_to_firmware"] == 0


SCHEDULE = """# {name} — a schedule of every phase for the SIL tests.
# SPDX-License-Identifier: Apache-2.0
name: schedule
network:
  fittings:
    - {{id: launch, type: end}}
    - {{id: cap, type: end}}
  segments:
    - {{id: pipe, from: launch, to: cap, lengthM: 10.0, diameterIn: 14, filled: false}}
route: {{start: launch, segments: [pipe]}}
control:
  durationS: 1.5
  commands:
    - {{atS: 0.0, phase: trackSpeed, speedMps: 0.25}}
    - {{atS: 0.4, phase: holdStill}}
    - {{atS: 0.7004, phase: turn, turnAngleDeg: 90, turnAzimuthDeg: -90, pipeDiameterIn: 14,
        turnRadiusDiameters: 1.5}}
    - {{atS: 1.2, phase: idle}}
  metrics: {{command: 1}}
"""


def test_scheduled_commands_reach_the_firmware_at_their_times(tmp_path):
    scenario = tmp_path / "schedule.yaml"
    scenario.write_text(SCHEDULE.format(name=scenario.name))
    report = run_report(tmp_path, str(scenario), "--csv", str(tmp_path / "log"))
    assert report["result"] == "pass", report["failures"]
    assert report["sim_time_s"] == 1.5
    link = report["link"]
    assert link["control_commands_sent"] == 4
    assert link["control_commands_to_firmware"] == 4
    assert link["firmware_protocol_errors"] == 0
    commands = report["control"]["commands"]
    assert [c["phase"] for c in commands] == ["trackSpeed", "holdStill", "turn", "idle"]
    # Sent with the sensor frames of the first millisecond at or after the scheduled time.
    assert [c["sent_at_s"] for c in commands] == [0, 0.4, 0.7, 1.2]
    assert (commands[2]["turn_angle_deg"], commands[2]["turn_azimuth_deg"]) == (90, -90)
    control = report["control"]
    assert control["evaluated_command"] == 1 and control["speed_setpoint_mps"] == 0
    assert control["window"]["command_at_s"] == 0.4
    # Command times count from the millisecond they are sent.
    assert control["window"]["interval_end_s"] == pytest.approx(0.7)
    assert control["window"]["steady_state_from_s"] == pytest.approx(0.55)
    with open(tmp_path / "log" / "trajectory.csv", newline="") as f:
        setpoints = {row["time_s"]: row["speed_setpoint_mps"] for row in csv.DictReader(f)}
    assert setpoints["0.1"] == "0.25" and setpoints["0.5"] == "0" and setpoints["1"] == ""
    # A run that ends first leaves the later commands unsent.
    short = run_report(tmp_path, str(scenario), "--seconds", "0.5")
    assert short["link"]["control_commands_to_firmware"] == 2
    assert [c["sent_at_s"] for c in short["control"]["commands"]] == [0, 0.4, None, None]


def png_size(path: Path) -> tuple[int, int]:
    """Width and height of a PNG, after checking its signature and IHDR chunk."""
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    length, kind = struct.unpack(">I4s", data[8:16])
    assert kind == b"IHDR" and length == 13
    assert data[-8:-4] == b"IEND"
    return struct.unpack(">II", data[16:24])


def test_plot_run_writes_a_fig19_style_png(tmp_path):
    pytest.importorskip("matplotlib")
    runs = []
    for name in ("table3-1", "table3-4"):
        run_report(tmp_path, name, "--seconds", "2", "--csv", str(tmp_path / name))
        runs.append(name)
    out = tmp_path / "plots" / "fig19.png"
    proc = subprocess.run(
        ["/usr/bin/python3", str(PLOT_RUN), str(out), *(str(tmp_path / r) for r in runs),
         "--report", *(str(tmp_path / f"{r}.json") for r in runs), "--title", "Table III"],
        capture_output=True, text=True, timeout=120, cwd=ROOT,
    )
    assert proc.returncode == 0, proc.stderr
    assert png_size(out) == (800, 800)
    assert out.stat().st_size > 10_000, "three panels of curves, not an empty canvas"
    bad = subprocess.run(
        ["/usr/bin/python3", str(PLOT_RUN), str(tmp_path / "x.png"), str(tmp_path / "none")],
        capture_output=True, text=True, timeout=60, cwd=ROOT,
    )
    assert bad.returncode == 2 and "plot_run:" in bad.stderr


def test_plot_run_adds_the_rotation_through_a_fitting(tmp_path):
    """A run through a bend gets a fourth panel: the body's rotation about the turn axis against
    the pipe's, from the CSV's turn columns (empty before the fitting, the bend's angle after)."""
    pytest.importorskip("matplotlib")
    run_report(tmp_path, "turn-bend90-pipe9", "--csv", str(tmp_path / "turn"))
    with open(tmp_path / "turn" / "trajectory.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert rows[0]["turn_rotation_deg"] == "" and rows[0]["pipe_rotation_deg"] == ""
    assert float(rows[-1]["pipe_rotation_deg"]) == 90.0
    assert abs(float(rows[-1]["turn_rotation_deg"]) - 90.0) < 2.0
    out = tmp_path / "turn.png"
    proc = subprocess.run(
        ["/usr/bin/python3", str(PLOT_RUN), str(out), str(tmp_path / "turn")],
        capture_output=True, text=True, timeout=120, cwd=ROOT,
    )
    assert proc.returncode == 0, proc.stderr
    assert png_size(out) == (800, 1050), "four panels"


def test_a_turn_placed_by_position_goes_when_the_robot_gets_there(tmp_path):
    """`atRouteM`: the rig sends the turn in the first millisecond at which the ground-truth route
    distance has reached the fitting (2.0 m in turn-bend90), not at a time."""
    report = run_report(tmp_path, "turn-bend90", "--csv", str(tmp_path / "log"))
    turn = report["control"]["commands"][1]
    assert turn["phase"] == "turn" and turn["at_s"] is None and turn["at_route_m"] == 2.0
    sent_s = turn["sent_at_s"]
    assert sent_s is not None
    with open(tmp_path / "log" / "trajectory.csv", newline="") as f:
        rows = [(float(r["time_s"]), float(r["route_distance_m"])) for r in csv.DictReader(f)]
    before = [m for t, m in rows if t < sent_s - 1e-9]
    after = [m for t, m in rows if t >= sent_s - 1e-9]
    assert before[-1] < 2.0 <= after[0] + 1e-9, (before[-1], after[0])


def _turns_at_the_bend(tmp_path: Path, count: int) -> Path:
    """turn-bend90 with `count` turn commands all placed at the bend (route distance 2.0 m)."""
    text = (SCENARIOS / "turn-bend90.yaml").read_text()
    turn = next(line for line in text.splitlines() if "atRouteM" in line)
    follow = text.splitlines()[text.splitlines().index(turn) + 1]
    extra = "\n".join([turn, follow] * (count - 1))
    scenario = tmp_path / f"turns-{count}.yaml"
    scenario.write_text(text.replace(f"{turn}\n{follow}", f"{turn}\n{follow}\n{extra}"))
    return scenario


def test_commands_due_in_one_control_step_all_reach_the_firmware_in_order(tmp_path):
    """Two turn commands fall due in the same millisecond: the firmware's link queues them and
    the controller takes both (the second restarts the turn), none is replaced unseen."""
    report = run_report(tmp_path, str(_turns_at_the_bend(tmp_path, 2)))
    assert report["result"] == "pass", report["failures"]
    link = report["link"]
    assert link["control_commands_sent"] == 3 and link["control_commands_to_firmware"] == 3
    assert link["control_commands_dropped"] == 0
    sent = [c["sent_at_s"] for c in report["control"]["commands"]]
    assert sent[1] == sent[2] is not None
    turns = report["control"]["turns"]
    assert len(turns) == 1 and turns[0]["outcome"] == "succeeded", turns


def test_commands_beyond_the_links_queue_fail_the_run_by_name(tmp_path):
    """Five at once: the link holds four, the fifth is dropped, counted and fails the run."""
    scenario = _turns_at_the_bend(tmp_path, 5)
    report_path = tmp_path / "report.json"
    proc = run_sil(str(scenario), "--json", str(report_path), "--console", "/dev/null")
    assert proc.returncode == 1
    assert "1 motion commands dropped by the firmware's link" in proc.stderr, proc.stderr
    report = json.loads(report_path.read_text())
    assert report["link"]["control_commands_dropped"] == 1
