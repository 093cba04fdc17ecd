#!/usr/bin/env bash
# Prints the CPU seconds (user + system) each translation unit of the test build takes to compile, heaviest first,
# with their total: builds every suite and example in a fresh build/compile-times (or $LVTRAJ_COMPILE_TIMES_DIR) with
# this script as the compiler launcher, -j2. Extra arguments go to CMake, e.g. -DCMAKE_CXX_COMPILER=clang++-14.
set -euo pipefail
if [ "${1:-}" = "--launch" ]; then  # as the launcher: time the compiler command "$@" into the log $2
  log=$2; shift 2
  obj=?; prev=
  for a in "$@"; do [ "$prev" = "-o" ] && obj=$a; prev=$a; done
  exec /usr/bin/time -a -o "$log" -f "%U %S ${obj#"$PWD"/}" "$@"
fi
cd "$(dirname "$0")/.."
scripts/ensure-packages.sh tests time
dir=${LVTRAJ_COMPILE_TIMES_DIR:-build/compile-times}
rm -rf "$dir"
log=$PWD/$dir/cpu-seconds.log
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLVTRAJ_BUILD_TESTS=ON \
      "-DCMAKE_CXX_COMPILER_LAUNCHER=$PWD/scripts/compile-times.sh;--launch;$log" "$@" >/dev/null
start=$(date +%s)
cmake --build "$dir" -j2 >/dev/null
wall=$(( $(date +%s) - start ))
awk '{printf "%7.1f  %s\n", $1 + $2, $3}' "$log" | sort -rn
awk '{total += $1 + $2} END {printf "%7.1f  total CPU-s over %d units\n", total, NR}' "$log"
echo "wall: $wall s at -j2 on $(nproc) cores"
