"""The native firmware over SocketCAN (native-socketcan target), run through scripts/with-vcan:
directly where vcan0 exists, else in the qemu VM (docs/hil-rig.md)."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

from conftest import ROOT

WITH_VCAN = ROOT / "scripts" / "with-vcan"


def test_native_socketcan_runs_through_with_vcan() -> None:
    if Path("/sys/class/net/vcan0").exists():
        pytest.skip("vcan0 exists here: test_hil_rig.py runs the SocketCAN test directly")
    if shutil.which("qemu-system-x86_64") is None:
        pytest.skip("qemu-system-x86 is not installed (scripts/setup installs it)")
    done = subprocess.run(
        [str(WITH_VCAN), "/usr/bin/python3", "-m", "pytest", "-q", "-p", "no:cacheprovider",
         "tests/target/test_hil_rig.py", "-k", "socketcan"],
        cwd=ROOT, capture_output=True, text=True, timeout=300)
    output = done.stdout + done.stderr
    assert done.returncode == 0, output
    assert re.search(r"\b1 passed\b", output), output
    assert "skipped" not in output, output  # it ran on a real vcan0, not skipped in the VM
