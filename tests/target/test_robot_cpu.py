"""The robot image in simavr with the 200 Hz motion controller running: the MPU-6050 model on
TWI, encoder edges at 0.2 m/s and `motion track 0.2` on the console. Asserts what the bench
relies on (IMU up, phase 1, bridges armed, no deadline misses or budget overruns in steady
state: after the first second of motion) and that the CPU figures are present and consistent;
the figures themselves are scripts/bench's `robot_cpu_200hz` line, not bounds here."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

from conftest import SimavrRun

TASKS = ("radio", "imu", "control", "sensors", "heartbeat", "console", "navigation")
# 0.2 m/s on a 0.03 m wheel with 1216 counts per revolution: 0.2 / 0.03 / (2 pi) * 1216.
EDGES_PER_S = 1290
PCT = r"(\d+\.\d)"
CONTROL_TASK = "robot::App::controlTask(void*)"
CYCLES_PER_US = 16


def _pct_fields(line: str) -> dict[str, float]:
    return {k: float(v) for k, v in re.findall(rf"(\w+_pct)={PCT}", line)}


@pytest.fixture(scope="module")
def tracking_run(robot_elf: Path, simavr_runner: Path) -> SimavrRun:
    """One 5.9-s run: the gyro's start-up calibration with the wheels still (the first move
    waits for it: docs/control.md, "Gyro bias"), so the encoder edges start at 2 s as the
    wheels do; reports at about 1..5 s, the last three in motion; the model's profile from
    4.2 s."""
    args = [
        str(simavr_runner), str(robot_elf), "--seconds", "5.9", "--mpu6050",
        "--encoders", str(EDGES_PER_S), "--encoders-from", "2.0",
        "--uart-in", "motion track 0.2\r\n", "--profile-from", "4.2", "--time", CONTROL_TASK,
    ]
    proc = subprocess.run(args, capture_output=True, timeout=120)
    stderr = proc.stderr.decode(errors="replace")
    end = re.search(r"simavr cycles=(\d+) state=(\w+)", stderr)
    assert end, stderr
    return SimavrRun(uart=proc.stdout.decode(errors="replace"), reads={}, cycles=int(end[1]),
                     state=end[2], returncode=proc.returncode, stderr=stderr)


def test_imu_answers_and_the_controller_tracks_with_bridges_armed(tracking_run):
    run = tracking_run
    assert run.returncode == 0 and run.state == "limit", run.stderr
    lines = run.lines()
    assert re.search(r" imu=ok$", lines[0]), lines[0]
    assert "ok motion phase=1 speed_mps=0.200" in lines, run.uart
    devices = [line for line in lines if line.startswith("devices ")]
    assert len(devices) == 5, run.uart
    for line in devices[-3:]:
        assert " imu=ok " in line, line
        assert " motors=armed phase=1 fault=0 " in line, line
        assert " encoder_invalid=0,0,0 " in line, line
    samples = re.search(r"^mpu6050 samples=(\d+) transactions=(\d+)$", run.stderr, re.M)
    assert samples and int(samples[1]) > 3 * 190, "the model sampled at 200 Hz"


def test_no_deadline_misses_and_no_budget_overruns_in_steady_state(tracking_run):
    run = tracking_run
    assert run.last_fields("kernel ")["wdt_withheld"] == 0
    for task in TASKS:
        reports = [line for line in run.lines() if line.startswith(f"task {task} ")]
        assert len(reports) == 5, task
        # The third report is the first one after a second of motion.
        first = {k: int(v) for k, v in re.findall(r"(\w+)=(\d+)(?!\.)", reports[2])}
        last = run.last_fields(f"task {task} ")
        assert last["deadline_misses"] == 0, reports[-1]
        assert last["budget_overruns"] == first["budget_overruns"], (
            f"{task} overran its budget after the first second: {reports}")
        # Before that one run may be over: the control step that enters phase 1, the console
        # run that takes the command (docs/control.md, "CPU use at 200 Hz").
        assert first["budget_overruns"] <= 1, reports[2]


def test_cpu_lines_are_present_and_consistent(tracking_run):
    run = tracking_run
    lines = run.lines()
    cpu_lines = [line for line in lines if line.startswith("cpu ")]
    assert len(cpu_lines) == 5, run.uart
    for number, cpu_line in enumerate(cpu_lines):
        cpu = _pct_fields(cpu_line)
        assert set(cpu) == {"busy_pct", "idle_pct", "tasks_pct", "dispatch_pct", "other_pct"}
        assert cpu["busy_pct"] + cpu["idle_pct"] == pytest.approx(100.0, abs=0.01)
        assert cpu["tasks_pct"] + cpu["dispatch_pct"] <= cpu["busy_pct"] <= 100.0
        # This report's task lines are the ones just before its cpu line.
        end = lines.index(cpu_line)
        task_lines = lines[end - len(TASKS):end]
        assert [line.split()[1] for line in task_lines] == list(TASKS)
        shares = {line.split()[1]: _pct_fields(line)["cpu_pct"] for line in task_lines}
        assert sum(shares.values()) <= cpu["tasks_pct"] + 0.001, (shares, cpu_line)
        dispatch = [line for line in lines[:end] if line.startswith("dispatch ")][-1]
        assert _pct_fields(dispatch)["cpu_pct"] == cpu["dispatch_pct"]
        if number > 0:  # whole 1-s periods after the first report
            assert re.search(r" period_ms=(999|1000|1001) ", cpu_line), cpu_line
        if number > 2:  # in motion
            assert shares["control"] > shares["imu"] > 0.0, shares

    # The model's own count: the firmware's busy share leaves out the ISRs that wake it from
    # sleep (counted as idle), so it is at most the model's, and the model's is below 100 %.
    profile = re.search(rf"^profile .* busy_pct=(\d+\.\d+) isr_pct=(\d+\.\d+) ", run.stderr,
                        re.M)
    assert profile, run.stderr
    model_busy, model_isr = float(profile[1]), float(profile[2])
    firmware_busy = _pct_fields(cpu_lines[-1])["busy_pct"]
    assert firmware_busy <= model_busy + 1.0, (firmware_busy, model_busy)
    assert model_isr > 0.0 and model_busy < 95.0, profile[0]
    encoder_isrs = re.findall(r"^profile_isr vector=\d+ name=(INT[345]|PCINT2) ", run.stderr,
                              re.M)
    assert sorted(encoder_isrs) == ["INT3", "INT4", "INT5", "PCINT2"], run.stderr


def test_the_runners_function_timer_agrees_with_the_firmwares_own_task_timing(tracking_run):
    """scripts/analyze takes every task's WCET and median from the runner's --time. Both it and
    the kernel count a run from entry to return with the interrupts that land in it, so they
    must agree. (The runner used to end a run whenever the SP rose above the entry's; an
    epilogue writes SPH before SPL, so every callee whose frame crossed a 256-byte page ended
    its callers' runs early: it timed this task at a median of 387 us and a worst of 505 us
    where the kernel measured 983 and 1,237.)"""
    run = tracking_run
    timed = re.search(r"^time function=(.+) count=(\d+) min_cyc=(\d+) median_cyc=(\d+) "
                      r"max_cyc=(\d+) total_cyc=(\d+)$", run.stderr, re.M)
    assert timed and timed[1] == CONTROL_TASK, run.stderr
    runs, median, worst = int(timed[2]), int(timed[4]), int(timed[5])
    control = run.last_fields("task control ")
    assert runs >= control["runs"], (runs, control)
    # The kernel's worst includes its two cycle-counter reads; the runner's run may also
    # have a later worst than the last report saw.
    firmware_worst = control["max_us"] * CYCLES_PER_US
    assert firmware_worst - 200 <= worst <= 1.1 * firmware_worst, (worst, control)
    # In motion the median run times the 200 runs a second is the firmware's CPU share.
    share_pct = _pct_fields([line for line in run.lines() if line.startswith("task control ")][-1])
    assert median * 200 / 16e6 * 100 == pytest.approx(share_pct["cpu_pct"], rel=0.15), (
        median, share_pct)
