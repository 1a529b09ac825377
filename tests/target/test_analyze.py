"""scripts/analyze on every AVR image: the budgets in the board files hold, the report has the
keys issue 13 names, the static stack bound covers the measured one, and a broken budget, an
unresolved indirect call or bad input fail it. Also the build's <image>.stack.txt."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import BUILD, ROOT

ANALYZE = ROOT / "scripts" / "analyze"
PYTHON = "/usr/bin/python3"


def _analyze(*args: str, timeout: int = 300) -> subprocess.CompletedProcess:
    return subprocess.run([PYTHON, str(ANALYZE), *args, "--no-build"], capture_output=True,
                          text=True, timeout=timeout)


def _report(board: str, tmp_path: Path, *extra: str) -> tuple[subprocess.CompletedProcess, dict]:
    out = tmp_path / f"{board}.json"
    proc = _analyze(board, "--json", str(out), *extra)
    assert out.exists(), proc.stdout + proc.stderr
    return proc, json.loads(out.read_text())


@pytest.fixture(scope="module")
def robot_report(tmp_path_factory, robot_elf, simavr_runner):
    return _report("robot", tmp_path_factory.mktemp("analyze"))


@pytest.fixture(scope="module")
def relay_report(tmp_path_factory, relay_elf, simavr_runner):
    return _report("relay", tmp_path_factory.mktemp("analyze"))


def _check_contract(report: dict, tasks: list[str]) -> None:
    assert {"board", "verdict", "flash", "ram", "cpu", "tasks", "isrs",
            "unresolved_calls"} <= set(report)
    assert {"used_bytes", "budget_bytes"} <= set(report["flash"])
    assert {"data_bss_bytes", "stack_static_worst_bytes", "stack_measured_bytes",
            "budget_bytes"} <= set(report["ram"])
    assert {"utilization", "worst_tick_us", "tick_overruns_per_s"} <= set(report["cpu"])
    for task in report["tasks"]:
        assert {"name", "period_ticks", "wcet_cycles", "median_cycles",
                "stack_static_bytes"} <= set(task)
        assert 0 < task["median_cycles"] <= task["wcet_cycles"], task
        assert task["stack_static_bytes"] >= 3, task  # at least its return address
    assert [t["name"] for t in report["tasks"]] == tasks
    for isr in report["isrs"]:
        assert {"name", "cycles", "rate_hz", "stack_static_bytes"} <= set(isr)
        assert re.fullmatch(r"__vector_\d+", isr["name"]), isr
    # Every image has the tick and the cycle counter's overflow, both seen in the runs.
    by_name = {isr["name"]: isr for isr in report["isrs"]}
    assert by_name["__vector_21"]["rate_hz"] == pytest.approx(1000, rel=0.01)
    assert by_name["__vector_21"]["cycles"] > 0
    assert by_name["__vector_20"]["rate_hz"] == pytest.approx(16e6 / 65536, rel=0.01)


@pytest.mark.parametrize("board,tasks", [
    ("robot", ["radio", "imu", "control", "sensors", "heartbeat", "console", "navigation"]),
    ("relay", ["aat", "det", "heartbeat", "console"]),
])
def test_every_image_fits_its_board_budgets(board, tasks, request):
    proc, report = request.getfixturevalue(f"{board}_report")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert report["verdict"] == "pass" and report["failures"] == []
    _check_contract(report, tasks)
    ram = report["ram"]
    # The static bound is complete (no unresolved call, no recursion) and covers what the
    # painted stack showed in every run.
    assert report["unresolved_calls"] == [] and report["stack"]["recursion"] == []
    assert ram["stack_static_worst_bytes"] >= max(ram["stack_measured_bytes"],
                                                  ram["stack_sp_min_bytes"])
    assert ram["stack_measured_bytes"] > 100
    # Paint is only written below the deepest SP: a frame reserved and not written shows in the
    # SP (the relay's RelayNode::begin on a blank configuration: 143 B), never the other way.
    assert ram["stack_measured_bytes"] <= ram["stack_sp_min_bytes"] + 3
    assert ram["headroom_static_bytes"] == (ram["budget_bytes"] - ram["data_bss_bytes"]
                                            - ram["stack_static_worst_bytes"])
    assert "analyze board=" in proc.stdout and "verdict=pass" in proc.stdout


def test_robot_report_covers_the_control_run(robot_report):
    _, report = robot_report
    tasks = {t["name"]: t for t in report["tasks"]}
    # The control task runs at 200 Hz through the whole 0.5 m/s run; the deepest task is the
    # console, which checks a whole mission map typed in (`map ...`) before it replaces the one
    # in force.
    run = report["runs"][0]
    assert run["name"] == "track-0.5" and run["ticks"] > 3000
    assert tasks["console"]["stack_static_bytes"] == max(
        t["stack_static_bytes"] for t in report["tasks"])
    assert tasks["control"]["stack_static_bytes"] >= 300
    assert tasks["control"]["runs_observed"] >= 0.9 * 200 * run["seconds"]
    isrs = {i["name"]: i for i in report["isrs"]}
    for encoder_vector in ("__vector_4", "__vector_5", "__vector_6", "__vector_11"):
        assert isrs[encoder_vector]["rate_hz"] > 1000, isrs[encoder_vector]
    assert 0.0 < report["cpu"]["utilization"] < 1.0


def _short_board_file(tmp_path: Path, change) -> Path:
    board = json.loads((ROOT / "boards" / "robot_mega2560" / "board.json").read_text())
    board["runs"] = [{"name": "idle", "seconds": 2.2, "profile_from": 1.0, "args": []}]
    change(board)
    path = tmp_path / "board.json"
    path.write_text(json.dumps(board))
    return path


@pytest.mark.parametrize("change,message", [
    (lambda b: b["budgets"].update(stack_bytes=100), r"stack \d+ B > budget 100 B"),
    (lambda b: b["budgets"].update(cpu_utilization=0.01), r"CPU [\d.]+ % > budget 1.0 %"),
    (lambda b: b["budgets"].update(flash_bytes=1000), r"flash \d+ B > budget 1000 B"),
    (lambda b: b["budgets"].update(ram_headroom_bytes=8000), r"RAM headroom \d+ B < budget"),
    (lambda b: b["budgets"]["task_wcet_us"].update(console=5), r"task console: WCET \d+ us"),
    (lambda b: b["budgets"].update(dispatch_mean_cycles=10), r"dispatcher \d+ cycles/pass"),
    (lambda b: b["budgets"]["task_wcet_us"].pop("imu"), r"task imu: no WCET budget"),
])
def test_a_broken_budget_fails_the_analysis(tmp_path, robot_elf, simavr_runner, change, message):
    board_file = _short_board_file(tmp_path, change)
    proc, report = _report("robot", tmp_path, "--board-file", str(board_file))
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert report["verdict"] == "fail"
    assert any(re.search(message, f) for f in report["failures"]), report["failures"]
    assert re.search(r"^FAIL " + message, proc.stdout, re.M), proc.stdout


def test_an_unresolved_indirect_call_makes_the_stack_unbounded(tmp_path, robot_elf,
                                                               simavr_runner):
    def drop(board):
        del board["indirect_calls"]["common::ConsoleService::serviceInput"]
    proc, report = _report("robot", tmp_path, "--board-file",
                           str(_short_board_file(tmp_path, drop)))
    assert proc.returncode == 1
    assert report["ram"]["stack_static_worst_bytes"] is None
    assert any(c.startswith("common::ConsoleService::serviceInput")
               for c in report["unresolved_calls"]), report["unresolved_calls"]
    console = {t["name"]: t for t in report["tasks"]}["console"]
    assert console["stack_static_bytes"] is None
    assert "stack_static_worst_bytes=unbounded" in proc.stdout


@pytest.mark.parametrize("args,message", [
    (["nosuchboard"], "no board file"),
    (["robot", "--board-file", "/nonexistent.json"], "no board file"),
    (["robot", "--image", "/nonexistent.elf"], "/nonexistent.elf or its .map is missing"),
])
def test_bad_input_is_refused_with_a_clear_error(args, message):
    proc = _analyze(*args)
    assert proc.returncode == 2 and message in proc.stderr, proc.stderr


@pytest.mark.parametrize("text,message", [
    ("{\"board\":", "Expecting value"),
    ("[]", "not a JSON object"),
    ("{}", "missing key 'board'"),
])
def test_a_malformed_board_file_is_refused(tmp_path, text, message):
    path = tmp_path / "board.json"
    path.write_text(text)
    proc = _analyze("robot", "--board-file", str(path))
    assert proc.returncode == 2 and message in proc.stderr, proc.stderr


@pytest.mark.parametrize("change,message", [
    (lambda b: b.update(runs=[]), "runs: needs at least one run"),
    (lambda b: b["runs"][0].update(seconds=0.5), "runs[0].seconds: needs 1.5..60"),
    (lambda b: b["runs"][0].update(args="--mpu6050"), "runs[0]: needs a name"),
    (lambda b: b["budgets"].update(cpu_utilization="low"), "budgets.cpu_utilization"),
    (lambda b: b["budgets"]["task_wcet_us"].update(imu=-1), "budgets.task_wcet_us"),
    (lambda b: b.update(f_cpu_hz=0), "f_cpu_hz: needs a positive integer"),
])
def test_bad_board_facts_are_refused(tmp_path, change, message):
    proc = _analyze("robot", "--board-file", str(_short_board_file(tmp_path, change)))
    assert proc.returncode == 2 and message in proc.stderr, proc.stderr


def test_stack_txt_of_a_missing_image_is_refused(tmp_path):
    proc = subprocess.run([PYTHON, str(ANALYZE), "--stack-txt", str(tmp_path / "out.txt"),
                           str(tmp_path / "none.elf")], capture_output=True, text=True)
    assert proc.returncode == 2 and "is missing" in proc.stderr, proc.stderr


def test_a_misspelt_annotation_target_is_refused(tmp_path, robot_elf, simavr_runner):
    def misspell(board):
        board["indirect_calls"]["common::Console::pump"] = ["board::consoleWrit"]
    board_file = _short_board_file(tmp_path, misspell)
    proc = _analyze("robot", "--board-file", str(board_file))
    assert proc.returncode == 2 and "no function 'board::consoleWrit'" in proc.stderr


def test_stack_txt_lists_only_the_images_own_functions(robot_elf):
    table = (BUILD / "robot" / "pipenav-robot.stack.txt").read_text().splitlines()
    rows = [line.split("\t") for line in table[1:]]
    names = [r[2] for r in rows]
    # The control bench's and the other test images' functions are not the robot's.
    assert not any("Bench" in n or "bench" in n or "Trace" in n for n in names), names[:5]
    # The control task's frame from its own .su line, digits intact (109 B was printed as 19).
    su = next((BUILD / "robot" / "apps").rglob("app.cpp.su")).read_text()
    m = re.search(r":static void robot::App::controlTask\(void\*\)\t(\d+)\t", su)
    assert m, su
    control = [r for r in rows if r[2] == "robot::App::controlTask(void*)"]
    assert len(control) == 1 and int(control[0][0]) >= int(m[1]) >= 100, control
    assert int(control[0][1]) > int(control[0][0])  # its callees are below it
    frames = [int(r[0]) for r in rows]
    assert frames == sorted(frames, reverse=True)


def _load_analyze_module():
    import importlib.machinery
    import importlib.util
    loader = importlib.machinery.SourceFileLoader("pipenav_analyze", str(ANALYZE))
    spec = importlib.util.spec_from_loader("pipenav_analyze", loader)
    module = importlib.util.module_from_spec(spec)
    sys.modules["pipenav_analyze"] = module  # dataclasses look their module up there
    loader.exec_module(module)
    return module


def test_a_static_bound_below_the_measured_stack_fails(robot_report):
    # The rule "static >= measured" cannot be broken through the image, so through the checker:
    # the robot's own report with the static bound made smaller than the painted figure.
    analyze = _load_analyze_module()
    _, report = robot_report
    report = json.loads(json.dumps(report))
    report["failures"] = []
    report["ram"]["stack_static_worst_bytes"] = report["ram"]["stack_measured_bytes"] - 1
    report["stack"]["static_ge_measured"] = False
    budgets = json.loads((ROOT / "boards" / "robot_mega2560" / "board.json").read_text())
    analyze.check_budgets(report, budgets["budgets"])
    assert report["verdict"] == "fail"
    assert any("< measured" in f and "misses something" in f for f in report["failures"])


def test_the_base_names_that_join_su_lines_and_symbols():
    analyze = _load_analyze_module()
    cases = {
        "void {anonymous}::controlTask()": "(anonymous namespace)::controlTask",
        "(anonymous namespace)::controlTask() [clone .part.2]": "(anonymous namespace)::controlTask",
        "kernel::(anonymous namespace)::tickIsr()": "kernel::(anonymous namespace)::tickIsr",
        "static void drivers::QuadratureEncoder<PinA, PinB>::initialize() [with PinA = x]":
            "drivers::QuadratureEncoder::initialize",
        "common::TextBuffer& common::TextBuffer::append(const char*)": "common::TextBuffer::append",
        "main": "main",
    }
    for text, key in cases.items():
        assert analyze.base_name(text) == key, text


def test_constants_in_sram_count_a_merged_string_pool_once(tmp_path):
    """The link map prints the pool's size again for every merged string section after the
    first (its strings went into the first one's pool): counted from the map alone, the robot's
    constants came to more than its whole .data."""
    analyze = _load_analyze_module()
    map_text = """
.data           0x0000000000800200       0x40 load address 0x0000000000001000
 .rodata.str1.1
                0x0000000000800200       0x20 app.cpp.obj
 .rodata.str1.1
                0x0000000000800220       0x20 console.cpp.obj
                                          0x1 (size before relaxing)
 .rodata.kTable
                0x0000000000800220       0x10 app.cpp.obj
 .data          0x0000000000800230        0x8 board.cpp.obj
 .rodata.CSWTCH.5
                0x0000000000800238        0x8 wire.cpp.obj

.bss            0x0000000000800240       0x10
"""
    map_path = tmp_path / "image.map"
    map_path.write_text(map_text)

    class NoSections:
        def section(self, name):
            return None

    constants = analyze.memory(NoSections(), map_path)["constants"]
    assert sorted(constants) == sorted([(".rodata.str1.1", 0x20, "app.cpp.obj"),
                                        (".rodata.kTable", 0x10, "app.cpp.obj"),
                                        (".rodata.CSWTCH.5", 0x8, "wire.cpp.obj")])
