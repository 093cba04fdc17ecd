#!/usr/bin/env bash
# The speed benchmarks, the one command behind docs/performance.md: installs what is missing, configures a Release build
# with the benchmarks (no tests) in build/bench (or $LVTRAJ_BENCH_DIR), builds it, runs every benchmark three times
# (aggregates only; JSON in <dir>/bench-1.json), prints the derived figures (benchmarks/summarize.py, needs python3) and
# times the compilation of one mission (benchmarks/compile_time.sh). Extra arguments go to the benchmark binary,
# e.g. `scripts/bench.sh --benchmark_filter=flight`.
# The machine should be otherwise idle: every figure is a single-core time except the PSO's 2-thread run.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/ensure-packages.sh bench
dir=${LVTRAJ_BENCH_DIR:-build/bench}
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DLVTRAJ_BUILD_BENCHMARKS=ON -DLVTRAJ_BUILD_TESTS=OFF \
      -DLVTRAJ_BUILD_EXAMPLES=OFF -DLVTRAJ_BUILD_APPS=OFF >/dev/null
cmake --build "$dir" -j2 --target lvtraj_bench
echo "== machine"
lscpu | head -20
echo "nproc: $(nproc)"
echo "load: $(cat /proc/loadavg)"
# LVTRAJ_BENCH_RUNS=N repeats the whole run N times (interleaving the benchmarks, so that a burst of load from
# elsewhere spoils one repetition, not all); the derived figures then take the fastest repetition over all runs.
runs=${LVTRAJ_BENCH_RUNS:-1}
json=()
for ((k = 1; k <= runs; ++k)); do
  echo "== benchmarks (run $k of $runs)"
  "$dir/benchmarks/lvtraj_bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_enable_random_interleaving=true \
    --benchmark_out="$dir/bench-$k.json" --benchmark_out_format=json "$@"
  json+=("$dir/bench-$k.json")
done
echo "load: $(cat /proc/loadavg)"
if command -v python3 >/dev/null; then
  echo "== derived figures (fastest of the repetitions)"
  python3 benchmarks/summarize.py min "${json[@]}"
  echo "== derived figures (medians of the first run)"
  python3 benchmarks/summarize.py median "${json[0]}"
fi
echo "== compile time of one mission"
benchmarks/compile_time.sh "$dir/compile_time"
