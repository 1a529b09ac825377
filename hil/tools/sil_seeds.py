"""hil/tools/sil_seeds.py — runs one SIL scenario once per seed (pipenav-sil --seeds A-B) and
writes the summary: runs, passes, failed seeds and min/median/p95/max of every figure.

Called by hil/pipenav-sil when --seeds is given; the runs are separate pipenav-sil processes
(the firmware is one per process), run in parallel on the machine's cores.
"""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

# The scalar figures of a report's control section that a summary covers.
CONTROL_FIELDS = ("speed_rms_error_mps", "speed_settle_s", "attitude_settle_s", "phi_band_deg",
                  "psi_band_deg")
# Per fitting passed: the figures of each turn record.
TURN_FIELDS = ("rotation_error_deg", "max_tilt_deg")


class SeedsError(Exception):
    """A bad --seeds range or other argument; the message says which."""


def parse_seed_range(text: str) -> list[int]:
    """'A-B' (inclusive, 0 <= A <= B) or a single seed 'A' -> the list of seeds."""
    parts = text.split("-")
    if len(parts) > 2 or not all(p.isdigit() for p in parts):
        raise SeedsError(f"--seeds needs A-B with whole numbers 0 <= A <= B, not '{text}'")
    first, last = int(parts[0]), int(parts[-1])
    if first > last:
        raise SeedsError(f"--seeds {text}: the first seed is above the last")
    if last - first >= 10000:
        raise SeedsError(f"--seeds {text}: at most 10000 seeds in one summary")
    return list(range(first, last + 1))


def quantile(sorted_values: list[float], q: float) -> float:
    """Linear-interpolated quantile (q in 0..1) of an ascending non-empty list."""
    position = q * (len(sorted_values) - 1)
    low = math.floor(position)
    high = min(low + 1, len(sorted_values) - 1)
    return sorted_values[low] + (sorted_values[high] - sorted_values[low]) * (position - low)


def summarise(values: list[float]) -> dict[str, float]:
    ordered = sorted(values)
    return {"min": ordered[0], "median": quantile(ordered, 0.5), "p95": quantile(ordered, 0.95),
            "max": ordered[-1]}


def figures(report: dict[str, Any]) -> dict[str, float]:
    """The scalar figures of one report, by name: the control fields, each turn's fields as
    '<fitting>.<field>' and over all turns as 'turn.<field>' (and 'turn.abs_rotation_error_deg'),
    plus anything another section adds under 'metrics' (e.g. stop errors)."""
    out: dict[str, list[float]] = {}

    def add(name: str, value: Any) -> None:
        if isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value):
            out.setdefault(name, []).append(float(value))

    control = report.get("control") or {}
    for field in CONTROL_FIELDS:
        add(field, control.get(field))
    for turn in control.get("turns") or []:
        for field in TURN_FIELDS:
            add(f"{turn['fitting']}.{field}", turn.get(field))
            add(f"turn.{field}", turn.get(field))
        if isinstance(turn.get("rotation_error_deg"), (int, float)):
            add("turn.abs_rotation_error_deg", abs(turn["rotation_error_deg"]))
    # A mission's stops: every stop error of the run ('stop_error_m' over all stops of all runs),
    # and by the node's configuration ('stop_error_m.<configuration>', e.g. 'stop_error_m.teeRun':
    # the bends and the cap are fixed by the rangefinder, the tees and wyes by the RSS peak).
    for item in report.get("stop_error_m") or []:
        add("stop_error_m", item)
    for stop in (report.get("mission") or {}).get("stops") or []:
        if isinstance(stop.get("error_m"), (int, float)):
            add(f"stop_error_m.{stop.get('configuration')}", abs(stop["error_m"]))
    for name, value in (report.get("metrics") or {}).items():
        for item in value if isinstance(value, list) else [value]:
            add(name, item)
    return out


def run_seed(sil: Path, scenario: str, seed: int, extra: list[str], directory: Path
             ) -> dict[str, Any]:
    """One pipenav-sil run; its report, or a stand-in report saying why there is none."""
    report_path = directory / f"seed-{seed}.json"
    proc = subprocess.run(
        [str(sil), scenario, "--seed", str(seed), "--json", str(report_path),
         "--console", os.devnull, *extra],
        capture_output=True, text=True, check=False)
    if proc.returncode == 2 or not report_path.exists():
        raise SeedsError(f"seed {seed}: pipenav-sil exited {proc.returncode} without a report: "
                         f"{proc.stderr.strip()}")
    report = json.loads(report_path.read_text())
    report["exit_status"] = proc.returncode
    return report


def summary(scenario: str, reports: list[dict[str, Any]]) -> dict[str, Any]:
    failed = [r["seed"] for r in reports if r["result"] != "pass"]
    collected: dict[str, list[float]] = {}
    for report in reports:
        for name, values in figures(report).items():
            collected.setdefault(name, []).extend(values)
    return {
        "scenario": scenario,
        "runs": len(reports),
        "passed": len(reports) - len(failed),
        "failed_seeds": failed,
        "metrics": {name: summarise(values) for name, values in sorted(collected.items())},
        "runs_detail": [{"seed": r["seed"], "result": r["result"], "failures": r["failures"],
                         "stop_reason": r["stop_reason"], "figures": {
                             k: v[0] if len(v) == 1 else v for k, v in figures(r).items()}}
                        for r in reports],
    }


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(
        prog="pipenav-sil", description="Runs a SIL scenario once per seed and summarises.")
    parser.add_argument("scenario")
    parser.add_argument("--seeds", required=True, help="A-B: every seed from A to B")
    parser.add_argument("--json", help="write the summary here")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                        help="runs at once (default: the machine's cores)")
    parser.add_argument("--sil", required=True, help=argparse.SUPPRESS)
    args, extra = parser.parse_known_args(argv)
    try:
        seeds = parse_seed_range(args.seeds)
        if args.jobs < 1:
            raise SeedsError("--jobs needs a whole number >= 1")
        for flag in ("--seed", "--csv", "--console"):
            if flag in extra:
                raise SeedsError(f"{flag} does not go with --seeds")
        with tempfile.TemporaryDirectory(prefix="pipenav-seeds-") as tmp:
            with ThreadPoolExecutor(max_workers=args.jobs) as pool:
                reports = list(pool.map(
                    lambda s: run_seed(Path(args.sil), args.scenario, s, extra, Path(tmp)), seeds))
    except SeedsError as error:
        print(f"pipenav-sil: {error}", file=sys.stderr)
        return 2
    result = summary(args.scenario, reports)
    if args.json:
        Path(args.json).write_text(json.dumps(result, indent=2) + "\n")
    print(f"pipenav-sil: {args.scenario}: {result['passed']}/{result['runs']} seeds passed"
          + (f"; failed seeds {result['failed_seeds']}" if result["failed_seeds"] else ""),
          file=sys.stderr)
    for report in reports:
        if report["result"] != "pass":
            print(f"pipenav-sil: seed {report['seed']}: " + "; ".join(report["failures"]),
                  file=sys.stderr)
    return 0 if not result["failed_seeds"] else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
