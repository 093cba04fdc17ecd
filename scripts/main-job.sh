#!/usr/bin/env bash
# The main job: VLS-1 maximum payload to a 500 km circular orbit, both formulations, both data readings.
# Prints the result tables and writes CSV, JSON and PNG figures into out/ (or the --out DIR given).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/ensure-packages.sh main
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DLVTRAJ_BUILD_TESTS=OFF >/dev/null
cmake --build build/release -j2 --target vls1
exec build/release/examples/vls1 --out out "$@"
