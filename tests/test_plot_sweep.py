#!/usr/bin/env python3
"""Checks scripts/plot.py on sweep folders: a Table-2-like sweep (the seed
paper's eight cases, reduced fidelity, 1 s each, made with build/catapult) with
a failed case, the same without summary.csv, a run folder, and bad input.

    python3 tests/test_plot_sweep.py

Runs plot.py with a Python that has matplotlib and numpy (CATAPULT_PYTHON,
this one, or /usr/bin/python3); CATAPULT_BIN names the catapult binary
(default build/catapult). Exits 1 on any failure, after printing each.
"""
import csv
import importlib.util
import json
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLOT = os.path.join(ROOT, "scripts", "plot.py")
MODEL = os.path.join(ROOT, "data", "models", "uav20t.xml")
CATAPULT = os.environ.get("CATAPULT_BIN", os.path.join(ROOT, "build", "catapult"))

ANGLE, EPS, TEND = ("launch_bar@angle", "holdback/release_element@fracture_strain",
                    "simulation@t_end")
# Table 2 of the seed paper: case, launch bar angle, fracture strain ε_m.
TABLE2 = [("case1", "35 deg", "0.30"), ("case2", "40 deg", "0.30"), ("case3", "45 deg", "0.30"),
          ("case4", "50 deg", "0.30"), ("case5", "40 deg", "0.28"), ("case6", "40 deg", "0.32"),
          ("case7", "45 deg", "0.28"), ("case8", "45 deg", "0.32")]
# A failed case; its message has a comma, quotes and a line break (RFC 4180 quoting).
FAILED = ("case9", "95 deg", "0.30",
          "model.xml:12: error: <launch_bar> attribute 'angle': 95 deg is not in\n"
          "[0, 90] deg, \"see the table\"")
# What plot.py must make of Table 2: each path varies at each combination of
# the other's values shared by two or more cases.
GROUP_STEMS = ["group_launch_bar_angle_at_eps0.28", "group_launch_bar_angle_at_eps0.30",
               "group_launch_bar_angle_at_eps0.32", "group_fracture_strain_at_angle40deg",
               "group_fracture_strain_at_angle45deg"]
QUANTITIES = ["acceleration", "climb_speed", "nlg_force", "mlg_force", "nlg_stroke",
              "mlg_stroke", "pitch", "pitch_rate"]
OVERLAYS = ["acceleration", "climb_speed", "nlg_force", "mlg_force", "strut_stroke", "pitch",
            "pitch_rate", "launch_forces", "speed_travel", "height_alpha"]
SUMMARY_KEYS = ["release_time_s", "stroke_end_time_s", "liftoff_time_s", "end_speed_mps",
                "max_nlg_force_N", "max_mlg_force_N", "min_pitch_deg_first_1s",
                "max_pitch_rate_dps_after_stroke_end", "fidelity"]

failures = []


def check(condition, what, got=None, expected=None):
    if not condition:
        detail = "" if got is None and expected is None else f": got {got!r}, expected {expected!r}"
        failures.append(what + detail)
        print(f"FAIL {what}{detail}", file=sys.stderr)


def has_plotting(python):
    try:
        return subprocess.run([python, "-c", "import matplotlib, numpy"],
                              capture_output=True).returncode == 0
    except OSError:
        return False


def ensure_plotting_python():
    """Re-runs this script under a Python that has matplotlib when this one has not."""
    if has_plotting(sys.executable):
        return
    for candidate in (os.environ.get("CATAPULT_PYTHON"), "/usr/bin/python3"):
        if candidate and os.path.realpath(candidate) != os.path.realpath(sys.executable) \
                and has_plotting(candidate):
            os.execv(candidate, [candidate] + sys.argv)
    sys.exit("test_plot_sweep: no Python with matplotlib and numpy (set CATAPULT_PYTHON)")


def plot(folder):
    r = subprocess.run([sys.executable, PLOT, folder], capture_output=True, text=True)
    return r.returncode, r.stderr


