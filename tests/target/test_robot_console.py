"""Console commands on the robot image in simavr: replies computed on the AVR (its 16-bit int and
32-bit float), malformed and overlong lines rejected with an error, input lost at boot reported
rather than run."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import re

ERROR_LOST = "error: console input lost (receive overflow), dropped up to the next line end"


def _replies(run) -> list[str]:
    return [line for line in run.lines() if re.match(r"(ok|error)[: ]", line)]


def test_commands_get_one_reply_each_and_bad_ones_an_error(run_simavr, robot_elf):
    lines = "motion fly\r\nmotion track 9\r\nmotion turn 90 -45 229 0.75\r\nmotion\r\n"
    run = run_simavr(robot_elf, 0.6, extra=("--uart-in-at", "0.3", "--uart-in", lines))
    assert _replies(run) == [
        "error: unknown motion command 'fly' (track|hold|idle|turn)",
        "error: speed 9 is outside -1.5..1.5",
        "ok motion phase=3 angle_deg=90.0 azimuth_deg=-45.0 diameter_mm=229 radius_d=0.750",
        "ok motion phase=3 angle_deg=90.0 azimuth_deg=-45.0 diameter_mm=229 radius_d=0.750",
    ], run.uart


def test_overlong_and_garbled_lines_are_rejected_whole(run_simavr, robot_elf):
    lines = "motion track " + "1" * 40 + "\r\nmotion \x07idle\r\nmotion track -0.25\r\n"
    run = run_simavr(robot_elf, 0.6, extra=("--uart-in-at", "0.3", "--uart-in", lines))
    assert _replies(run) == [
        "error: line longer than 48 characters, ignored",
        "error: line with a control or non-ASCII byte, ignored",
        "ok motion phase=1 speed_mps=-0.250",
    ], run.uart


def test_input_beyond_the_receive_ring_at_boot_is_reported_not_run(run_simavr, robot_elf):
    """Before the scheduler runs (the boot's device bring-up) only the 64-byte ring holds input:
    what does not fit is lost, and no command near the gap may run."""
    lines = "motion track 0.2\r\n" * 6
    run = run_simavr(robot_elf, 1.4, extra=("--uart-in", lines))
    assert _replies(run) == [ERROR_LOST], run.uart
    devices = [line for line in run.lines() if line.startswith("devices ")][-1]
    assert " motors=disarmed phase=0 " in devices, devices
