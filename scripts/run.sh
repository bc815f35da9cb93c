#!/usr/bin/env bash
# The default launch: set-up and build, run data/models/uav20t.xml into
# results/default/, render its plots, print its summary.
# Extra arguments go to `catapult run` (e.g. --set 'launch_bar@angle=45deg').
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
catapult_install_packages
build
catapult_find_python

out=results/default
build/catapult run data/models/uav20t.xml --out "$out" "$@"
"$CATAPULT_PYTHON" scripts/plot.py "$out"

echo
echo "Summary ($out/summary.json):"
"$CATAPULT_PYTHON" -m json.tool "$out/summary.json"
echo
echo "Plots:"
for f in "$out"/plots/*.png; do
    if [ -e "$f" ]; then
        echo "  $f"
    fi
done
