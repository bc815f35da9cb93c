#!/usr/bin/env python3
"""Plots of a catapult launch run folder, or of a sweep folder.

    plot.py RUN_DIR
    plot.py SWEEP_DIR

A run folder holds timeseries.csv and summary.json (see the README); the plots
go to RUN_DIR/plots/, one PNG per quantity against time, with the release,
stroke end and lift-off events marked by dashed vertical lines.

A sweep folder holds cases/NAME/ (a run folder per case) and summary.csv: a
header `case,status,message,<override path>...,<summary key>...` (a column is
an override path when its name holds '@', as launch_bar@angle) and a row per
case, status `ok` or `failed` (then message says why). Without summary.csv the
cases are the folders cases/NAME/ holding a timeseries.csv (no overrides known;
a folder with only a failed.json is a failed case). Failed cases are left out
of the plots and listed in summary.md with their message. Into SWEEP_DIR/plots/:

  - the cases overlaid, one PNG per quantity (as for a run folder), legend by
    case name;
  - grouped figures, as the paper's Figures 5-13: for each override path p
    whose value differs between cases, and each combination of the values of
    the other varying overrides shared by at least two cases that differ only
    in p, one PNG per quantity (acceleration, climb_speed, nlg_force,
    mlg_force, nlg_stroke, mlg_stroke, pitch, pitch_rate), legend by the value
    of p as written in the study, named group_<p>[_at_<other><value>...]_<quantity>.png,
    e.g. group_launch_bar_angle_at_eps0.30_pitch.png (group PNGs of earlier
    renderings that no longer apply are removed);
  - summary.md: the failed cases, a table of the override values and summary
    keys (a row per case), then per group a table of its key results.

A Monte Carlo sweep (its folder holds statistics.json, written by catapult
sweep) gets, instead of the overlays and groups, into SWEEP_DIR/plots/:

  - mc_histograms.png: a histogram per limited summary key (then the
    contract's peak loads, pitch dip and sink off the bow), the limits as red
    lines and the exceedance probability with its 95 % interval in the title;
  - mc_scatter.png: each of those keys against each varied path, a point per
    case, Spearman's rank correlation in each panel's title;
  - summary.md as for any sweep.

A launch envelope's folder (envelope.csv and envelope.json, written by
catapult sweep of an <envelope> study) gets plots/envelope.png: the lowest and
the highest setting against the first axis (gross weight), a line per value of
the second (wind over deck), the settings outside them shaded as infeasible,
and the points where the motor's power or voltage limit set the end speed
marked.

Exit status: 0 done, 2 the folder holds neither (or its data cannot be read).
"""
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys


def _relaunch_with_matplotlib():
    """This Python lacks matplotlib or numpy (a pyenv shim, a virtual
    environment first on PATH): run the script again with one that has them,
    looked for as scripts/setup.sh does ($CATAPULT_PYTHON, python3 on PATH,
    /usr/bin/python3), or say what to install (exit 2)."""
    if os.environ.get("CATAPULT_PLOT_RELAUNCHED") != "1":
        for candidate in (os.environ.get("CATAPULT_PYTHON"), shutil.which("python3"), "/usr/bin/python3"):
            if not candidate or not os.path.exists(candidate):
                continue
            try:
                ok = subprocess.run([candidate, "-c", "import matplotlib, numpy"], stdout=subprocess.DEVNULL,
                                    stderr=subprocess.DEVNULL).returncode == 0
            except OSError:
                ok = False
            if ok:
                env = dict(os.environ, CATAPULT_PLOT_RELAUNCHED="1")
                os.execve(candidate, [candidate, os.path.abspath(__file__)] + sys.argv[1:], env)
    sys.stderr.write(
        "plot.py: this Python (%s) has no matplotlib or numpy, and no other python3 with them was found: "
        "install them with 'apt-get install python3-matplotlib python3-numpy' (Debian; scripts/setup.sh does) "
        "or 'pip install matplotlib numpy' for this Python, or name one that has them in CATAPULT_PYTHON\n"
        % sys.executable)
    sys.exit(2)


try:
    import matplotlib
    import numpy  # noqa: F401
except ImportError:
    _relaunch_with_matplotlib()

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

# The paper's grouped figures (Figures 5-13): a quantity each, the strut
# strokes split into nose and main as in its Figures 7 and 12.
def _panel(figure_name, index=0):
    return next(f for f in FIGURES if f.name == figure_name).panels[index]


