"""Interrupt-storm protection on the AVR (issue 10): encoder edges far beyond what the motors can
make are masked at their source, counted as storms, the bridges disarmed through the control
task's Idle fallback, and the sources retried every 0.5 s, while the kernel keeps its 1 kHz tick.
Edges at the top commanded speed never trip it. docs/kernel.md, "Interrupt storms"."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import re


def _storms(line: str) -> int:
    m = re.search(r" encoder_storms=(\d+) ", line)
    assert m, line
    return int(m[1])


def test_a_50k_edge_storm_is_masked_and_the_tick_keeps_its_rate(run_simavr, robot_elf):
    quiet = run_simavr(robot_elf, 3.0, reads=("kernel::SchedulerCore::ticks_",),
                       extra=("--mpu6050",))
    storm = run_simavr(robot_elf, 3.0, reads=("kernel::SchedulerCore::ticks_",),
                       extra=("--mpu6050", "--encoders", "50000",
                              "--uart-in", "motion track 0.5\r\n"))
    assert storm.returncode == 0 and storm.state == "limit", storm.stderr
    lines = storm.lines()
    assert len([l for l in lines if l.startswith("pipenav robot ")]) == 1, "no reset, one boot"
    # Before the guard the storm stretched the boot's busy waits so far that the tick never
    # started (0 ticks in 10 s); now it counts as many ticks as a quiet run.
    assert abs(storm.reads["kernel::SchedulerCore::ticks_"] -
               quiet.reads["kernel::SchedulerCore::ticks_"]) <= 3, (storm.reads, quiet.reads)
    devices = [l for l in lines if l.startswith("devices ")]
    assert len(devices) >= 2, storm.uart
    for line in devices:
        assert " motors=disarmed phase=0 " in line, line
    # All four sources (INT3, INT4, INT5, PCINT2) trip at once and again at every retry.
    assert 4 <= _storms(devices[0]) < _storms(devices[-1]), devices
    assert any(l.startswith("ok motion phase=1 ") for l in lines), "taken, then dropped"
    assert storm.last_fields("kernel ")["ticks"] >= 2000


def test_edges_at_the_top_commanded_speed_never_trip_the_guard(run_simavr, robot_elf):
    # 1.5 m/s, the console's limit: 1.5 / 0.03 m / 2 pi * 1216 = 9677 edges per wheel per second.
    # The edges start at 2 s, when the wheels do: the first move waits for the gyro's start-up
    # calibration with the wheels still (docs/control.md, "Gyro bias").
    run = run_simavr(robot_elf, 4.5, extra=("--mpu6050", "--encoders", "9700",
                                            "--encoders-from", "2.0",
                                            "--uart-in", "motion track 1.5\r\n"))
    assert run.returncode == 0 and run.state == "limit", run.stderr
    devices = [l for l in run.lines() if l.startswith("devices ")]
    assert len(devices) >= 3, run.uart
    for line in devices:
        assert _storms(line) == 0, line
    for line in devices[-2:]:
        assert " motors=armed phase=1 " in line, line
