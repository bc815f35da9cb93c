#!/usr/bin/env bash
# Fuzzes the inputs a user writes with libFuzzer (Clang, from Debian): the
# model reader, the --set parser and the sweep and optimisation study readers
# (fuzz/), built with AddressSanitizer and UndefinedBehaviorSanitizer in
# build-fuzz/.
#
#   scripts/fuzz.sh [SECONDS]     each target for SECONDS (default 600)
#
# The corpora start from the repository's XML files and the README's
# assignments and grow in fuzz-corpus/ (kept between runs); a crash, leak,
# hang (an input over 10 s) or undefined behaviour stops its target, its input
# saved in fuzz-artifacts/, and the script exits 1 at the end. What the
# fuzzers find becomes a regression test beside the reader it broke.
set -euo pipefail
seconds="${1:-600}"
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "fuzz.sh: SECONDS must be a whole number, not '$seconds'" >&2; exit 2; }
source "$(dirname "$0")/setup.sh"  # cd to the repository root
CATAPULT_PACKAGES+=(clang)
catapult_install_packages

cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS_RELEASE="-O1" \
    -DCATAPULT_FUZZ=ON -DCATAPULT_BUILD_TESTS=OFF -DCATAPULT_BUILD_BENCHMARKS=OFF -DCATAPULT_WITH_MPI=OFF > /dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_model_reader fuzz_set_parser fuzz_study_reader

# Seeds.
mkdir -p fuzz-corpus/model fuzz-corpus/set fuzz-corpus/study fuzz-artifacts
for f in data/models/*.xml; do cp -n "$f" fuzz-corpus/model/; done
for f in data/studies/*.xml; do
    name=$(basename "$f" .xml)
    # The first byte picks the reader: even a sweep study, odd an optimisation.
    if grep -q "<optimization" "$f"; then printf '\x01' > "fuzz-corpus/study/$name"; else printf '\x00' > "fuzz-corpus/study/$name"; fi
    sed 's|model="[^"]*"|model="../models/uav20t.xml"|' "$f" >> "fuzz-corpus/study/$name"
done
printf 'launch_bar@angle=40 deg\n' > fuzz-corpus/set/angle
printf 'gear[nose]/oleo@orifice_area=3.5e-4 m^2\nsimulation@t_end=0.3 s\n' > fuzz-corpus/set/two
printf 'aircraft@mass=21.5 t\nholdback/release_element@fracture_strain=0.28\n' > fuzz-corpus/set/mass
printf 'deck@wind_over_deck=15 kn\nsimulation@fidelity=full\n' > fuzz-corpus/set/wind

status=0
for target in model:fuzz_model_reader set:fuzz_set_parser study:fuzz_study_reader; do
    corpus="fuzz-corpus/${target%%:*}"
    exe="build-fuzz/fuzz/${target#*:}"
    echo "fuzz.sh: ${target#*:} for ${seconds} s" >&2
    if ! "$exe" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
            -artifact_prefix=fuzz-artifacts/"${target#*:}"- -print_final_stats=1 2> "fuzz-artifacts/${target#*:}.log"; then
        echo "fuzz.sh: ${target#*:} found a problem: fuzz-artifacts/${target#*:}.log" >&2
        status=1
    fi
    tail -n 12 "fuzz-artifacts/${target#*:}.log" >&2
done
exit "$status"
