#!/usr/bin/env bash
# The whole test suite: set-up and build, then ctest, then (on x86-64) the FE
# engine's unit tests cross-built for ARM64 and run under qemu
# (scripts/test_arm64.sh). Extra arguments go to ctest (e.g.
# `scripts/test.sh -L unit`) and leave the ARM64 part out. Exits non-zero on
# any failure.
#
#   scripts/test.sh --sanitize [CTEST ARGS]
#       builds build-sanitize/ with AddressSanitizer and
#       UndefinedBehaviorSanitizer (CATAPULT_SANITIZE) and runs the unit and
#       verification tests there but for the FE verification suite (ctest
#       -L 'unit|verification' -E fe_verification_tests) unless CTEST ARGS
#       say otherwise (then every test target is built). Any report of either sanitizer fails the test
#       it came from, but for what the Debian libraries (not built with the
#       sanitizers) do inside their own code and headers, listed with the
#       reason in tests/sanitizer/ubsan.supp (LeakSanitizer needs none).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
catapult_install_packages

if [[ "${1:-}" == "--sanitize" ]]; then
    shift
    cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCATAPULT_SANITIZE=ON \
          -DCATAPULT_BUILD_BENCHMARKS=OFF -DCATAPULT_WITH_MPI=OFF
    if [[ $# -eq 0 ]]; then
        cmake --build build-sanitize -j"$(nproc)" --target catapult unit_tests fe_unit_tests verification_tests
    else
        cmake --build build-sanitize -j"$(nproc)"
    fi
    export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$CATAPULT_ROOT/tests/sanitizer/ubsan.supp"
    if [[ $# -eq 0 ]]; then
        # The FE tyres' and pin's verification suite takes over half an hour
        # under the sanitizers on two cores: CI leaves it out (run it with
        # `scripts/test.sh --sanitize -R fe_verification_tests`).
        set -- -L 'unit|verification' -E '^fe_verification_tests$'
    fi
    ctest --test-dir build-sanitize --output-on-failure -j2 "$@"
    exit 0
fi

build
ctest --test-dir build --output-on-failure -j2 "$@"
if [[ $# -eq 0 ]]; then
    bash scripts/test_arm64.sh
fi
