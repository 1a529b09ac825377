"""Radio duplication and delay in the SIL mission (hil/scenarios/mission-faults-duplication.yaml,
mission-faults-delay.yaml): the world delivers packets twice or late (and so out of order) to the
robot and to the relay nodes' AAT and DET, through their CC1200 fakes' RX FIFOs. The session must
deliver each measurement exactly once (docs/radio-session.md, "Exactly once"): every sample
taken delivered, none uplinked twice, none lost without a report; a command received twice is
carried out once."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import pytest

from conftest import assert_mission_fault_refused, run_fault_mission

SEEDS = [3, 4, 5]  # the clean mission passes on them (test_mission_faults.py)
NAV_DONE = 11


def check_exactly_once(r: dict, name: str) -> None:
    assert r["result"] == "pass", r["failures"]
    assert r["mission_outcome"] == "completed" and r["navigator_state"] == NAV_DONE
    assert r["relay_nodes_visited"] == r["relay_nodes_planned"] == 4
    # Exactly once: all four samples delivered, none uplinked a second time, none held or lost.
    assert r["samples_taken"] == 4 and r["samples_delivered"] == 4
    assert r["duplicates_delivered"] == 0
    assert r["samples_lost_unreported"] == 0 and r["samples_held"] == 0
    assert r["uplink_lines_malformed"] == 0
    # A command that came twice is recognised and carried out once, never refused as a replay
    # of a genuine node and never turned twice.
    verdicts = r["command_verdicts"]
    assert verdicts["replayed"] == 0 and verdicts["forged"] == 0 and verdicts["altered"] == 0
    assert r["commands_refused"] == 0
    assert r["turns_completed"] == 4
    faults = r["faults"]
    if name == "duplication":
        assert faults["packets_duplicated"] > 500, "the duplication acted"
        assert faults["packets_delayed"] == 0
    else:
        assert faults["packets_delayed"] > 1000, "the delay acted"
        assert faults["packets_duplicated"] == 0
        # Late acks make the robot send data again: the relay nodes see it twice and uplink it
        # once (`dup`), which is what exactly-once rests on.
        assert r["robot_session"]["retransmissions"] >= 1


@pytest.mark.parametrize("seed", SEEDS)
def test_each_measurement_is_delivered_exactly_once_through_delays(tmp_path, seed):
    code, r = run_fault_mission(tmp_path, "delay", seed)
    assert code == 0
    check_exactly_once(r, "delay")
    # The robot did get commands twice (a node's answer to a Done that came again late) and
    # ignored the second: measured 5-8 per run.
    assert r["command_verdicts"]["duplicates"] >= 1, r["command_verdicts"]


def test_each_measurement_is_delivered_exactly_once_through_duplicates(tmp_path):
    # One test over the seeds: a mission has only three or four commands, so at a duplication
    # rate of 0.3 a run may see none of them twice (seed 4 after the navigator's changes of
    # the same session); over the seeds some must come twice, and be carried out once.
    seen_twice = 0
    for seed in SEEDS:
        code, r = run_fault_mission(tmp_path, "duplication", seed)
        assert code == 0, (seed, r["failures"])
        check_exactly_once(r, "duplication")
        seen_twice += r["command_verdicts"]["duplicates"]
    assert seen_twice >= 1, "no command came twice on any seed: the test proves nothing"


def test_a_bad_duplication_or_delay_is_refused_with_its_file_and_line(tmp_path):
    for fault, message in [
            ("{kind: radioDuplication, atS: 0, duplicateRate: 2}",
             "faults[0].duplicateRate: value 2"),
            ("{kind: radioDuplication, atS: 0}", "faults[0].duplicateRate"),
            ("{kind: radioDelay, atS: 0}", "faults[0].delayS"),
            ("{kind: radioDelay, atS: 0, delayS: 0}", "faults[0].delayS: value 0"),
            ("{kind: radioDelay, atS: 0, delayS: 61}", "faults[0].delayS: value 61"),
            ("{kind: radioDelay, atS: 0, delayS: 1, delayRate: -0.1}", "faults[0].delayRate"),
            ("{kind: radioDelay, atS: 0, delayS: 1, rna: 9}",
             "faults[0].rna: no relay node has RNA 9"),
            ("{kind: radioDelay, atS: 0, delayS: 1, duplicateRate: 0.1}",
             "faults[0].duplicateRate: unknown field"),
    ]:
        assert_mission_fault_refused(tmp_path, fault, message)
