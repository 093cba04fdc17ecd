#!/usr/bin/env bash
# All the tests: installs what is missing, configures (Ninja), builds every suite and example (timed) and runs every
# test with CTest, two at a time. Extra CMake arguments are passed on:
#   scripts/test.sh -DLVTRAJ_SANITIZE=ON      ASan + UBSan, build dir build/sanitize
#   scripts/test.sh -DLVTRAJ_SANITIZE=thread  ThreadSanitizer, build dir build/tsan: builds and runs only the tests that
#                                             optimise on several threads
# The sanitizer passes compile with clang 14: with the sanitizers it compiles these templates in a third of GCC 12's
# time (docs/development.md, "Build and CI time"), and it is a second compiler on the same code.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build/tests
compiler=()
threaded=()  # ThreadSanitizer: the multi-threaded tests only (PSO; the hybrid method: PSO and parallel finite differences; the dispersion campaign)
for a in "$@"; do
  case "$a" in
    -DLVTRAJ_SANITIZE=ON) dir=build/sanitize; compiler=(-DCMAKE_CXX_COMPILER=clang++-14) ;;
    -DLVTRAJ_SANITIZE=thread) dir=build/tsan; compiler=(-DCMAKE_CXX_COMPILER=clang++-14)
                              threaded=(optimize_pso/test_optimize_pso mission/test_mission_hybrid dispersion/test_dispersion) ;;
  esac
done
scripts/ensure-packages.sh tests ${compiler:+sanitize}
# a build directory made by another generator (Unix Makefiles, before) is made anew
if [ -f "$dir/CMakeCache.txt" ] && ! grep -q "^CMAKE_GENERATOR:INTERNAL=Ninja$" "$dir/CMakeCache.txt"; then rm -rf "$dir"; fi
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLVTRAJ_BUILD_TESTS=ON "${compiler[@]}" "$@" >/dev/null
start=$(date +%s)
if [ ${#threaded[@]} -gt 0 ]; then
  cmake --build "$dir" -j2 --target "${threaded[@]##*/}"
else
  cmake --build "$dir" -j2
fi
echo "build time: $(( $(date +%s) - start )) s"
start=$(date +%s)
if [ ${#threaded[@]} -gt 0 ]; then
  for t in "${threaded[@]}"; do "$dir/tests/$t"; done
else
  ctest --test-dir "$dir" -j2 --output-on-failure
fi
echo "test time: $(( $(date +%s) - start )) s"
