#!/usr/bin/env bash
# Times the default reduced-fidelity launch as a whole process (start-up,
# model reading, assembly, the run, the outputs): 5 runs, min and median wall
# time, then the run's own figures from summary.json and the rates derived
# from them. Extra arguments go to `catapult run`. Then a sweep (Table 2),
# the ready optimisation (pitch_rate.xml), the ready Monte Carlo study
# (release_scatter.xml) and launch envelope (launch_bulletin.xml), the FE kernels'
# Google Benchmarks (ns per element per evaluation), and with
# CATAPULT_BENCH_FULL=1 one full-fidelity launch with its FE/Simbody split
# (CATAPULT_BENCH_FULL_T_END=T: only up to T seconds).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
catapult_install_packages
build
catapult_find_python

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

"$CATAPULT_PYTHON" - "$tmp" "$@" <<'PY'
import json
import math
import os
import statistics
import subprocess
import sys
import time

REPEATS = 5
tmp = sys.argv[1]
extra = sys.argv[2:]
model = "data/models/uav20t.xml"

times = []
out = None
for i in range(REPEATS):
    out = os.path.join(tmp, f"run{i + 1}")
    cmd = ["build/catapult", "run", model, "--fidelity", "reduced", "--quiet",
           "--out", out] + extra
    t0 = time.perf_counter()
    rc = subprocess.call(cmd)
    dt = time.perf_counter() - t0
    if rc != 0:
        print(f"bench: run {i + 1} failed with exit status {rc}", file=sys.stderr)
        sys.exit(rc)
    times.append(dt)
    print(f"run {i + 1}: {dt:.3f} s", flush=True)

t_min = min(times)
t_med = statistics.median(times)
print()
print(f"process wall time over {REPEATS} runs: min {t_min:.3f} s, median {t_med:.3f} s")

summary = {}
path = os.path.join(out, "summary.json")
try:
    with open(path) as f:
        summary = json.load(f)
except (OSError, ValueError) as e:
    print(f"bench: cannot read {path}: {e}", file=sys.stderr)


def number(key):
    v = summary.get(key)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        return None
    return float(v)


def show(v, fmt="{:.6g}"):
    return "n/a" if v is None else fmt.format(v)


def ratio(a, b):
    return None if a is None or b is None or b == 0 else a / b


print()
print(f"machine: {summary.get('cpu', 'unknown')}; FE kernels ran on SIMD target {summary.get('simd_target', 'unknown')}")
print("from summary.json of the last run:")
for key in ("wall_time_s", "steps", "realizations", "simulated_time_s"):
    print(f"  {key:<18} {show(number(key))}")

wall = number("wall_time_s")
steps = number("steps")
real = number("realizations")
sim = number("simulated_time_s")
print()
print("derived:")
print(f"  steps per simulated second         {show(ratio(steps, sim))}")
print(f"  realizations per simulated second  {show(ratio(real, sim))}")
print(f"  real-time factor (sim / run wall)  {show(ratio(sim, wall))}")
print(f"  real-time factor (sim / median process wall)  {show(ratio(sim, t_med))}")
PY

