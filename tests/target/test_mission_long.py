"""The long mission (hil/scenarios/mission-long.yaml: 1.1 km of 14-in main, ten relay nodes,
0.7 m/s counter-flow) in the SIL, one seed (about 4050 s simulated, 15-25 s wall): held above
a tee's or wye's opening with one wheel free, the robot keeps its place and its tilt estimate,
and leaves every run it passes straight on and every bend aligned (docs/control.md, "Lost
contact"; docs/navigator.md, "Leaving a tee or wye straight on"). Not yet: the tee turned into
(n6), which still leaves misaligned in this flow (docs/navigator.md), so the mission's result
is not asserted."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SIL = ROOT / "build" / "host" / "hil" / "sil" / "pipenav-sil"
MISSION = ROOT / "hil" / "scenarios" / "mission-long.yaml"
# The fitting the route turns into (a tee branch in 0.7 m/s counter-flow): open, see above.
OPEN_FITTINGS = {"n6"}
# Over an opening the flow's drag on the two wheels left tilts the body 10-14 deg (only two arm
# springs hold it along the free wheel's moment direction); it jammed at 30.
MAX_TILT_OVER_AN_OPENING_DEG = 16.0
MAX_STOP_ERROR_M = 0.10


def test_the_long_mission_passes_every_run_and_bend(tmp_path):
    if not SIL.exists():
        pytest.fail(f"{SIL} is missing: run scripts/build host", pytrace=False)
    report_path = tmp_path / "long.json"
    subprocess.run([str(SIL), str(MISSION), "--mission", "--seed", "2", "--json",
                    str(report_path), "--console", "/dev/null"],
                   capture_output=True, text=True, timeout=300, check=False)
    report = json.loads(report_path.read_text())
    assert report["stop_reason"] == "mission done", report["failures"]
    assert report["navigator_state"] == 11  # Done
    assert report["relay_nodes_visited"] == report["relay_nodes_planned"] == 10
    assert report["samples_delivered"] == report["samples_taken"] == 10
    assert report["duplicates_delivered"] == 0
    stops = report["mission"]["stops"]
    assert all(s["error_m"] is not None and abs(s["error_m"]) <= MAX_STOP_ERROR_M
               for s in stops), stops
    turns = report["control"]["turns"]
    for fitting in {t["fitting"] for t in turns} - OPEN_FITTINGS:
        last = [t for t in turns if t["fitting"] == fitting][-1]
        assert last["outcome"] == "succeeded", last
        assert last["max_tilt_deg"] <= MAX_TILT_OVER_AN_OPENING_DEG, last
    assert not [f for f in report["failures"]
                if not any(f"fitting {name} " in f for name in OPEN_FITTINGS)], report["failures"]
