"""Command-line numbers and files the runners refuse (exit 2 with a message), and reports that
stay valid JSON whatever the input: pipenav-sil, pipenav-simavr and the native firmware."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest

from conftest import BUILD, ROOT

SIL = BUILD / "host" / "hil" / "sil" / "pipenav-sil"
STRAIGHT = ROOT / "hil" / "scenarios" / "straight.yaml"
BAD_NUMBERS = ["inf", "-inf", "nan", "1e30", "1e999", "4294967.5", "0.0001", "0", "-1", "",
               "2x", " 3", "0x10"]


def run(*args: str, timeout: float = 60) -> subprocess.CompletedProcess[bytes]:
    return subprocess.run([str(a) for a in args], capture_output=True, timeout=timeout, cwd=ROOT)


@pytest.fixture(scope="module")
def sil() -> Path:
    if not SIL.exists():
        pytest.fail(f"{SIL} is missing: run scripts/build host", pytrace=False)
    return SIL


@pytest.mark.parametrize("value", BAD_NUMBERS)
def test_sil_refuses_seconds_that_are_not_a_finite_duration(sil, value):
    proc = run(sil, STRAIGHT, "--seconds", value)
    assert proc.returncode == 2, (value, proc.stderr)
    assert b"--seconds needs a number of seconds in [0.001, 86400]" in proc.stderr


@pytest.mark.parametrize("value", ["-1", "+1", "1.5", "", "9223372036854775808",
                                   "18446744073709551616", "1e3", " 1"])
def test_sil_refuses_seeds_outside_the_scenario_range(sil, value):
    proc = run(sil, STRAIGHT, "--seed", value)
    assert proc.returncode == 2, (value, proc.stderr)
    assert b"--seed needs a whole number 0..9223372036854775807" in proc.stderr


def test_sil_refuses_a_directory_as_scenario_or_params(sil, tmp_path):
    proc = run(sil, ROOT / "hil" / "scenarios")
    assert proc.returncode == 2
    assert b"(file): is a directory" in proc.stderr, proc.stderr
    scenario = tmp_path / "dir-params.yaml"
    scenario.write_text(STRAIGHT.read_text() + f"params: {tmp_path}\n")
    proc = run(sil, scenario)
    assert proc.returncode == 2
    assert b"(file): is a directory" in proc.stderr, proc.stderr


def test_sil_refuses_a_misspelt_section_with_file_line_column(sil, tmp_path):
    scenario = tmp_path / "typo.yaml"
    scenario.write_text(STRAIGHT.read_text().replace("route:", "rout:"))
    proc = run(sil, scenario)
    assert proc.returncode == 2
    line = [n for n, text in enumerate(scenario.read_text().splitlines(), 1)
            if text.startswith("rout:")][0]
    # "route" is required, so the misspelling is named where "route" was looked for.
    assert f"{scenario}:{line}:1: rout: unknown field; did you mean 'route'?".encode() in proc.stderr, proc.stderr


def test_sil_run_in_which_the_firmware_never_ticked_fails(sil, tmp_path):
    report = tmp_path / "short.json"
    proc = run(sil, STRAIGHT, "--seconds", "0.001", "--json", report,
               "--console", tmp_path / "console.log")
    assert proc.returncode == 1, proc.stderr
    result = json.loads(report.read_text())
    assert result["firmware"]["ticks"] == 0
    assert result["result"] == "fail"
    assert "the firmware never ticked" in result["failures"]


def test_sil_report_is_valid_json_whatever_the_file_name(sil, tmp_path):
    # A file name is bytes on Linux: invalid UTF-8, quotes, backslashes, control characters.
    odd = tmp_path / Path(b"od\xff\"d\\\x01.yaml".decode("utf-8", "surrogateescape"))
    odd.write_text(STRAIGHT.read_text())
    report = tmp_path / "odd.json"
    proc = run(sil, odd, "--seconds", "0.2", "--json", report, "--console", tmp_path / "c.log")
    assert proc.returncode in (0, 1), proc.stderr
    result = json.loads(report.read_bytes().decode("utf-8"))  # strict UTF-8 and JSON
    assert result["scenario_file"].endswith("od\ufffd\"d\\\x01.yaml")


@pytest.mark.parametrize("value", ["inf", "nan", "1e30", "-1", "0", "1e999", "x", "86401"])
def test_simavr_refuses_seconds_that_are_not_a_finite_duration(simavr_runner, robot_elf, value):
    proc = run(simavr_runner, robot_elf, "--seconds", value, timeout=20)
    assert proc.returncode == 2, (value, proc.stderr)
    assert b"--seconds needs a number of seconds in [1e-6, 86400]" in proc.stderr


@pytest.mark.parametrize("args", [
    ["--uart-in-at", "nan"], ["--uart-in-at", "inf"], ["--profile-from", "nan"],
    ["--profile-from", "1e30"], ["--encoders", "nan"], ["--encoders", "inf"],
    ["--adc", "1="], ["--adc", "=5"], ["--adc", "1=5000.5"], ["--adc", "99999999999999999999=1"],
    ["--adc", "1= 7"],
])
def test_simavr_refuses_other_bad_numbers(simavr_runner, robot_elf, args):
    proc = run(simavr_runner, robot_elf, *args, timeout=20)
    assert proc.returncode == 2, (args, proc.stderr)
    assert b"usage:" in proc.stderr


def test_simavr_refuses_a_directory_as_image(simavr_runner):
    proc = run(simavr_runner, ROOT / "hil", timeout=20)
    assert proc.returncode == 2, proc.stderr
    assert b"cannot read" in proc.stderr


@pytest.mark.parametrize("value", ["nan", "inf", "-inf", "1e30", "1e999", "86401", "0.0001", "-0.5"])
def test_native_refuses_seconds_that_would_never_end(native_bin, value):
    proc = run(native_bin("robot"), "--seconds", value, timeout=20)
    assert proc.returncode == 2, (value, proc.stderr)
    assert b"--seconds needs 0 (no limit) or a number of seconds in [0.001, 86400]" in proc.stderr
