#!/usr/bin/env python3
"""Checks scripts/compare_fidelity.py on sweep folders made with build/catapult:
two cases (35 and 40 deg, reduced fidelity, 0.6 s each) against themselves (they
agree: exit 0), against the same cases with a slower catapult force rise (the
release comes tens of ms later: exit 1, the release marked), and against a sweep
of other cases (exit 2), with --out writing the table.

    python3 tests/test_compare_fidelity.py

CATAPULT_BIN names the catapult binary (default build/catapult). Standard
library only. Exits 1 on any failure, after printing each.
"""
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCRIPT = os.path.join(ROOT, "scripts", "compare_fidelity.py")
MODEL = os.path.join(ROOT, "data", "models", "uav20t.xml")
CATAPULT = os.environ.get("CATAPULT_BIN", os.path.join(ROOT, "build", "catapult"))
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def study(path, cases, extra=""):
    with open(path, "w") as f:
        f.write(f'<?xml version="1.0"?>\n<study model="{MODEL}" fidelity="reduced">\n'
                '  <set path="simulation@t_end" value="0.6 s"/>\n')
        for name, angle in cases:
            f.write(f'  <case name="{name}">\n    <set path="launch_bar@angle" value="{angle}"/>\n{extra}  </case>\n')
        f.write("</study>\n")


def sweep(tmp, name, cases, extra=""):
    s = os.path.join(tmp, name + ".xml")
    study(s, cases, extra)
    out = os.path.join(tmp, name)
    subprocess.run([CATAPULT, "sweep", s, "--out", out, "--jobs", "2", "--quiet"], check=True)
    return out


def compare(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


with tempfile.TemporaryDirectory() as tmp:
    cases = [("a35", "35 deg"), ("b40", "40 deg")]
    a = sweep(tmp, "a", cases)
    b = sweep(tmp, "b", cases, '    <set path="catapult/profile@rise_time" value="0.3 s"/>\n')
    c = sweep(tmp, "c", [("other", "35 deg")])

    r = compare(a, a, "--out", os.path.join(tmp, "same.md"))
    check(r.returncode == 0, f"a sweep against itself agrees (exit {r.returncode}): {r.stdout}{r.stderr}")
    check("2 of 2 cases agree" in r.stdout, "the verdict line counts both cases")
    check(r.stdout.count("| yes |") == 2, "both rows agree")
    with open(os.path.join(tmp, "same.md")) as f:
        check(f.read() == r.stdout, "--out writes the printed table")

    r = compare(a, b)
    check(r.returncode == 1, f"a later release disagrees (exit {r.returncode}): {r.stderr}")
    check("0 of 2 cases agree" in r.stdout, "neither case agrees")
    rows = [line for line in r.stdout.splitlines() if line.startswith("| a35") or line.startswith("| b40")]
    check(len(rows) == 2, "a row per case")
    for row in rows:
        cells = [x.strip() for x in row.strip("|").split("|")]
        # case, settings, then (reduced, full, delta) per metric: the release is the second metric.
        release_delta = cells[2 + 3 + 2]
        check(release_delta.endswith("ms ✗"), f"the release is marked: {release_delta}")

    r = compare(a, c)
    check(r.returncode == 2, f"sweeps of other cases are bad input (exit {r.returncode})")
    check("different cases" in r.stderr, f"and the message says so: {r.stderr}")
    r = compare(a, os.path.join(tmp, "nowhere"))
    check(r.returncode == 2 and "summary.csv" in r.stderr, f"a folder without summary.csv: exit 2 ({r.stderr})")

sys.exit(1 if failures else 0)
