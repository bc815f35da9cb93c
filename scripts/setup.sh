#!/usr/bin/env bash
# Set-up for the catapult simulator: installs the Debian packages it needs
# (only those missing) and builds it in build/ (Release).
#
#   bash scripts/setup.sh          install what is missing, then build
#   source scripts/setup.sh        define the functions below and cd to the
#                                  repository root; the caller then runs
#                                  `catapult_install_packages` and `build`
#
# Idempotent, never prompts, works from any current directory.
set -euo pipefail

CATAPULT_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$CATAPULT_ROOT"

CATAPULT_PACKAGES=(
    cmake g++ make
    libsimbody-dev coinor-libipopt-dev libeigen3-dev
    libtinyxml2-dev libcli11-dev nlohmann-json3-dev libfmt-dev
    libxml2-utils git
    libgtest-dev libbenchmark-dev
    libopenmpi-dev openmpi-bin
    python3-matplotlib python3-numpy
)

# Runs a command as root: directly when root, through sudo when it exists.
catapult_as_root() {
    if [ "$(id -u)" -eq 0 ]; then
        "$@"
    elif command -v sudo >/dev/null 2>&1; then
        sudo -n env DEBIAN_FRONTEND=noninteractive "$@"
    else
        echo "setup: not root and no sudo: cannot run '$*'" >&2
        return 1
    fi
}

# Installs the Debian packages that are not installed yet; does nothing
# (and touches no package list) when all are present.
catapult_install_packages() {
    local missing=() pkg
    for pkg in "${CATAPULT_PACKAGES[@]}"; do
        if ! dpkg -s "$pkg" >/dev/null 2>&1; then
            missing+=("$pkg")
        fi
    done
    if [ "${#missing[@]}" -eq 0 ]; then
        return 0
    fi
    echo "setup: installing ${missing[*]}" >&2
    export DEBIAN_FRONTEND=noninteractive
    catapult_as_root apt-get update
    catapult_as_root apt-get install -y --no-install-recommends "${missing[@]}"
}

# Finds a Python 3 that can import matplotlib and numpy (the Debian packages
# live in the system interpreter, which another python3 earlier on PATH may
# hide). Sets and prints CATAPULT_PYTHON; CATAPULT_PYTHON set beforehand wins.
catapult_find_python() {
    local candidate
    for candidate in "${CATAPULT_PYTHON:-}" python3 /usr/bin/python3; do
        [ -n "$candidate" ] || continue
        if command -v "$candidate" >/dev/null 2>&1 &&
           "$candidate" -c 'import matplotlib, numpy' >/dev/null 2>&1; then
            CATAPULT_PYTHON="$candidate"
            export CATAPULT_PYTHON
            return 0
        fi
    done
    echo "setup: no python3 with matplotlib and numpy found" >&2
    return 1
}

# Configures build/ (Release) and builds everything.
build() {
    (
        cd "$CATAPULT_ROOT"
        cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
        cmake --build build -j"$(nproc)"
    )
}

# Executed (not sourced): install what is missing, then build.
if [ "${BASH_SOURCE[0]}" = "$0" ]; then
    catapult_install_packages
    build
fi