GROUP_FIGURES = [
    Figure("acceleration", "Longitudinal acceleration along the deck", [_panel("acceleration")]),
    Figure("climb_speed", "Climb speed of the CG", [_panel("climb_speed")]),
    Figure("nlg_force", "Nose gear tyre–deck contact force (normal, both tyres)",
           [_panel("nlg_force")]),
    Figure("mlg_force", "Main gear tyre–deck contact force (normal, both gears)",
           [_panel("mlg_force")]),
    Figure("nlg_stroke", "Nose strut stroke (compression positive)", [_panel("strut_stroke", 0)]),
    Figure("mlg_stroke", "Main strut stroke (mean of both gears, compression positive)",
           [_panel("strut_stroke", 1)]),
    Figure("pitch", "Pitch angle (nose up positive)", [_panel("pitch")]),
    Figure("pitch_rate", "Pitch rate (nose up positive)", [_panel("pitch_rate")]),
]

# Override paths of the seed's studies: label, name in file names when the
# path varies, tag before its value when the path is held ("..._at_eps0.30").
# Other paths get their last element and attribute (see override_names).
KNOWN_OVERRIDES = {
    "launch_bar@angle": ("launch bar angle φ", "launch_bar_angle", "angle"),
    "holdback/release_element@fracture_strain": ("fracture strain ε_m", "fracture_strain", "eps"),
    "simulation@t_end": ("end time t_end", "t_end", "tend"),
}

# The key results of a group's table in summary.md: summary key, column
# header, scale from the key's unit, format.
GROUP_KEYS = [
    ("release_time_s", "release (s)", 1.0, ".3f"),
    ("max_nlg_force_N", "max NLG force (kN)", 1e-3, ".1f"),
    ("max_mlg_force_N", "max MLG force (kN)", 1e-3, ".1f"),
    ("min_pitch_deg_first_1s", "min pitch, first 1 s (deg)", 1.0, ".2f"),
    ("max_pitch_rate_dps_after_stroke_end", "max pitch rate after stroke end (deg/s)", 1.0, ".2f"),
    ("end_speed_mps", "end speed (m/s)", 1.0, ".2f"),
]

CASE_COLUMNS = ("case", "status", "message")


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
    return md_text(str(v))


def md_text(text):
    """Text safe in a markdown table cell: '|' escaped, line breaks as spaces."""
    return " ".join(str(text).split()).replace("|", "\\|")


class Case:
    """One case of a sweep: its overrides as written in the study ({path: text}),
    its summary keys, and its timeseries (None when failed or missing)."""

    def __init__(self, name, status="ok", message="", overrides=None, summary=None, ts=None):
        self.name, self.status, self.message = name, status, message
        self.overrides = overrides or {}
        self.summary = summary or {}
        self.ts = ts


def parse_cell(text):
    """A summary cell of summary.csv: empty is None, true/false a bool, a number a
    float, anything else the text."""
    t = text.strip()
    if not t:
        return None
    if t.lower() in ("true", "false"):
        return t.lower() == "true"
    try:
        return float(t)
    except ValueError:
        return t


def check_case_name(name, where):
    if not name or name in (".", "..") or "/" in name or "\\" in name:
        raise InputError(f"{where}: case name '{name}' is not a folder name under cases/")


