#!/usr/bin/env python3
"""Plots of a catapult launch run folder, or of a sweep folder.

    plot.py RUN_DIR

A run folder holds timeseries.csv and summary.json (see the README); the plots
go to RUN_DIR/plots/, one PNG per quantity against time, with the release,
stroke end and lift-off events marked by dashed vertical lines.

A sweep folder holds cases/NAME/timeseries.csv: the cases are overlaid, one PNG
per quantity, with a legend by case name, and RUN_DIR/plots/summary.md gets a
table of the summary keys per case.

Exit status: 0 done, 2 the folder holds neither (or its data cannot be read).
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
import numpy as np  # noqa: E402

G0 = 9.80665  # standard gravity, m/s², for the acceleration in g

# Events marked on every plot: summary key, label, line style (sweeps).
EVENTS = [
    ("release_time_s", "release", "--"),
    ("stroke_end_time_s", "stroke end", ":"),
    ("liftoff_time_s", "lift-off", "-."),
]
EVENT_COLOURS = {"release_time_s": "tab:red", "stroke_end_time_s": "tab:purple",
                 "liftoff_time_s": "tab:green"}

# The summary keys of the contract, in its order (others follow after them).
SUMMARY_KEYS = [
    "release_time_s", "stroke_end_time_s", "liftoff_time_s", "end_speed_mps",
    "stroke_length_m", "max_nlg_force_N", "max_mlg_force_N", "max_nlg_stroke_m",
    "min_pitch_deg_first_1s", "max_pitch_rate_dps_after_stroke_end", "pitch_deg_end",
    "energy_residual", "fidelity", "wall_time_s",
]


class Series:
    """One curve: a column, its legend label and a scale from the column's unit."""

    def __init__(self, column, label, scale=1.0):
        self.column, self.label, self.scale = column, label, scale


class Panel:
    """One axes: its curves, the y label, and optionally a second y axis
    derived from the first (label, forward, inverse)."""

    def __init__(self, ylabel, series, twin=None):
        self.ylabel, self.series, self.twin = ylabel, series, twin


class Figure:
    def __init__(self, name, title, panels):
        self.name, self.title, self.panels = name, title, panels


FIGURES = [
    Figure("acceleration", "Longitudinal acceleration along the deck", [
        Panel("acceleration (g)", [Series("ax_mps2", "a_x", 1.0 / G0)],
              twin=("acceleration (m/s²)", lambda g: g * G0, lambda a: a / G0)),
    ]),
    Figure("climb_speed", "Climb speed of the CG", [
        Panel("climb speed v_z (m/s)", [Series("vz_mps", "v_z")]),
    ]),
    Figure("nlg_force", "Nose gear tyre–deck contact force (normal, both tyres)", [
        Panel("force (kN)", [Series("nlg_force_N", "nose gear", 1e-3)]),
    ]),
    Figure("mlg_force", "Main gear tyre–deck contact force (normal, both gears)", [
        Panel("force (kN)", [Series("mlg_force_N", "main gear", 1e-3)]),
    ]),
    Figure("strut_stroke", "Strut strokes (compression positive)", [
        Panel("nose strut stroke (mm)", [Series("nlg_stroke_m", "nose gear", 1e3)]),
        Panel("main strut stroke (mm)", [Series("mlg_stroke_m", "main gear (mean)", 1e3)]),
    ]),
    Figure("pitch", "Pitch angle (nose up positive)", [
        Panel("pitch angle (deg)", [Series("pitch_deg", "pitch")]),
    ]),
    Figure("pitch_rate", "Pitch rate (nose up positive)", [
        Panel("pitch rate (deg/s)", [Series("pitch_rate_dps", "pitch rate")]),
    ]),
    Figure("launch_forces", "Holdback, launch bar and catapult forces", [
        Panel("force (kN)", [Series("holdback_force_N", "holdback (tension +)", 1e-3),
                             Series("launch_bar_force_N", "launch bar (tension +)", 1e-3),
                             Series("catapult_force_N", "catapult thrust on shuttle", 1e-3)]),
    ]),
    Figure("speed_travel", "Speed and travel along the deck", [
        Panel("speed (m/s)", [Series("vx_mps", "speed along the deck v_x"),
                              Series("airspeed_mps", "airspeed")]),
        Panel("CG travel x (m)", [Series("x_m", "travel from hook-up")]),
    ]),
    Figure("height_alpha", "CG height above the deck and angle of attack", [
        Panel("CG height h (m)", [Series("h_m", "height")]),
        Panel("angle of attack (deg)", [Series("alpha_deg", "alpha")]),
    ]),
]