# The FE kernels (Google Benchmark): ns per element (quad) per evaluation.
# A sweep: the seed's Table 2 at reduced fidelity (12 cases of 3.8 s) on one
# job and on two, and on two MPI ranks when the build has MPI: the best of 3
# wall times each, parallel efficiency T1/(2*T2), and the MPI overhead per
# case against a case's own run time (the launcher's and MPI_Init's start-up,
# timed apart on a study of two 1 ms cases, left out: it is once per sweep).
# The ranks run unbound (--bind-to none): rank 0 runs a case beside its
# dispatcher, and bound to one core the cases ran 7 % slower.
sweep_study="data/studies/table2.xml"
best_time() {  # the shortest wall time of 3 runs of: "$@" (its --out folder replaced each time)
    local best="" t0 t1 k
    for k in 1 2 3; do
        rm -rf "$tmp/sweep_run"
        t0=$(date +%s.%N)
        "$@" --out "$tmp/sweep_run" >/dev/null 2>&1
        t1=$(date +%s.%N)
        best=$("$CATAPULT_PYTHON" -c "b='$best'; t=$t1-$t0; print(t if not b else min(float(b), t))")
    done
    echo "$best"
}
echo
echo "sweep of $sweep_study (reduced fidelity):"
t1=$(best_time build/catapult sweep "$sweep_study" --fidelity reduced --quiet --jobs 1)
cp "$tmp/sweep_run/summary.csv" "$tmp/sweep1.csv"
t2=$(best_time build/catapult sweep "$sweep_study" --fidelity reduced --quiet --jobs 2)
"$CATAPULT_PYTHON" - "$tmp/sweep1.csv" "$t1" "$t2" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
t1, t2 = float(sys.argv[2]), float(sys.argv[3])
case = sum(float(r["wall_time_s"]) for r in rows) / len(rows)
print(f"  {len(rows)} cases, {case:.3f} s per case (its own wall time)")
print(f"  1 job {t1:.2f} s, 2 jobs {t2:.2f} s: parallel efficiency {t1 / (2 * t2) * 100:.0f} % (best of 3)")
PY
if command -v mpirun >/dev/null 2>&1 && ldd build/catapult 2>/dev/null | grep libmpi >/dev/null; then
    root=""
    [[ "$(id -u)" -eq 0 ]] && root="--allow-run-as-root"
    mpi=(mpirun -np 2 --oversubscribe --bind-to none $root)
    tm=$(best_time "${mpi[@]}" build/catapult sweep "$sweep_study" --fidelity reduced --quiet)
    # The launcher's and MPI_Init's fixed cost: a study of two 1 ms cases.
    printf '<study model="%s/data/models/uav20t.xml" fidelity="reduced">\n  <set path="simulation@t_end" value="1 ms"/>\n  <case name="a"/>\n  <case name="b"><set path="launch_bar@angle" value="40 deg"/></case>\n</study>\n' "$PWD" > "$tmp/tiny.xml"
    s0=$(best_time build/catapult sweep "$tmp/tiny.xml" --quiet --jobs 2)
    s1=$(best_time "${mpi[@]}" build/catapult sweep "$tmp/tiny.xml" --quiet)
    "$CATAPULT_PYTHON" - "$tmp/sweep1.csv" "$t2" "$tm" "$s0" "$s1" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
t2, tm, s0, s1 = (float(x) for x in sys.argv[2:6])
case = sum(float(r["wall_time_s"]) for r in rows) / len(rows)
startup = s1 - s0
per = (tm - t2 - startup) / len(rows)
print(f"  2 MPI ranks {tm:.2f} s (best of 3), of which {startup:.2f} s the launcher's and MPI's start-up: "
      f"{per * 1e3:+.1f} ms per case against 2 threads, {per / case * 100:+.1f} % of a case's run time")
PY
fi

# The ready optimisation (data/studies/pitch_rate.xml) on the reduced model,
# two jobs, without its full-fidelity verification run: Ipopt's status, the
# launches it took and the wall time (the target: at most 150 launches, under
# 60 s on two cores).
echo
echo "optimisation data/studies/pitch_rate.xml (reduced, 2 jobs, no verification run):"
rm -rf "$tmp/opt_run"
t0=$(date +%s.%N)
build/catapult optimize data/studies/pitch_rate.xml --jobs 2 --verify none --quiet --out "$tmp/opt_run" >/dev/null 2>&1 || true
t1=$(date +%s.%N)
"$CATAPULT_PYTHON" - "$tmp/opt_run/result.json" "$t0" "$t1" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
wall = float(sys.argv[3]) - float(sys.argv[2])
x = ", ".join(f"{v['path']} = {v['optimum']:.4g} {v['unit']}" for v in r["variables"])
print(f"  Ipopt {r['status']}: {r['evaluations']} launches, {r['iterations']} iterations, {wall:.1f} s wall ({r['wall_time_s']:.1f} s in the optimiser)")
print(f"  optimum: {x}")
for c in r["constraints"]:
    print(f"  {c['metric']} = {c.get('value', float('nan')):.6g} {c['unit']} (upper {c['upper']}, active {c.get('active')})")
PY

# The ready Monte Carlo study (data/studies/release_scatter.xml, 200 samples,
# reduced) on two threads: the wall time (the target: at most 2 minutes on two
# cores) and a case's own run time.
echo
echo "Monte Carlo data/studies/release_scatter.xml (reduced, 2 jobs):"
rm -rf "$tmp/mc_run"
t0=$(date +%s.%N)
build/catapult sweep data/studies/release_scatter.xml --jobs 2 --quiet --out "$tmp/mc_run" >/dev/null 2>&1 || true
t1=$(date +%s.%N)
"$CATAPULT_PYTHON" - "$tmp/mc_run" "$t0" "$t1" <<'PY'
import csv, json, os, sys
out = sys.argv[1]
wall = float(sys.argv[3]) - float(sys.argv[2])
rows = list(csv.DictReader(open(os.path.join(out, "summary.csv"))))
st = json.load(open(os.path.join(out, "statistics.json")))
case = sum(float(r["wall_time_s"]) for r in rows if r["wall_time_s"]) / max(1, len(rows))
print(f"  {len(rows)} cases ({st['failed']} failed) in {wall:.1f} s wall, {case:.3f} s per case (its own wall time)")
for l in st["limits"]:
    lo, hi = l["wilson95"] or (float("nan"), float("nan"))
    print(f"  {l['metric']}: exceeded in {l['exceedances']} of {l['cases']}, 95 % interval [{lo:.3g}, {hi:.3g}]")