def read_sweep_csv(path, cases_dir, with_series=True):
    """Reads summary.csv (RFC 4180) and each ok case's folder (its time series
    only with_series). Returns (cases, override paths, summary keys), both
    lists in the header's order."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            rows = [(reader.line_num, row) for row in reader]
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError(f"{path}: cannot read: {e}")
    if not rows:
        raise InputError(f"{path}: empty file, expected the header line "
                         f"'case,status,message,...'")
    header = [h.strip() for h in rows[0][1]]
    missing = [c for c in CASE_COLUMNS if c not in header]
    if missing:
        raise InputError(f"{path}:1: no column(s) {', '.join(repr(c) for c in missing)} in the "
                         f"header (expected 'case,status,message,<override paths>,<summary keys>')")
    seen = set()
    for h in header:
        if h in seen:
            raise InputError(f"{path}:1: column '{h}' appears twice in the header")
        seen.add(h)
    col = {h: j for j, h in enumerate(header)}
    paths = [h for h in header if h not in CASE_COLUMNS and "@" in h]
    keys = [h for h in header if h not in CASE_COLUMNS and "@" not in h]
    cases, names = [], set()
    for line, row in rows[1:]:
        if not any(c.strip() for c in row):
            continue
        where = f"{path}:{line}"
        if len(row) != len(header):
            raise InputError(f"{where}: {len(row)} fields, the header has {len(header)}")
        name = row[col["case"]].strip()
        check_case_name(name, where)
        if name in names:
            raise InputError(f"{where}: case '{name}' appears twice")
        names.add(name)
        status = row[col["status"]].strip().lower()
        if status not in ("ok", "failed"):
            raise InputError(f"{where}: case '{name}': status '{row[col['status']].strip()}' is "
                             f"not 'ok' or 'failed'")
        overrides = {p: row[col[p]].strip() for p in paths}
        message = row[col["message"]].strip()
        if status == "failed":
            cases.append(Case(name, "failed", message, overrides))
            continue
        summary = {k: parse_cell(row[col[k]]) for k in keys}
        d = os.path.join(cases_dir, name)
        if os.path.isfile(os.path.join(d, "summary.json")):
            summary.update(read_summary(os.path.join(d, "summary.json")))
        ts = None
        if not with_series:
            pass
        elif os.path.isfile(os.path.join(d, "timeseries.csv")):
            ts = read_timeseries(os.path.join(d, "timeseries.csv"))
        else:
            print(f"plot: warning: {where}: case '{name}' is ok but {d} has no timeseries.csv; "
                  f"left out of the plots", file=sys.stderr)
        cases.append(Case(name, "ok", message, overrides, summary, ts))
    if not cases:
        raise InputError(f"{path}: no case rows after the header")
    return cases, paths, keys


def failed_message(path):
    """The message of a case folder's failed.json (its 'message' or 'error')."""
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        return f"failed.json cannot be read: {e.strerror}"
    try:
        data = json.loads(text)
    except ValueError:
        return text.strip()
    if isinstance(data, dict):
        for k in ("message", "error"):
            if isinstance(data.get(k), str):
                return data[k]
    return json.dumps(data)


def read_sweep_folders(run_dir, cases_dir):
    """The cases without summary.csv: cases/NAME/ with a timeseries.csv (ok) or a
    failed.json (failed); NAME.partial (a case being written) is ignored."""
    names = []
    if os.path.isdir(cases_dir):
        names = sorted(n for n in os.listdir(cases_dir)
                       if os.path.isdir(os.path.join(cases_dir, n))
                       and not n.endswith(".partial"))
    cases = []
    for n in names:
        d = os.path.join(cases_dir, n)
        if os.path.isfile(os.path.join(d, "timeseries.csv")):
            cases.append(Case(n, "ok", "", {}, read_summary(os.path.join(d, "summary.json")),
                              read_timeseries(os.path.join(d, "timeseries.csv"))))
        elif os.path.isfile(os.path.join(d, "failed.json")):
            cases.append(Case(n, "failed", failed_message(os.path.join(d, "failed.json"))))
    if not cases:
        raise InputError(f"{run_dir}: neither a run folder (no timeseries.csv) nor a "
                         f"sweep folder (no summary.csv, no cases/*/timeseries.csv)")
    return cases


_NUMBER = re.compile(r"\s*([-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*")


def value_key(text):
    """Compares and orders override values: '40 deg', '40deg' and '40.0 deg' are
    one value, '0.3' and '0.30' too; numbers order by value (then unit), other
    text after them, and an empty cell (the model's own value) last."""
    if text is None or not text.strip():
        return (2, 0.0, "")
    m = _NUMBER.fullmatch(text)
    if m:
        return (0, float(m.group(1)), "".join(m.group(2).split()))
    return (1, 0.0, " ".join(text.split()))


def display_value(text):
    return " ".join(text.split()) if text and text.strip() else "(model's own)"


def sanitize(text):
    """A piece of a file name: spaces dropped, anything but letters, digits and
    '.+-' as '_'. '40 deg' gives '40deg', '0.30' stays '0.30'."""
    s = re.sub(r"[^A-Za-z0-9.+\-]+", "_", "".join(text.split())).strip("_")
    return s or "none"


class OverrideName:
    def __init__(self, label, slug, tag):
        self.label, self.slug, self.tag = label, slug, tag


