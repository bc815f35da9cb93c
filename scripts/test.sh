#!/usr/bin/env bash
# The whole test suite: set-up and build, then ctest. Extra arguments go to
# ctest (e.g. `scripts/test.sh -L unit`). Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
catapult_install_packages
build
ctest --test-dir build --output-on-failure -j2 "$@"
