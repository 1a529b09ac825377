"""Fixtures for the tests that run real images: paths to the builds and a simavr runner."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import dataclasses
import json
import os
import re
import subprocess
from pathlib import Path
from typing import Callable

import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("PIPENAV_BUILD_DIR", ROOT / "build"))


def run_fault_mission(tmp_path: Path, name: str, seed: int) -> tuple[int, dict]:
    """hil/scenarios/mission-faults-NAME.yaml as a mission at `seed`: exit status and report."""
    sil = _require(BUILD / "host" / "hil" / "sil" / "pipenav-sil")
    report = tmp_path / f"{name}-{seed}.json"
    scenario = ROOT / "hil" / "scenarios" / f"mission-faults-{name}.yaml"
    done = subprocess.run([str(sil), str(scenario), "--mission", "--seed", str(seed), "--json",
                           str(report), "--console", "/dev/null"], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode in (0, 1), done.stderr
    return done.returncode, json.loads(report.read_text())


def assert_mission_fault_refused(tmp_path: Path, fault: str, message: str) -> None:
    """The SIL refuses `fault` (one `faults:` entry) added to mission-faults-clean.yaml with exit
    2, the file and the fault's line, and `message`."""
    base = (ROOT / "hil" / "scenarios" / "mission-faults-clean.yaml").read_text()
    scenario = tmp_path / "bad.yaml"
    scenario.write_text(base + f"faults:\n  - {fault}\n")
    line = len(base.splitlines()) + 2
    done = subprocess.run([str(BUILD / "host" / "hil" / "sil" / "pipenav-sil"), str(scenario),
                           "--mission"], capture_output=True, text=True, timeout=30)
    assert done.returncode == 2, done.stderr
    assert f"bad.yaml:{line}:" in done.stderr and message in done.stderr, done.stderr


def _require(path: Path) -> Path:
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/build first", pytrace=False)
    return path


@dataclasses.dataclass
class SimavrRun:
    """What one bounded simavr run produced."""

    uart: str
    reads: dict[str, int]
    cycles: int
    state: str
    returncode: int
    stderr: str = ""

    def lines(self) -> list[str]:
        return [line.rstrip("\r") for line in self.uart.split("\n") if line.strip()]

    def last_fields(self, prefix: str) -> dict[str, int]:
        """key=value numbers of the last console line starting with `prefix`."""
        matching = [line for line in self.lines() if line.startswith(prefix)]
        assert matching, f"no line starting with {prefix!r} in:\n{self.uart}"
        return {k: int(v) for k, v in re.findall(r"(\w+)=(\d+)", matching[-1])}


@pytest.fixture(scope="session")
def simavr_runner() -> Path:
    return _require(BUILD / "host" / "hil" / "simavr" / "pipenav-simavr")


@pytest.fixture(scope="session")
def robot_elf() -> Path:
    return _require(BUILD / "robot" / "pipenav-robot.elf")


@pytest.fixture(scope="session")
def relay_elf() -> Path:
    return _require(BUILD / "relay" / "pipenav-relay.elf")


@pytest.fixture(scope="session")
def native_bin() -> Callable[[str], Path]:
    return lambda app: _require(BUILD / "native" / "apps" / f"pipenav-{app}-native")


@pytest.fixture
def run_simavr(simavr_runner: Path) -> Callable[..., SimavrRun]:
    def run(
        elf: Path, seconds: float, reads: tuple[str, ...] = (), extra: tuple[str, ...] = ()
    ) -> SimavrRun:
        args = [str(simavr_runner), str(elf), "--seconds", str(seconds), *extra]
        for name in reads:
            args += ["--read", name]
        proc = subprocess.run(args, capture_output=True, timeout=120)
        stderr = proc.stderr.decode(errors="replace")
        values = {m[0]: int(m[1]) for m in re.findall(r"^read (\S+)=(\d+)$", stderr, re.M)}
        end = re.search(r"simavr cycles=(\d+) state=(\w+)", stderr)
        assert end, f"runner did not finish cleanly: {stderr}"
        return SimavrRun(
            uart=proc.stdout.decode(errors="replace"),
            reads=values,
            cycles=int(end[1]),
            state=end[2],
            returncode=proc.returncode,
            stderr=stderr,
        )

    return run


@pytest.fixture(scope="session")
def reset_test_elf() -> Path:
    return _require(BUILD / "robot" / "pipenav-reset-test.elf")


@pytest.fixture(scope="session")
def peripherals_elf() -> Path:
    return _require(BUILD / "robot" / "pipenav-peripherals-test.elf")


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption(
        "--hil-target", action="append", default=[], metavar="TARGET",
        help="a bench target for the HIL regression (serial:DEVICE[@BAUD] or socketcan:IFACE); "
             "may be given more than once; without it the bench tests are skipped")