def override_names(paths):
    """{path: OverrideName}: KNOWN_OVERRIDES, else the label is the path, the slug
    its last element and attribute, the tag its attribute; the full path when
    these would clash between two paths."""
    names = {}
    for p in paths:
        if p in KNOWN_OVERRIDES:
            names[p] = OverrideName(*KNOWN_OVERRIDES[p])
        else:
            element, _, attr = p.rpartition("@")
            last = element.split("/")[-1]
            names[p] = OverrideName(p, sanitize(f"{last}_{attr}" if last else attr),
                                    sanitize(attr))
    for field in ("slug", "tag"):
        values = [getattr(n, field) for n in names.values()]
        for p, n in names.items():
            if values.count(getattr(n, field)) > 1:
                setattr(n, field, sanitize(p))
    return names


class Group:
    """Cases that differ only in the override `path`: the others held at
    `held` [(path, value as written)]."""

    def __init__(self, path, held, cases, stem, title):
        self.path, self.held, self.cases, self.stem, self.title = path, held, cases, stem, title


def varying_paths(cases, paths):
    """The override paths whose value differs between the ok cases."""
    ok = [c for c in cases if c.status == "ok"]
    return [p for p in paths if len({value_key(c.overrides.get(p)) for c in ok}) > 1]


def find_groups(cases, paths, names):
    """For each varying path p and each combination of the other varying paths'
    values shared by at least two ok cases with different values of p: a Group,
    its cases ordered by the value of p."""
    ok = [c for c in cases if c.status == "ok"]
    varying = varying_paths(cases, paths)
    groups, stems = [], set()
    for p in varying:
        others = [q for q in varying if q != p]
        buckets = {}
        for c in ok:
            buckets.setdefault(tuple(value_key(c.overrides.get(q)) for q in others), []).append(c)
        for key in sorted(buckets):
            members = buckets[key]
            if len({value_key(c.overrides.get(p)) for c in members}) < 2:
                continue
            members = sorted(members, key=lambda c: value_key(c.overrides.get(p)))
            held = [(q, display_value(members[0].overrides.get(q))) for q in others]
            stem = "group_" + names[p].slug
            if held:
                stem += "_at_" + "_".join(names[q].tag + sanitize(v) for q, v in held)
            base, k = stem, 2
            while stem in stems:
                stem, k = f"{base}_{k}", k + 1
            stems.add(stem)
            title = f"{names[p].label} varies"
            if held:
                title += ", at " + ", ".join(f"{names[q].label} = {v}" for q, v in held)
            groups.append(Group(p, held, members, stem, title))
    return groups


def group_labels(group):
    """Legend labels: the value of the varying path, with the case name when two
    cases share it."""
    values = [display_value(c.overrides.get(group.path)) for c in group.cases]
    return [v if values.count(v) == 1 else f"{v} ({c.name})"
            for v, c in zip(values, group.cases)]


def case_colours(n):
    if n <= 10:
        return [plt.get_cmap("tab10")(i) for i in range(n)]
    return [plt.get_cmap("viridis")(i / (n - 1)) for i in range(n)]


def plot_group(out_dir, group, names):
    """One PNG per GROUP_FIGURES quantity, the group's cases overlaid, legend by
    the varying value. Returns {quantity: path}."""
    labels = group_labels(group)
    colours = case_colours(len(group.cases))
    written = {}
    for figspec in GROUP_FIGURES:
        panel = figspec.panels[0]
        s = panel.series[0]
        members = [(c, label, colour) for c, label, colour in zip(group.cases, labels, colours)
                   if c.ts is not None and s.column in c.ts]
        if not members:
            print(f"plot: warning: {group.stem}: no case has column {s.column}; "
                  f"{figspec.name} not drawn", file=sys.stderr)
            continue
        fig, ax = plt.subplots(figsize=(9, 5.4))
        for c, label, colour in members:
            ax.plot(c.ts["t_s"], c.ts[s.column] * s.scale, color=colour, linewidth=1.3,
                    label=label)
            for key, _, style in EVENTS:
                te = event_time(c.summary, key)
                if te is not None:
                    ax.axvline(te, color=colour, linestyle=style, linewidth=0.8, alpha=0.6)
        handles = [Line2D([], [], color=colour, linewidth=1.3, label=label)
                   for _, label, colour in members]
        handles += [Line2D([], [], color="grey", linestyle=style, linewidth=0.8, label=label)
                    for _, label, style in EVENTS]
        ax.legend(handles=handles, loc="best", fontsize=8, ncol=2,
                  title=names[group.path].label, title_fontsize=8)
        finish_axes(ax, panel, last=True)
        ax.set_title(group.title, fontsize=10)
        fig.suptitle(figspec.title)
        fig.tight_layout()
        path = os.path.join(out_dir, f"{group.stem}_{figspec.name}.png")
        save(fig, path)
        written[figspec.name] = path
    return written


