# hil/tools/plot_run.py — plots SIL runs like the seed paper's Fig. 19: speed, phi, psi vs time,
# and the rotation through a fitting when a run turned.
# SPDX-License-Identifier: Apache-2.0
"""Fig. 19-style plots of software-in-the-loop runs.

Reads the `trajectory.csv` of one or more `pipenav-sil --csv DIR` runs (a directory or the CSV
itself) and writes one PNG with three panels sharing the time axis, four when a run passed a
fitting: then the last panel is the rotation about the turn axis, the body's (solid) against the
pipe centreline's at the robot's position (dashed), from the CSV's `turn_rotation_deg` and
`pipe_rotation_deg`. With `--report` (the run's
`--json` file, one per run, in the same order) the speed set-point, the steady-state window and
the attitude band of the report's `control` section are drawn too. phi and psi are the world
model's (phi about z, psi about y; docs/sil.md, "Control metrics").

    /usr/bin/python3 hil/tools/plot_run.py OUT.png RUN [RUN ...] [--report JSON ...]
                                           [--title TEXT] [--label NAME ...]

Needs Debian's python3-matplotlib (scripts/setup installs it); draws without a display (Agg).
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import sys
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

#: Columns of trajectory.csv this tool needs.
REQUIRED_COLUMNS = ("time_s", "speed_mps", "phi_deg", "psi_deg")


def csv_path(run: Path) -> Path:
    """The trajectory CSV of `run`: the file itself, or `trajectory.csv` in the directory."""
    return run / "trajectory.csv" if run.is_dir() else run


def read_trajectory(path: Path) -> Dict[str, List[float]]:
    """The columns of a SIL trajectory CSV as lists of floats (empty cells become NaN).

    Raises ValueError when a required column is missing or the file has no rows.
    """
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in REQUIRED_COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            raise ValueError(f"{path}: no column {', '.join(missing)}")
        columns: Dict[str, List[float]] = {name: [] for name in reader.fieldnames or []}
        for row in reader:
            for name, value in row.items():
                columns[name].append(float(value) if value not in ("", None) else math.nan)
    if not columns["time_s"]:
        raise ValueError(f"{path}: no rows")
    return columns


def has_turn(run: Dict[str, List[float]]) -> bool:
    """True when the run passed a fitting: its CSV has turn rotations that are not all empty."""
    return all(name in run and not all(math.isnan(v) for v in run[name])
               for name in ("turn_rotation_deg", "pipe_rotation_deg"))


def read_control(report: Path) -> Dict[str, Any]:
    """The `control` section of a SIL JSON report (empty when the report has none)."""
    with open(report) as f:
        return json.load(f).get("control") or {}


def plot_runs(
    output: Path,
    runs: Sequence[Dict[str, List[float]]],
    labels: Sequence[str],
    controls: Sequence[Dict[str, Any]] = (),
    title: str = "",
) -> Path:
    """Writes the Fig. 19-style PNG of `runs` (one line per run in each panel) to `output`."""
    turned = [run for run in runs if has_turn(run)]
    panels = 4 if turned else 3
    figure, axes = plt.subplots(panels, 1, sharex=True, figsize=(8.0, 10.5 if turned else 8.0))
    speed_ax, phi_ax, psi_ax = axes[:3]
    rotation_ax = axes[3] if turned else None
    for index, (run, label) in enumerate(zip(runs, labels)):
        colour = f"C{index % 10}"
        speed_ax.plot(run["time_s"], run["speed_mps"], color=colour, label=label)
        phi_ax.plot(run["time_s"], run["phi_deg"], color=colour, label=label)
        psi_ax.plot(run["time_s"], run["psi_deg"], color=colour, label=label)
        if rotation_ax is not None and has_turn(run):
            rotation_ax.plot(run["time_s"], run["turn_rotation_deg"], color=colour,
                             label=f"{label} body")
            rotation_ax.plot(run["time_s"], run["pipe_rotation_deg"], color=colour,
                             linestyle="--", linewidth=1.0, label=f"{label} pipe")
        setpoint = run.get("speed_setpoint_mps", [])
        if setpoint and not all(math.isnan(v) for v in setpoint):
            speed_ax.plot(run["time_s"], setpoint, color=colour, linestyle="--",
                          linewidth=1.0, label=f"{label} set-point")
        control = controls[index] if index < len(controls) else {}
        window = control.get("window")
        if window:
            for ax in (speed_ax, phi_ax, psi_ax):
                ax.axvspan(window["steady_state_from_s"], window["steady_state_to_s"],
                           color=colour, alpha=0.06)
        band = control.get("attitude_band_deg")
        if band:
            for ax in (phi_ax, psi_ax):
                ax.axhline(band, color=colour, linestyle=":", linewidth=0.8)
                ax.axhline(-band, color=colour, linestyle=":", linewidth=0.8)
    speed_ax.set_ylabel("speed (m/s)")
    phi_ax.set_ylabel("phi, about z (deg)")
    psi_ax.set_ylabel("psi, about y (deg)")
    if rotation_ax is not None:
        rotation_ax.set_ylabel("rotation about\nthe turn axis (deg)")
        rotation_ax.legend(loc="lower right", fontsize="small")
    axes[-1].set_xlabel("time (s)")
    for ax in axes:
        ax.grid(True, linewidth=0.5, alpha=0.5)
    speed_ax.legend(loc="lower right", fontsize="small")
    if title:
        speed_ax.set_title(title)
    figure.tight_layout()
    output.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(output, format="png", dpi=100)
    plt.close(figure)
    return output


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Command line: see the module docstring. Returns the exit status (2 on bad input)."""
    parser = argparse.ArgumentParser(description="Fig. 19-style plots of SIL runs.")
    parser.add_argument("output", type=Path, help="the PNG to write")
    parser.add_argument("runs", type=Path, nargs="+", help="--csv directories or CSV files")
    parser.add_argument("--report", type=Path, nargs="*", default=[],
                        help="the runs' JSON reports, in the same order")
    parser.add_argument("--label", nargs="*", default=[], help="legend names, in run order")
    parser.add_argument("--title", default="", help="title above the speed panel")
    args = parser.parse_args(argv)
    try:
        runs = [read_trajectory(csv_path(run)) for run in args.runs]
        controls = [read_control(report) for report in args.report]
    except (OSError, ValueError, json.JSONDecodeError) as error:
        print(f"plot_run: {error}", file=sys.stderr)
        return 2
    labels = [args.label[i] if i < len(args.label) else csv_path(run).parent.name or str(run)
              for i, run in enumerate(args.runs)]
    plot_runs(args.output, runs, labels, controls, args.title)
    return 0


if __name__ == "__main__":
    sys.exit(main())