PY

# The ready launch envelope (data/studies/launch_bulletin.xml, 9 x 4 points,
# reduced) on two threads, without its full-fidelity corner check: the wall
# time (the target: at most 5 minutes on two cores) and the launches.
echo
echo "launch envelope data/studies/launch_bulletin.xml (reduced, 2 jobs, no corner check):"
rm -rf "$tmp/env_run"
t0=$(date +%s.%N)
build/catapult sweep data/studies/launch_bulletin.xml --jobs 2 --verify none --quiet --out "$tmp/env_run" >/dev/null 2>&1 || true
t1=$(date +%s.%N)
"$CATAPULT_PYTHON" - "$tmp/env_run/envelope.json" "$t0" "$t1" <<'PY'
import json, sys
e = json.load(open(sys.argv[1]))
wall = float(sys.argv[3]) - float(sys.argv[2])
low = [p["lowest"] for p in e["points"] if p["lowest"] is not None]
print(f"  {len(e['points'])} points, {e['launches']} launches in {wall:.1f} s wall; lowest settings {min(low):.2f} to {max(low):.2f} {e['unit']}")
PY

# The FE kernels on every SIMD target this processor runs (CATAPULT_SIMD
# forces each in turn; the first is the one a run uses): ns per element per
# evaluation, the floating-point operations per element counted from the
# compiled kernels (scripts/kernel_flops.py) and the rate they make.
if [[ -x build/bench_fe ]]; then
    echo
    echo "FE kernels (time per element per force evaluation), $(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | sed 's/.*: //'):"
    "$CATAPULT_PYTHON" scripts/kernel_flops.py build/bench_fe > "$tmp/flops.txt" || true
    sed 's/^/  /' "$tmp/flops.txt"
    # The targets this build and processor run: those CATAPULT_SIMD accepts.
    targets=""
    for target in avx512 avx2 sse2 neon generic; do
        CATAPULT_SIMD=$target build/catapult check data/models/uav20t.xml >/dev/null 2>&1 && targets+="$target "
    done
    for target in $targets; do
        echo "  target $target:"
        CATAPULT_SIMD=$target build/bench_fe --benchmark_min_time=0.2 --benchmark_repetitions=3 \
            --benchmark_report_aggregates_only=true --benchmark_format=json 2>/dev/null > "$tmp/kernels.json" || true
        "$CATAPULT_PYTHON" - "$tmp/kernels.json" "$tmp/flops.txt" "$target" <<'PY'
import json, re, sys
try:
    runs = json.load(open(sys.argv[1]))["benchmarks"]
except (OSError, ValueError, KeyError):
    print("    bench_fe gave no results"); sys.exit(0)
flops = {}
for line in open(sys.argv[2]):
    m = re.match(r"(\S+)\s+(hex8|membrane)[^:]*: (\d+) floating", line)
    if m:
        flops[(m.group(1), m.group(2))] = int(m.group(3))
for b in runs:
    if b.get("aggregate_name") != "median":
        continue
    per = next((v for k, v in b.items() if k.startswith("time/")), None)
    if per is None:
        continue
    ns = per * 1e9
    name = b["run_name"]
    kernel = "hex8" if name.startswith("BM_Hex8ElasticAndDamping") else "membrane" if name.startswith("BM_MembraneInternal") else None
    rate = ""
    if kernel and (sys.argv[3], kernel) in flops:
        rate = f"  ({flops[(sys.argv[3], kernel)]} flop, {flops[(sys.argv[3], kernel)] / ns:.1f} GFLOP/s)"
    print(f"    {name:<44} {ns:8.1f} ns{rate}")
PY
    done
fi

# One 0.1 ms coupling step of the default FE tyres rolling under load, at one
# step and with their bead regions subcycled (the target the run uses).
if [[ -x build/bench_fe_tyre ]]; then
    echo
    echo "FE tyres, one 0.1 ms coupling step rolling at 5 m/s under load (median of 3; set-up about 30 s):"
    build/bench_fe_tyre --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
        --benchmark_format=json 2>/dev/null > "$tmp/tyres.json" || true
    "$CATAPULT_PYTHON" - "$tmp/tyres.json" <<'PY'
