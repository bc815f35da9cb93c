#!/usr/bin/env bash
# The FE engine and its unit tests cross-built for ARM64 (the neon SIMD
# target) and run under qemu's user-mode emulator, on an x86-64 machine
# (tests/arm64/). Installs Debian's cross compiler and qemu when missing.
# Exits non-zero on any failure; prints a note and exits 0 on a machine
# that is not x86-64 (an ARM64 machine builds the neon target natively).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
if [[ "$(uname -m)" != "x86_64" ]]; then
    echo "test_arm64: not an x86-64 machine ($(uname -m)): nothing to cross-build" >&2
    exit 0
fi
CATAPULT_PACKAGES=(g++-aarch64-linux-gnu qemu-user libgtest-dev libeigen3-dev cmake make)
catapult_install_packages
cmake -S tests/arm64 -B build-arm64 -DCMAKE_TOOLCHAIN_FILE="$PWD/tests/arm64/aarch64-linux-gnu.cmake" >/dev/null
cmake --build build-arm64 -j2
qemu-aarch64 -L /usr/aarch64-linux-gnu build-arm64/fe_unit_tests_arm64 --gtest_brief=1
