"""World faults (a scenario's `faults:` list) reach the firmware through its device fakes and
real drivers in pipenav-sil: the battery ADC, the CC1200 RX FIFO."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import pytest

from conftest import BUILD, ROOT

SIL = BUILD / "host" / "hil" / "sil" / "pipenav-sil"
BENCH = ROOT / "hil" / "scenarios" / "single-junction.yaml"  # dry pipe, relay heard all along


def run_with_faults(tmp_path: Path, faults: str) -> tuple[dict, str]:
    if not SIL.exists():
        pytest.fail(f"{SIL} is missing: run scripts/build host", pytrace=False)
    scenario = tmp_path / "faulty.yaml"
    scenario.write_text(BENCH.read_text() + faults)
    report = tmp_path / "report.json"
    console = tmp_path / "console.log"
    proc = subprocess.run(
        [str(SIL), str(scenario), "--seconds", "5", "--json", str(report), "--console", str(console)],
        capture_output=True, text=True, timeout=60, cwd=ROOT,
    )
    assert proc.returncode in (0, 1), proc.stderr
    return json.loads(report.read_text()), console.read_text()


def last_devices(console: str) -> str:
    return [line for line in console.splitlines() if line.startswith("devices ")][-1]


def test_radio_loss_halves_the_packets_reaching_the_rx_fifo(tmp_path):
    clean, _ = run_with_faults(tmp_path, "")
    lossy, _ = run_with_faults(tmp_path, "faults:\n  - {kind: radioLoss, atS: 0, lossRate: 0.5}\n")
    assert clean["link"]["radio_packets_into_rx_fifo"] == 50
    assert 15 <= lossy["link"]["radio_packets_into_rx_fifo"] <= 35


def test_corrupt_packets_fail_the_firmware_crc_check(tmp_path):
    _, clean = run_with_faults(tmp_path, "")
    report, corrupt = run_with_faults(
        tmp_path, "faults:\n  - {kind: radioCorruption, atS: 0, bitErrorRate: 0.01}\n")
    # Every packet still reaches the FIFO; those with bit errors carry CRC_OK = 0 and the
    # firmware does not count them as received.
    assert report["link"]["radio_packets_into_rx_fifo"] == 50
    good = int(re.search(r"radio_rx=(\d+)", last_devices(clean)).group(1))
    kept = int(re.search(r"radio_rx=(\d+)", last_devices(corrupt)).group(1))
    assert kept < good - 3, (kept, good)


def test_battery_sag_shows_in_the_firmware_battery_reading(tmp_path):
    _, clean = run_with_faults(tmp_path, "")
    _, sagging = run_with_faults(tmp_path, "faults:\n  - {kind: batterySag, atS: 1, sagV: 2}\n")
    before = float(re.search(r"battery_v=([\d.]+)", last_devices(clean)).group(1))
    after = float(re.search(r"battery_v=([\d.]+)", last_devices(sagging)).group(1))
    assert after == pytest.approx(before - 2.0, abs=0.1)