def remove_stale_groups(out_dir, written):
    """Group PNGs left by an earlier rendering whose groups no longer exist."""
    keep = {os.path.basename(p) for p in written}
    for f in os.listdir(out_dir):
        if f.startswith("group_") and f.endswith(".png") and f not in keep:
            os.remove(os.path.join(out_dir, f))


def group_cell(summary, key, scale, fmt):
    v = summary.get(key)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        return "—"
    return format(v * scale, fmt)


def write_summary_md(run_dir, cases, paths=(), keys=None, groups=(), group_files=None,
                     names=None, source="the case folders"):
    """plots/summary.md: failed cases, a row per case (overrides, summary keys),
    then a table of key results per group. keys None: every key of the cases,
    the contract's first."""
    group_files = group_files or {}
    names = names or override_names(paths)
    if keys is None:
        keys = [k for k in SUMMARY_KEYS if any(k in c.summary for c in cases)]
        for c in cases:
            keys += [k for k in c.summary if k not in keys]
    ok = [c for c in cases if c.status == "ok"]
    failed = [c for c in cases if c.status != "ok"]
    varying = set(varying_paths(cases, paths))
    lines = [f"# Sweep summary: {len(cases)} cases ({len(ok)} ok, {len(failed)} failed)", "",
             f"Read from {source}."]
    fixed = [p for p in paths if p not in varying and ok]
    if fixed:
        lines += ["", "The same in every ok case: " + ", ".join(
            f"`{p}` = {md_text(display_value(ok[0].overrides.get(p)))}" for p in fixed) + "."]
    unplotted = [c.name for c in ok if c.ts is None]
    if unplotted:
        lines += ["", "Ok but without timeseries.csv, so not plotted: " +
                  ", ".join(md_text(n) for n in unplotted) + "."]
    if failed:
        lines += ["", "## Failed cases (left out of the plots)", "",
                  "| case | message |", "|---|---|"]
        lines += [f"| {md_text(c.name)} | {md_text(c.message) or '—'} |" for c in failed]
    lines += ["", "## Cases", "",
              "| " + " | ".join(["case", "status"] + [f"`{p}`" for p in paths] + keys) + " |",
              "|" + "---|" * (2 + len(paths) + len(keys))]
    for c in cases:
        cells = [md_text(c.name), c.status]
        cells += [md_text(c.overrides.get(p, "")) or "—" for p in paths]
        cells += [format_value(c.summary.get(k)) for k in keys]
        lines.append("| " + " | ".join(cells) + " |")
    if groups:
        lines += ["", "## Groups"]
    for g in groups:
        files = group_files.get(g.stem, {})
        lines += ["", f"### {md_text(g.title)}", ""]
        if files:
            lines += [f"Figures `{g.stem}_<quantity>.png`, quantity: " +
                      ", ".join(files) + ".", ""]
        lines += ["| " + " | ".join([md_text(names[g.path].label), "case"] +
                                    [h for _, h, _, _ in GROUP_KEYS]) + " |",
                  "|" + "---|" * (2 + len(GROUP_KEYS))]
        for c in g.cases:
            lines.append("| " + " | ".join(
                [md_text(display_value(c.overrides.get(g.path))), md_text(c.name)] +
                [group_cell(c.summary, k, sc, fmt) for k, _, sc, fmt in GROUP_KEYS]) + " |")
    path = os.path.join(run_dir, "plots", "summary.md")
    tmp = os.path.join(os.path.dirname(path), ".summary.md.tmp")
    with open(tmp, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, path)
    return path


# The keys a Monte Carlo study's figures show besides its limits' keys.
MC_KEYS = ["max_nlg_force_N", "max_mlg_force_N", "release_load_N", "min_pitch_deg_first_1s",
           "sink_off_bow_m", "end_speed_mps"]


def mc_number(text):
    """An override as summary.csv writes it ('20123.4 kg'): its number, or None."""
    m = _NUMBER.fullmatch(text or "")
    return float(m.group(1)) if m else None