class InputError(Exception):
    """Bad or missing input: exit status 2."""


def read_timeseries(path):
    """Reads a timeseries.csv into {column: float array}. Empty cells are NaN."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}")
    if not rows:
        raise InputError(f"{path}: empty file, expected a header line")
    header = [h.strip() for h in rows[0]]
    if "t_s" not in header:
        raise InputError(f"{path}:1: no column 't_s' in the header")
    body = [r for r in rows[1:] if r and any(c.strip() for c in r)]
    data = np.full((len(body), len(header)), np.nan)
    for i, row in enumerate(body):
        for j, cell in enumerate(row[:len(header)]):
            cell = cell.strip()
            if cell:
                try:
                    data[i, j] = float(cell)
                except ValueError:
                    raise InputError(f"{path}:{i + 2}: column '{header[j]}': "
                                     f"'{cell}' is not a number")
    return {name: data[:, j] for j, name in enumerate(header)}


def read_summary(path):
    """Reads a summary.json; a missing file gives {} (no events marked)."""
    if not os.path.exists(path):
        print(f"plot: warning: {path} not found, events not marked", file=sys.stderr)
        return {}
    try:
        with open(path) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        raise InputError(f"{path}: cannot read: {e}")
    if not isinstance(summary, dict):
        raise InputError(f"{path}: expected a JSON object")
    return summary


def event_time(summary, key):
    v = summary.get(key)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        return None
    return float(v)


def save(fig, path):
    """Writes a PNG under a temporary name, then renames it into place."""
    tmp = os.path.join(os.path.dirname(path), "." + os.path.basename(path) + ".tmp")
    fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)
    os.replace(tmp, path)


def mark_events_single(ax, summary, with_text):
    for key, label, _ in EVENTS:
        t = event_time(summary, key)
        if t is None:
            continue
        ax.axvline(t, color=EVENT_COLOURS[key], linestyle="--", linewidth=1.0, alpha=0.8)
        if with_text:
            ax.text(t, 1.0, " " + label, transform=ax.get_xaxis_transform(),
                    rotation=90, va="top", ha="right", fontsize=8,
                    color=EVENT_COLOURS[key])


def finish_axes(ax, panel, last):
    ax.set_ylabel(panel.ylabel)
    ax.grid(True, alpha=0.3)
    if panel.twin is not None:
        label, forward, inverse = panel.twin
        sec = ax.secondary_yaxis("right", functions=(forward, inverse))
        sec.set_ylabel(label)
    if last:
        ax.set_xlabel("time t (s)")


def present(spec, columns):
    return [s for s in spec if s.column in columns]


def plot_run(run_dir, ts, summary):
    out_dir = os.path.join(run_dir, "plots")
    os.makedirs(out_dir, exist_ok=True)
    t = ts["t_s"]
    written = []
    for figspec in FIGURES:
        panels = [(p, present(p.series, ts)) for p in figspec.panels]
        panels = [(p, s) for p, s in panels if s]
        missing = [s.column for p in figspec.panels for s in p.series if s.column not in ts]
        if missing:
            print(f"plot: warning: timeseries.csv has no column(s) {', '.join(missing)}",
                  file=sys.stderr)
        if not panels:
            continue
        fig, axes = plt.subplots(len(panels), 1, sharex=True, squeeze=False,
                                 figsize=(9, 3.2 + 2.3 * len(panels)))
        for k, (panel, series) in enumerate(panels):
            ax = axes[k][0]
            for s in series:
                ax.plot(t, ts[s.column] * s.scale, label=s.label, linewidth=1.3)
            mark_events_single(ax, summary, with_text=(k == 0))
            if len(series) > 1:
                ax.legend(loc="best", fontsize=8)
            finish_axes(ax, panel, last=(k == len(panels) - 1))
        fig.suptitle(figspec.title)
        fig.tight_layout()
        path = os.path.join(out_dir, figspec.name + ".png")
        save(fig, path)
        written.append(path)
    return written


def plot_sweep(run_dir, cases):
    """cases: list of (name, timeseries, summary)."""
    out_dir = os.path.join(run_dir, "plots")
    os.makedirs(out_dir, exist_ok=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    written = []
    for figspec in FIGURES:
        # One axes per curve, so that colour tells the case and line style the event.
        panels = []
        for p in figspec.panels:
            for s in p.series:
                if any(s.column in ts for _, ts, _ in cases):
                    label = p.ylabel if len(p.series) == 1 else f"{s.label}\n{p.ylabel}"
                    panels.append((Panel(label, [s], p.twin), [s]))
        if not panels:
            continue
        fig, axes = plt.subplots(len(panels), 1, sharex=True, squeeze=False,
                                 figsize=(9, 3.6 + 2.3 * len(panels)))
        for k, (panel, series) in enumerate(panels):
            ax = axes[k][0]
            for c, (name, ts, summary) in enumerate(cases):
                colour = colours[c % len(colours)]
                for s in series:
                    if s.column in ts:
                        ax.plot(ts["t_s"], ts[s.column] * s.scale, color=colour, linewidth=1.2)
                for key, _, style in EVENTS:
                    te = event_time(summary, key)
                    if te is not None:
                        ax.axvline(te, color=colour, linestyle=style, linewidth=0.8, alpha=0.6)
            handles = [Line2D([], [], color=colours[c % len(colours)], label=name)
                       for c, (name, _, _) in enumerate(cases)]
            if k == 0:
                handles += [Line2D([], [], color="grey", linestyle=style, linewidth=0.8,
                                   label=label) for _, label, style in EVENTS]
            ax.legend(handles=handles, loc="best", fontsize=7, ncol=2)
            finish_axes(ax, panel, last=(k == len(panels) - 1))
        fig.suptitle(figspec.title + f" ({len(cases)} cases)")
        fig.tight_layout()
        path = os.path.join(out_dir, figspec.name + ".png")
        save(fig, path)
        written.append(path)
    return written


def format_value(v):
    if v is None:
        return "—"
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v).replace("|", "\\|")


def write_summary_md(run_dir, cases):
    keys = [k for k in SUMMARY_KEYS if any(k in s for _, _, s in cases)]
    for _, _, s in cases:
        keys += [k for k in s if k not in keys]
    lines = [f"# Sweep summary: {len(cases)} cases", "",
             "| case | " + " | ".join(keys) + " |",
             "|---|" + "---|" * len(keys)]
    for name, _, s in cases:
        lines.append(f"| {name} | " + " | ".join(format_value(s.get(k)) for k in keys) + " |")
    path = os.path.join(run_dir, "plots", "summary.md")
    tmp = os.path.join(os.path.dirname(path), ".summary.md.tmp")
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, path)
    return path


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip(), file=sys.stderr)
        return 0 if len(argv) == 2 else 2
    run_dir = argv[1]
    try:
        single = os.path.join(run_dir, "timeseries.csv")
        if os.path.isfile(single):
            ts = read_timeseries(single)
            summary = read_summary(os.path.join(run_dir, "summary.json"))
            written = plot_run(run_dir, ts, summary)
        else:
            cases_dir = os.path.join(run_dir, "cases")
            names = []
            if os.path.isdir(cases_dir):
                names = sorted(n for n in os.listdir(cases_dir)
                               if os.path.isfile(os.path.join(cases_dir, n, "timeseries.csv")))
            if not names:
                raise InputError(f"{run_dir}: neither a run folder (no timeseries.csv) nor a "
                                 f"sweep folder (no cases/*/timeseries.csv)")
            cases = []
            for n in names:
                d = os.path.join(cases_dir, n)
                cases.append((n, read_timeseries(os.path.join(d, "timeseries.csv")),
                              read_summary(os.path.join(d, "summary.json"))))
            written = plot_sweep(run_dir, cases)
            written.append(write_summary_md(run_dir, cases))
    except InputError as e:
        print(f"plot: error: {e}", file=sys.stderr)
        return 2
    print(f"plot: wrote {len(written)} file(s) to {os.path.join(run_dir, 'plots')}",
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
