#!/usr/bin/env bash
# The whole test suite: set-up and build, then ctest, then (on x86-64) the FE
# engine's unit tests cross-built for ARM64 and run under qemu
# (scripts/test_arm64.sh). Extra arguments go to ctest (e.g.
# `scripts/test.sh -L unit`) and leave the ARM64 part out. Exits non-zero on
# any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
catapult_install_packages
build
ctest --test-dir build --output-on-failure -j2 "$@"
if [[ $# -eq 0 ]]; then
    bash scripts/test_arm64.sh
fi
