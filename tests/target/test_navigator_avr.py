# tests/target/test_navigator_avr.py — the navigator on the AVR build in simavr: a pass beneath
# a relay node (16-bit int, 32-bit double, float on the ATmega2560) ends at its stop point, the
# mission map's EEPROM image round-trips, and the bench behind scripts/bench's
# navigator_step_cycles line times what it says.
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

from conftest import BUILD, _require

SETTLE = 5  # robot::NavState::Settle


def test_a_pass_beneath_a_node_ends_at_its_stop_point_on_the_avr(run_simavr):
    """The image drives Navigator::step through the approach, the pass beneath a tee run's node
    and the way back, and stops when the navigator holds still at the stop point."""
    elf = _require(BUILD / "robot" / "pipenav-navigator-bench.elf")
    names = ("pnNavStepCount", "pnNavFinalState", "pnNavStepWorstCycles", "pnNavStepMedianCycles",
             "pnMapLoadCycles")
    run = run_simavr(elf, 3.0, reads=names)
    r = run.reads
    assert r["pnNavFinalState"] & 0x80 == 0, "the default map's image did not load back"
    assert r["pnNavFinalState"] == SETTLE, r
    # 3 m at 0.5 m/s, then the pass at 3 cm/s and back: about 2700 steps of 50 ms, not 6000.
    assert 1000 < r["pnNavStepCount"] < 6000
    assert 0 < r["pnNavStepMedianCycles"] <= r["pnNavStepWorstCycles"] + 512
    assert r["pnMapLoadCycles"] > 0
