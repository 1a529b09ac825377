"""The firmware built for Linux (native board): same banner and status lines, virtual time."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import subprocess


def test_native_robot_runs_for_the_requested_simulated_time(native_bin):
    # Boot waits for the IMU's verdict (its 100 ms reset), then ticks start: 3.2 s of simulated
    # time hold three one-second reports.
    proc = subprocess.run(
        [str(native_bin("robot")), "--seconds", "3.2"], capture_output=True, text=True, timeout=30
    )
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    # The native board's radio and IMU are the register-level fakes: the real drivers find them.
    assert lines[0].startswith("pipenav robot board=native fw=")
    assert lines[0].endswith(" radio=ok imu=ok"), lines[0]
    kernel = [line for line in lines if line.startswith("kernel ")]
    # The report starts at console run 200 (tick 996) with its CPU snapshot; the kernel line
    # follows in the next run, 5 ticks later.
    assert [line.split()[1] for line in kernel] == ["ticks=1002", "ticks=2002", "ticks=3002"]
    assert all("stack=unmeasured" in line for line in kernel)


def test_native_relay_brings_up_both_radios(native_bin):
    proc = subprocess.run(
        [str(native_bin("relay")), "--seconds", "1.2"], capture_output=True, text=True, timeout=30
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.splitlines()[0].endswith(" aat=ok det=ok")
    assert "devices aat=ok det=ok aat_rx=0 det_rx=0" in proc.stdout


def test_native_rejects_bad_arguments_with_usage(native_bin):
    for args in (["--seconds"], ["--seconds", "abc"], ["--seconds", "-1"], ["--frobnicate"]):
        proc = subprocess.run([str(native_bin("relay")), *args], capture_output=True, text=True)
        assert proc.returncode == 2, args
        assert "usage:" in proc.stderr