import json, sys
try:
    runs = json.load(open(sys.argv[1]))["benchmarks"]
except (OSError, ValueError, KeyError):
    print("  bench_fe_tyre gave no results"); sys.exit(0)
for b in runs:
    if b.get("aggregate_name") != "median":
        continue
    print(f"  {b.get('label', b['run_name']):<28} {b['real_time']:8.0f} us "
          f"(step {b.get('step_us', 0):.2f} us, bead regions {b.get('bead_step_us', 0):.2f} us)")
PY
fi

# With --full: one default launch at full fidelity (four FE tyres and the FE
# pin), with the share of the wall time in the FE tyres' set-up (inflation,
# calibration, pressing) and stepping, the FE pin's set-up and stepping (its
# own thread's time, which overlaps the tyres': an upper bound on what it
# adds), the rest being Simbody, coupling and outputs.
if [[ "${CATAPULT_BENCH_FULL:-0}" == 1 ]]; then
    full="$tmp/full"
    t0=$(date +%s.%N)
    # CATAPULT_BENCH_FULL_T_END=1.0 (say) times the first part of the launch only.
    sets=()
    [[ -n "${CATAPULT_BENCH_FULL_T_END:-}" ]] && sets=(--set "simulation@t_end=${CATAPULT_BENCH_FULL_T_END}")
    build/catapult run data/models/uav20t.xml --fidelity full --quiet --out "$full" ${sets[@]+"${sets[@]}"}
    t1=$(date +%s.%N)
    "$CATAPULT_PYTHON" - "$full/summary.json" "$t0" "$t1" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
wall = float(sys.argv[3]) - float(sys.argv[2])
fe_cal = s.get("fe_calibration_wall_time_s") or 0
fe_setup = s.get("fe_setup_wall_time_s") or 0
fe = s.get("fe_wall_time_s") or 0
print()
print(f"full-fidelity launch: {wall:.1f} s process wall, {s.get('simulated_time_s')} s simulated")
print(f"  FE tyres: inflation and calibration {fe_cal:.1f} s, placement {fe_setup:.1f} s, stepping {fe:.1f} s")
print(f"  Simbody, coupling and outputs       {max(0.0, s.get('wall_time_s', wall) - fe_cal - fe_setup - fe):.1f} s")
nose, main = s.get("nlg_fe_stepping_wall_time_s"), s.get("mlg_fe_stepping_wall_time_s")
if nose is not None and main is not None and fe > 0:
    pin_jobs = s.get("pin_wall_time_s") or 0
    print(f"  FE stepping per job: nose tyres {nose:.1f} s, main tyres {main:.1f} s, pin {pin_jobs:.1f} s "
          f"(of the coupling's {fe:.1f} s on two threads: busy {100 * (nose + main + pin_jobs) / (2 * fe):.0f} %)")
sim = s.get("simulated_time_s") or 0
if sim > 0:
    print(f"  FE stepping {fe / sim:.1f} s per simulated second (four tyres on two cores)")
def us(k):
    v = s.get(k)
    return f"{1e6 * v:.2f}" if v is not None else "-"
print(f"  FE steps (us): nose tyre {us('nlg_fe_step_s')}, its bead regions {us('nlg_fe_bead_step_s')}; "
      f"main tyre {us('mlg_fe_step_s')}, its bead regions {us('mlg_fe_bead_step_s')} "
      f"(simulation@fe_subcycling; the same when off); end speed {s.get('end_speed_mps')} m/s")
pin = (s.get("pin_setup_wall_time_s") or 0) + (s.get("pin_wall_time_s") or 0)
print(f"  FE pin: set-up {s.get('pin_setup_wall_time_s') or 0:.2f} s, stepping {s.get('pin_wall_time_s') or 0:.2f} s "
      f"(its own thread, overlapping the tyres'): {100 * pin / wall:.1f} % of the process wall")
print(f"    {s.get('pin_elements')} elements, step {s.get('pin_step_s')} s (unscaled {s.get('pin_unscaled_step_s')} s), "
      f"mass {s.get('pin_mass_kg')} kg + {s.get('pin_added_mass_kg')} kg added while tensioning, "
      f"{s.get('pin_added_mass_necking_kg')} kg from necking on")
print(f"    release {s.get('release_time_s')} s holding {s.get('release_element_fracture_load_N')} N, "
      f"broken through {s.get('pin_separation_time_s')} s")
PY
fi