def load_plot_module():
    spec = importlib.util.spec_from_file_location("plot", PLOT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_grouping(p):
    """Pure logic, no data: value comparison, file-name pieces, the groups of Table 2."""
    check(p.value_key("40 deg") == p.value_key("40deg") == p.value_key(" 40.0  deg"),
          "'40 deg', '40deg' and '40.0 deg' are one value")
    check(p.value_key("0.3") == p.value_key("0.30"), "'0.3' and '0.30' are one value")
    check(p.value_key("5 deg") < p.value_key("40 deg"), "values order by number, not text")
    check(p.sanitize("40 deg") == "40deg", "sanitize('40 deg')", p.sanitize("40 deg"), "40deg")
    check(p.sanitize("a/b c*d") == "a_bc_d", "sanitize('a/b c*d')", p.sanitize("a/b c*d"), "a_bc_d")
    names = p.override_names(["nose/gear@x", "main/gear@x", "tyre@load"])
    check(names["nose/gear@x"].slug != names["main/gear@x"].slug,
          "clashing generic slugs are told apart", names["nose/gear@x"].slug)
    check(names["tyre@load"].slug == "tyre_load", "generic slug", names["tyre@load"].slug,
          "tyre_load")

    cases = [p.Case(n, "ok", "", {ANGLE: a, EPS: e, TEND: "1.0 s"}) for n, a, e in TABLE2]
    cases.append(p.Case(FAILED[0], "failed", FAILED[3], {ANGLE: FAILED[1], EPS: FAILED[2],
                                                         TEND: "1.0 s"}))
    paths = [ANGLE, EPS, TEND]
    check(p.varying_paths(cases, paths) == [ANGLE, EPS], "varying paths (t_end is fixed)",
          p.varying_paths(cases, paths), [ANGLE, EPS])
    groups = p.find_groups(cases, paths, p.override_names(paths))
    stems = [g.stem for g in groups]
    check(stems == GROUP_STEMS, "the groups of Table 2", stems, GROUP_STEMS)
    by_stem = {g.stem: g for g in groups}
    g = by_stem.get("group_launch_bar_angle_at_eps0.30")
    if g:
        check([c.name for c in g.cases] == ["case1", "case2", "case3", "case4"],
              "angle group at 0.30: its cases by angle", [c.name for c in g.cases])
        check(p.group_labels(g) == ["35 deg", "40 deg", "45 deg", "50 deg"],
              "angle group legend", p.group_labels(g))
    g = by_stem.get("group_fracture_strain_at_angle45deg")
    if g:
        check([c.name for c in g.cases] == ["case7", "case3", "case8"],
              "ε_m group at 45°: its cases by ε_m", [c.name for c in g.cases])
    # Two cases differing in both paths form no group; one varying path gives one group.
    two = [p.Case("a", "ok", "", {ANGLE: "35 deg", EPS: "0.28"}),
           p.Case("b", "ok", "", {ANGLE: "40 deg", EPS: "0.30"})]
    check(p.find_groups(two, [ANGLE, EPS], p.override_names([ANGLE, EPS])) == [],
          "cases differing in two paths form no group")
    one = [p.Case(n, "ok", "", {ANGLE: a}) for n, a in (("a", "35 deg"), ("b", "40 deg"))]
    stems = [g.stem for g in p.find_groups(one, [ANGLE], p.override_names([ANGLE]))]
    check(stems == ["group_launch_bar_angle"], "a single varying path", stems,
          ["group_launch_bar_angle"])


def make_sweep(folder):
    """The Table 2 cases run to 1 s, reduced fidelity, and summary.csv with a failed row."""
    for name, angle, eps in TABLE2:
        r = subprocess.run([CATAPULT, "run", MODEL, "--fidelity", "reduced", "--quiet",
                            "--set", f"{ANGLE}={angle.replace(' ', '')}", "--set", f"{EPS}={eps}",
                            "--set", f"{TEND}=1.0s",
                            "--out", os.path.join(folder, "cases", name)],
                           capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"test_plot_sweep: catapult run for {name} failed ({r.returncode}):\n"
                     f"{r.stderr}")
    with open(os.path.join(folder, "summary.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\r\n")
        w.writerow(["case", "status", "message", ANGLE, EPS, TEND] + SUMMARY_KEYS)
        for name, angle, eps in TABLE2:
            with open(os.path.join(folder, "cases", name, "summary.json")) as s:
                summary = json.load(s)
            w.writerow([name, "ok", "", angle, eps, "1.0 s"] +
                       ["" if summary.get(k) is None else summary[k] for k in SUMMARY_KEYS])
        w.writerow([FAILED[0], "failed", FAILED[3], FAILED[1], FAILED[2], "1.0 s"] +
                   [""] * len(SUMMARY_KEYS))


def is_png(path):
    try:
        with open(path, "rb") as f:
            return f.read(8) == b"\x89PNG\r\n\x1a\n" and os.path.getsize(path) > 1000
    except OSError:
        return False


def read_md(folder):
    try:
        with open(os.path.join(folder, "plots", "summary.md"), encoding="utf-8") as f:
            return f.read()
    except OSError:
        return ""


def test_sweep(folder):
    rc, err = plot(folder)
    check(rc == 0, "plot.py on the sweep folder exits 0", rc, 0)
    plots = os.path.join(folder, "plots")
    for name in OVERLAYS:
        check(is_png(os.path.join(plots, name + ".png")), f"overlay {name}.png written")
    for stem in GROUP_STEMS:
        for q in QUANTITIES:
            check(is_png(os.path.join(plots, f"{stem}_{q}.png")), f"{stem}_{q}.png written")
    groups = sorted(f for f in os.listdir(plots) if f.startswith("group_"))
    check(len(groups) == len(GROUP_STEMS) * len(QUANTITIES), "no other group files",
          len(groups), len(GROUP_STEMS) * len(QUANTITIES))
    check("case9" in err, "stderr names the failed case", err)
    md = read_md(folder)
    for name, angle, eps in TABLE2:
        check(f"| {name} | ok | {angle} | {eps} | 1.0 s |" in md, f"summary.md row of {name}")
    check("| case9 | failed | 95 deg | 0.30 | 1.0 s |" in md, "summary.md row of the failed case")
    check("[0, 90] deg, \"see the table\"" in md, "summary.md has the failed case's message")
    check("## Failed cases" in md, "summary.md has a failed-case section")
    check(md.count("\n### ") == len(GROUP_STEMS), "summary.md: a section per group",
          md.count("\n### "), len(GROUP_STEMS))
    check("### launch bar angle φ varies, at fracture strain ε_m = 0.30" in md,
          "summary.md: the angle group at ε_m 0.30")
    check("### fracture strain ε_m varies, at launch bar angle φ = 45 deg" in md,
          "summary.md: the ε_m group at 45°")
    for header in ("release (s)", "max NLG force (kN)", "max MLG force (kN)",
                   "min pitch, first 1 s (deg)", "max pitch rate after stroke end (deg/s)",
                   "end speed (m/s)"):
        check(header in md, f"summary.md group tables have '{header}'")
    for row in ("| 35 deg | case1 | 0.3", "| 50 deg | case4 | 0.3", "| 0.28 | case7 | 0.3"):
        check(row in md, f"summary.md group row '{row}'")
    check("| case9 |" not in md.split("## Groups", 1)[-1], "the failed case is in no group")

    # Drop the ε_m cases but 0.30: the ε_m groups go, their old PNGs with them.
    with open(os.path.join(folder, "summary.csv"), newline="") as f:
        rows = list(csv.reader(f))
    with open(os.path.join(folder, "summary.csv"), "w", newline="") as f:
        csv.writer(f).writerows([rows[0]] + [r for r in rows[1:] if r[4] == "0.30"])
    rc, _ = plot(folder)
    check(rc == 0, "plot.py after the study shrank exits 0", rc, 0)
    groups = sorted({f.rsplit("_", 1)[0] for f in os.listdir(plots) if f.startswith("group_")
                     and f.endswith("_acceleration.png")})
    check(groups == ["group_launch_bar_angle"], "stale group PNGs removed", groups,
          ["group_launch_bar_angle"])


def test_without_csv(sweep, folder):
    """No summary.csv: the case folders; a failed.json folder is a failed case."""
    shutil.copytree(os.path.join(sweep, "cases"), os.path.join(folder, "cases"))
    os.makedirs(os.path.join(folder, "cases", "case9"))
    with open(os.path.join(folder, "cases", "case9", "failed.json"), "w") as f:
        json.dump({"message": "bad angle"}, f)
    os.makedirs(os.path.join(folder, "cases", "case10.partial"))
    rc, err = plot(folder)
    check(rc == 0, "plot.py without summary.csv exits 0", rc, 0)
    plots = os.path.join(folder, "plots")
    for name in OVERLAYS:
        check(is_png(os.path.join(plots, name + ".png")), f"no csv: overlay {name}.png written")
    check(not any(f.startswith("group_") for f in os.listdir(plots)),
          "no csv: no overrides known, so no groups")
    md = read_md(folder)
    for name, _, _ in TABLE2:
        check(f"| {name} | ok |" in md, f"no csv: summary.md row of {name}")
    check("| case9 | bad angle |" in md, "no csv: the failed.json case and its message")
    check("case10" not in md, "no csv: a .partial folder is not a case")


def test_run_folder(sweep):
    run = os.path.join(sweep, "cases", "case1")
    rc, _ = plot(run)
    check(rc == 0, "plot.py on a run folder exits 0", rc, 0)
    for name in OVERLAYS:
        check(is_png(os.path.join(run, "plots", name + ".png")), f"run folder: {name}.png")
    check(not os.path.exists(os.path.join(run, "plots", "summary.md")),
          "run folder: no summary.md")


def test_python_without_matplotlib(sweep, tmp):
    """plot.py under a Python that cannot import matplotlib (here this one
    with -S, no site packages: as a pyenv shim or a bare virtual environment
    first on PATH) runs itself again under one that can; with none to be
    found it says what to install and exits 2."""
    run = os.path.join(tmp, "bare_python_run")
    shutil.copytree(os.path.join(sweep, "cases", "case1"), run)
    shutil.rmtree(os.path.join(run, "plots"), ignore_errors=True)
    bare = [sys.executable, "-S"]
    probe = subprocess.run(bare + ["-c", "import matplotlib"], capture_output=True)
    check(probe.returncode != 0, "python -S cannot import matplotlib (else this test shows nothing)")
    r = subprocess.run(bare + [PLOT, run], capture_output=True, text=True)
    check(r.returncode == 0, "plot.py under a Python without matplotlib finds another", r.returncode, 0)
    check(is_png(os.path.join(run, "plots", "pitch.png")), "and draws the run", r.stderr.strip())
    env = dict(os.environ, CATAPULT_PLOT_RELAUNCHED="1")  # as if none had been found
    r = subprocess.run(bare + [PLOT, run], capture_output=True, text=True, env=env)
    check(r.returncode == 2, "no Python with matplotlib: exit status", r.returncode, 2)
    check("apt-get install python3-matplotlib python3-numpy" in r.stderr, "and says what to install",
          r.stderr.strip())


def test_bad_input(sweep, tmp):
    def bad(name, csv_text, fragment):
        folder = os.path.join(tmp, name)
        os.makedirs(folder)
        with open(os.path.join(folder, "summary.csv"), "w", newline="") as f:
            f.write(csv_text)
        rc, err = plot(folder)
        check(rc == 2, f"{name}: exit status", rc, 2)
        check(fragment in err, f"{name}: the message says '{fragment}'", err.strip())

    header = f"case,status,message,{ANGLE},release_time_s\r\n"
    bad("bad_status", header + "a,ok,,35 deg,0.3\r\nb,crashed,,40 deg,\r\n",
        "summary.csv:3: case 'b': status 'crashed' is not 'ok' or 'failed'")
    bad("bad_fields", header + "a,ok,,35 deg\r\n", "summary.csv:2: 4 fields, the header has 5")
    bad("bad_header", "name,status,message\r\n", "no column(s) 'case'")
    bad("no_rows", header, "no case rows")
    bad("bad_name", header + "../x,ok,,35 deg,0.3\r\n", "is not a folder name")
    empty = os.path.join(tmp, "empty")
    os.makedirs(empty)
    rc, err = plot(empty)
    check(rc == 2, "empty folder: exit status", rc, 2)
    check("neither a run folder" in err, "empty folder: the message", err.strip())


def test_monte_carlo(tmp):
    """A Monte Carlo sweep (6 samples, 0.6 s): its histograms and scatter plots."""
    study = os.path.join(tmp, "mc.xml")
    with open(study, "w", encoding="utf-8") as f:
        f.write(f'<?xml version="1.0"?>\n<study model="{MODEL}" fidelity="reduced">\n'
                '  <set path="simulation@t_end" value="0.6 s"/>\n'
                '  <monte_carlo samples="6" seed="2">\n'
                '    <vary path="aircraft@mass" distribution="normal" sigma="2 %"/>\n'
                '    <vary path="holdback/release_element@ultimate" distribution="normal" sigma="3 %"/>\n'
                '    <limit metric="release_load_N" upper="185 kN" reason="a test"/>\n'
                '  </monte_carlo>\n</study>\n')
    out = os.path.join(tmp, "mc")
    r = subprocess.run([CATAPULT, "sweep", study, "--quiet", "--jobs", "2", "--out", out],
                       capture_output=True, text=True)
    check(r.returncode == 0, "monte carlo sweep ran", r.returncode, r.stderr)
    rc, err = plot(out)
    check(rc == 0, "monte carlo: exit status", rc, err)
    for name in ("mc_histograms.png", "mc_scatter.png"):
        check(is_png(os.path.join(out, "plots", name)), f"monte carlo: {name} written")
    check(not os.path.exists(os.path.join(out, "plots", "pitch.png")),
          "monte carlo: no overlay of every case's time series")
    check("Monte Carlo" in read_md(out), "monte carlo: summary.md says what the statistics are")


def test_envelope(tmp):
    """A launch envelope of 2 x 2 points: its chart."""
    study = os.path.join(tmp, "env.xml")
    with open(study, "w", encoding="utf-8") as f:
        f.write(f'<?xml version="1.0"?>\n<study model="{MODEL}" fidelity="reduced">\n'
                '  <set path="simulation@t_end" value="7 s"/>\n'
                '  <set path="simulation@output_interval" value="5 ms"/>\n'
                '  <envelope from="40 m/s" to="90 m/s" tolerance="0.5 m/s" scan="4" verify="none">\n'
                '    <axis path="aircraft@mass" values="16 t; 24 t"/>\n'
                '    <axis path="deck@wind_over_deck" values="0 kn; 30 kn"/>\n'
                '    <limit metric="sink_off_bow_m" upper="3 m"/>\n'
                '  </envelope>\n</study>\n')
    out = os.path.join(tmp, "env")
    r = subprocess.run([CATAPULT, "sweep", study, "--quiet", "--jobs", "2", "--out", out],
                       capture_output=True, text=True)
    check(r.returncode == 0, "envelope ran", r.returncode, r.stderr)
    rc, err = plot(out)
    check(rc == 0, "envelope: exit status", rc, err)
    check(is_png(os.path.join(out, "plots", "envelope.png")), "envelope: envelope.png written")


def main():
    ensure_plotting_python()
    if not os.access(CATAPULT, os.X_OK):
        sys.exit(f"test_plot_sweep: {CATAPULT} not found: build it first (or set CATAPULT_BIN)")
    test_grouping(load_plot_module())
    tmp = tempfile.mkdtemp(prefix="test_plot_sweep.")
    try:
        sweep = os.path.join(tmp, "sweep")
        make_sweep(sweep)
        test_run_folder(sweep)
        test_without_csv(sweep, os.path.join(tmp, "nocsv"))
        test_bad_input(sweep, tmp)
        test_python_without_matplotlib(sweep, tmp)
        test_sweep(sweep)
        test_monte_carlo(tmp)
        test_envelope(tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if failures:
        print(f"test_plot_sweep: {len(failures)} failure(s)", file=sys.stderr)
        return 1
    print("test_plot_sweep: all checks passed", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
