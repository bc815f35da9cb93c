#!/usr/bin/env bash
# Whether a change leaves the answers as they were: builds `catapult` at a
# git revision (default HEAD) beside the working tree's build/, runs both on
# the same launches and compares their outputs byte for byte:
#
#   1. the default model at reduced fidelity (5 s): timeseries.csv, summary.json;
#   2. the default model at full fidelity to 0.5 s (holdback tensioning,
#      release, the first 0.15 s of the stroke) with --vtk: timeseries.csv,
#      summary.json and every .vtu/.pvd file of the FE meshes.
#
# summary.json is compared without its wall-time keys (*wall_time_s), which
# no two runs share. Bit-identity holds between builds with the same compiler
# and flags on the same machine running the same SIMD target (the kernels'
# width and multiply-adds: CATAPULT_SIMD, subsystems/fe/simd_target.h).
#
#   scripts/same_answers.sh [REV]       exit 0: identical; 1: they differ (what differs is listed)
#
# Uses build/ (built first if needed) and build/same_answers/ (the revision's
# source and build, kept for the next call); needs about 3 minutes of two cores
# for the revision's build and 1 minute for the runs.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
catapult_install_packages
build >/dev/null

rev="${1:-HEAD}"
sha=$(git rev-parse --verify "$rev^{commit}")
work="$CATAPULT_ROOT/build/same_answers"
src="$work/src-$sha" bld="$work/build-$sha"
if [ ! -x "$bld/catapult" ]; then
    rm -rf "$src" && mkdir -p "$src"
    git archive "$sha" | tar -x -C "$src"
    cmake -S "$src" -B "$bld" -DCMAKE_BUILD_TYPE=Release -DCATAPULT_BUILD_TESTS=OFF \
          -DCATAPULT_BUILD_BENCHMARKS=OFF >/dev/null
    cmake --build "$bld" --target catapult -j"$(nproc)" >/dev/null
fi

out="$work/runs"
rm -rf "$out" && mkdir -p "$out"
model=data/models/uav20t.xml
run_both() {  # NAME ARGS...
    local name=$1
    shift
    "$bld/catapult" run "$model" --quiet --out "$out/$name-rev" "$@"
    build/catapult run "$model" --quiet --out "$out/$name-tree" "$@"
}
echo "same_answers: $rev ($sha) against the working tree" >&2
run_both reduced --fidelity reduced
run_both full_0.5s --fidelity full --set simulation@t_end=0.5 --vtk

differ=0
for name in reduced full_0.5s; do
    a="$out/$name-rev" b="$out/$name-tree"
    if ! cmp -s "$a/timeseries.csv" "$b/timeseries.csv"; then
        echo "$name: timeseries.csv differs" && differ=1
    fi
    if ! diff -q <(grep -v 'wall_time_s"' "$a/summary.json") <(grep -v 'wall_time_s"' "$b/summary.json") >/dev/null; then
        echo "$name: summary.json differs:"
        diff <(grep -v 'wall_time_s"' "$a/summary.json") <(grep -v 'wall_time_s"' "$b/summary.json") | head -20 || true
        differ=1
    fi
    if [ -d "$a/vtk" ] || [ -d "$b/vtk" ]; then
        if ! diff -rq "$a/vtk" "$b/vtk" >/dev/null 2>&1; then
            echo "$name: vtk/ differs:" && (diff -rq "$a/vtk" "$b/vtk" | head -10 || true)
            differ=1
        fi
    fi
done
if [ "$differ" -eq 0 ]; then
    echo "same_answers: identical (reduced 5 s: $(($(wc -l <"$out/reduced-tree/timeseries.csv") - 1)) rows;" \
         "full 0.5 s: $(($(wc -l <"$out/full_0.5s-tree/timeseries.csv") - 1)) rows, $(ls "$out/full_0.5s-tree/vtk" | wc -l) VTK files)"
fi
exit "$differ"
