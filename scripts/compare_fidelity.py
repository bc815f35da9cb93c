#!/usr/bin/env python3
"""The same study at both fidelities, side by side.

    compare_fidelity.py REDUCED_SWEEP_DIR FULL_SWEEP_DIR [--out FILE]

Reads the summary.csv of two sweep folders of the same study (written by
`catapult sweep STUDY` and `catapult sweep STUDY --fidelity full`) and prints a
Markdown table, a row per case with both fidelities' end speed, release time,
peak nose and main gear loads and largest pitch rate after the stroke end, the
differences, and whether they are within the agreement bounds (the gear loads
are the peaks of their 10 ms means, max_nlg_force_10ms_N and max_mlg_force_10ms_N:
the FE tyres' deck contact chatters, see the README):

    end speed within 1 %, release time within 2 ms, peak NLG and MLG loads and
    the pitch rate after stroke end within 10 % (of the full-fidelity value).

A case that failed at either fidelity is listed with its message; a quantity
neither run reached (the stroke end of a short run) is left out of the verdict. With --out
the table is also written to FILE (atomically: a temporary file renamed).

Exit status: 0 every case agrees, 1 a case failed or disagrees, 2 bad input
(a folder without a readable summary.csv, or the two hold different cases).
Standard library only.
"""
import csv
import os
import sys
import tempfile

# (summary key, column title, unit scale, unit, bound kind, bound)
METRICS = [
    ("end_speed_mps", "end speed", 1.0, "m/s", "rel", 0.01),
    ("release_time_s", "release", 1e3, "ms", "abs", 2e-3),
    ("max_nlg_force_10ms_N", "peak NLG", 1e-3, "kN", "rel", 0.10),
    ("max_mlg_force_10ms_N", "peak MLG", 1e-3, "kN", "rel", 0.10),
    ("max_pitch_rate_dps_after_stroke_end", "pitch rate after stroke end", 1.0, "deg/s", "rel", 0.10),
]


def fail(msg):
    print(f"compare_fidelity.py: {msg}", file=sys.stderr)
    sys.exit(2)


def read_sweep(folder):
    path = os.path.join(folder, "summary.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if not rows or "case" not in rows[0]:
        fail(f"{path}: no case rows (not a sweep's summary.csv)")
    return {r["case"]: r for r in rows}


def number(row, key):
    try:
        return float(row.get(key, ""))
    except ValueError:
        return None


def within(kind, bound, reduced, full):
    if reduced is None and full is None:
        return True, "—"  # neither run got there (a run shorter than the stroke)
    if reduced is None or full is None:
        return False, "n/a"
    d = reduced - full
    if kind == "abs":
        return abs(d) <= bound, f"{d * 1e3:+.1f} ms"
    if full == 0:
        return abs(d) == 0, f"{d:+.3g}"
    return abs(d / full) <= bound, f"{100 * d / full:+.1f} %"


def overrides(row):
    return ", ".join(f"{k.split('@')[-1]} {v}" for k, v in row.items()
                     if "@" in k and not k.startswith("simulation@"))


def table(reduced, full):
    head = ["case", "settings"]
    for _, title, _, unit, _, _ in METRICS:
        head += [f"{title} reduced ({unit})", f"full ({unit})", "Δ"]
    head.append("agree")
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    agreeing, failed = 0, []
    for name, r in reduced.items():
        f = full[name]
        bad = [x for x, row in (("reduced", r), ("full", f)) if row.get("status") != "ok"]
        if bad:
            failed.append(f"- {name}: " + "; ".join(
                f"{x} {(r if x == 'reduced' else f).get('message', '')}" for x in bad))
        cells, ok_all = [name, overrides(r)], not bad
        for key, _, scale, _, kind, bound in METRICS:
            a, b = number(r, key), number(f, key)
            ok, d = within(kind, bound, a, b)
            ok_all = ok_all and ok
            cells += ["—" if a is None else f"{a * scale:.{1 if scale != 1 else 2}f}",
                      "—" if b is None else f"{b * scale:.{1 if scale != 1 else 2}f}",
                      d + ("" if ok else " ✗")]
        cells.append("yes" if ok_all else "no")
        agreeing += ok_all
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    lines.append(f"{agreeing} of {len(reduced)} cases agree (end speed 1 %, release 2 ms, "
                 "peak loads and pitch rate 10 %).")
    if failed:
        lines += ["", "Failed runs:"] + failed
    return "\n".join(lines) + "\n", agreeing == len(reduced)


def write_atomically(path, text):
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".compare_fidelity.")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main(argv):
    args = [a for a in argv if a != "--out"]
    out = None
    if "--out" in argv:
        i = argv.index("--out")
        if i + 1 >= len(argv):
            fail("--out needs a file name")
        out = argv[i + 1]
        args = argv[:i] + argv[i + 2:]
    if len(args) != 2:
        fail("usage: compare_fidelity.py REDUCED_SWEEP_DIR FULL_SWEEP_DIR [--out FILE]")
    reduced, full = read_sweep(args[0]), read_sweep(args[1])
    if set(reduced) != set(full):
        fail("the two sweeps hold different cases: " + ", ".join(sorted(set(reduced) ^ set(full))))
    text, agree = table(reduced, full)
    sys.stdout.write(text)
    if out:
        write_atomically(out, text)
    return 0 if agree else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