def mc_unit(text):
    m = _NUMBER.fullmatch(text or "")
    return "".join(m.group(2).split()) if m else ""


def plot_monte_carlo(run_dir, cases, statistics):
    """The histograms and scatter plots of a Monte Carlo sweep."""
    out_dir = os.path.join(run_dir, "plots")
    ok = [c for c in cases if c.status == "ok"]
    limits = statistics.get("limits", [])
    keys = []
    for k in [l["metric"] for l in limits] + MC_KEYS:
        if k not in keys and any(isinstance(c.summary.get(k), (int, float)) for c in ok):
            keys.append(k)
    keys = keys[:6]
    varied = [v["path"] for v in statistics.get("varied", [])]
    written = []
    if not keys or not ok:
        return written
    columns = min(3, len(keys))
    rows = (len(keys) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, squeeze=False, figsize=(4.2 * columns, 3.4 * rows))
    for i, k in enumerate(keys):
        ax = axes[i // columns][i % columns]
        values = [c.summary[k] for c in ok if isinstance(c.summary.get(k), (int, float))]
        ax.hist(values, bins=max(5, min(40, int(math.sqrt(len(values))) + 1)), color="#4878a8", alpha=0.85)
        title = k
        for l in limits:
            if l["metric"] != k:
                continue
            for bound in ("lower", "upper"):
                if l.get(bound) is not None:
                    ax.axvline(l[bound], color="red", linewidth=1.5)
            if l.get("probability") is not None:
                lo, hi = l["wilson95"]
                title += f"\nP(exceed) = {l['probability']:.3g} [{lo:.3g}, {hi:.3g}]"
        ax.set_title(title, fontsize=9)
        ax.set_ylabel("cases")
        ax.grid(True, alpha=0.3)
    for j in range(len(keys), rows * columns):
        axes[j // columns][j % columns].axis("off")
    fig.suptitle(f"Monte Carlo: {len(ok)} cases", fontsize=11)
    fig.tight_layout()
    path = os.path.join(out_dir, "mc_histograms.png")
    save(fig, path)
    written.append(path)

    if varied:
        fig, axes = plt.subplots(len(keys), len(varied), squeeze=False,
                                 figsize=(3.4 * len(varied), 2.8 * len(keys)))
        rho = statistics.get("spearman", {})
        for i, k in enumerate(keys):
            for j, p in enumerate(varied):
                ax = axes[i][j]
                pairs = [(mc_number(c.overrides.get(p)), c.summary.get(k)) for c in ok]
                pairs = [(x, y) for x, y in pairs if x is not None and isinstance(y, (int, float))]
                ax.scatter([x for x, _ in pairs], [y for _, y in pairs], s=8, color="#4878a8")
                r = rho.get(p, {}).get(k)
                ax.set_title(f"rho = {r:+.2f}" if isinstance(r, (int, float)) else "rho: -", fontsize=8)
                unit = next((mc_unit(c.overrides.get(p)) for c in ok if c.overrides.get(p)), "")
                if i == len(keys) - 1:
                    ax.set_xlabel(f"{p} [{unit}]" if unit else p, fontsize=8)
                if j == 0:
                    ax.set_ylabel(k, fontsize=8)
                for l in limits:
                    if l["metric"] == k:
                        for bound in ("lower", "upper"):
                            if l.get(bound) is not None:
                                ax.axhline(l[bound], color="red", linewidth=1)
                ax.tick_params(labelsize=7)
                ax.grid(True, alpha=0.3)
        fig.tight_layout()
        path = os.path.join(out_dir, "mc_scatter.png")
        save(fig, path)
        written.append(path)
    return written


def plot_envelope(run_dir):
    """plots/envelope.png of an envelope folder; returns the paths written."""
    path = os.path.join(run_dir, "envelope.json")
    try:
        with open(path, encoding="utf-8") as f:
            env = json.load(f)
    except (OSError, ValueError) as e:
        raise InputError(f"{path}: cannot read: {e}")
    axis0, axis1 = env["axes"]
    unit = env["unit"]
    lines = {}
    for p in env["points"]:
        lines.setdefault(p[axis1], []).append(p)
    out_dir = os.path.join(run_dir, "plots")
    os.makedirs(out_dir, exist_ok=True)
    fig, ax = plt.subplots(figsize=(9, 6))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    top = env["to"]
    for c, (value, points) in enumerate(lines.items()):
        points = sorted(points, key=lambda p: value_key(p[axis0]))
        x = [mc_number(p[axis0]) for p in points]
        unit0 = mc_unit(points[0][axis0])
        low = [p["lowest"] for p in points]
        high = [p["highest"] if p["highest"] is not None else top for p in points]
        colour = colours[c % len(colours)]
        ax.plot(x, low, "-o", color=colour, label=f"lowest, {axis1} = {value}")
        if any(p["highest"] is not None for p in points):
            ax.plot(x, high, "--s", color=colour, label=f"highest, {axis1} = {value}")
        ax.fill_between(x, env["from"], low, color=colour, alpha=0.08)
        ax.fill_between(x, high, top, color=colour, alpha=0.08)
        for xi, p in zip(x, points):
            if p.get("end_speed_limited_by", "setting") != "setting":
                ax.plot([xi], [p["lowest"]], "x", color="black", markersize=9)
    ax.set_xlabel(f"{axis0} [{unit0}]" if unit0 else axis0)
    ax.set_ylabel(f"{env['speed_path']} [{unit}]")
    limits = ", ".join(f"{l['metric']} {'<= ' + format(l['upper'], 'g') if l['upper'] is not None else ''}"
                       f"{' >= ' + format(l['lower'], 'g') if l['lower'] is not None else ''} {l['unit']}"
                       for l in env["limits"])
    ax.set_title(f"Launch envelope: the settings between the lines meet {limits}\n"
                 f"(shaded: infeasible; x: the motor's power or voltage limit set the end speed)", fontsize=9)
    ax.set_ylim(env["from"], top)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    png = os.path.join(out_dir, "envelope.png")
    save(fig, png)
    return [png]


def render_sweep(run_dir):
    """Reads a sweep folder and writes its plots and summary.md; returns the paths."""
    if os.path.isfile(os.path.join(run_dir, "envelope.json")):
        return plot_envelope(run_dir)
    csv_path = os.path.join(run_dir, "summary.csv")
    cases_dir = os.path.join(run_dir, "cases")
    statistics_path = os.path.join(run_dir, "statistics.json")
    if os.path.isfile(statistics_path) and os.path.isfile(csv_path):
        try:
            with open(statistics_path, encoding="utf-8") as f:
                statistics = json.load(f)
        except (OSError, ValueError) as e:
            raise InputError(f"{statistics_path}: cannot read: {e}")
        # The time series of hundreds of cases are not read: the figures
        # are of their summaries.
        cases, paths, keys = read_sweep_csv(csv_path, cases_dir, with_series=False)
        os.makedirs(os.path.join(run_dir, "plots"), exist_ok=True)
        written = plot_monte_carlo(run_dir, cases, statistics)
        written.append(write_summary_md(run_dir, cases, paths, keys, (), {}, override_names(paths),
                                        "summary.csv (a Monte Carlo study: statistics.md has its statistics)"))
        return written
    if os.path.isfile(csv_path):
        cases, paths, keys = read_sweep_csv(csv_path, cases_dir)
        source = "summary.csv"
    else:
        cases, paths, keys = read_sweep_folders(run_dir, cases_dir), [], None
        source = "the case folders (no summary.csv)"
    failed = [c.name for c in cases if c.status != "ok"]
    if failed:
        print(f"plot: note: {len(failed)} failed case(s) left out of the plots: "
              f"{', '.join(failed)}", file=sys.stderr)
    out_dir = os.path.join(run_dir, "plots")
    os.makedirs(out_dir, exist_ok=True)
    plotted = [c for c in cases if c.status == "ok" and c.ts is not None]
    written = plot_sweep(run_dir, [(c.name, c.ts, c.summary) for c in plotted]) if plotted else []
    names = override_names(paths)
    groups = find_groups(cases, paths, names)
    group_files, group_paths = {}, []
    for g in groups:
        group_files[g.stem] = plot_group(out_dir, g, names)
        group_paths += group_files[g.stem].values()
    remove_stale_groups(out_dir, group_paths)
    written += group_paths
    written.append(write_summary_md(run_dir, cases, paths, keys, groups, group_files, names,
                                    source))
    return written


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
            written = render_sweep(run_dir)
    except InputError as e:
        print(f"plot: error: {e}", file=sys.stderr)
        return 2
    print(f"plot: wrote {len(written)} file(s) to {os.path.join(run_dir, 'plots')}",
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
