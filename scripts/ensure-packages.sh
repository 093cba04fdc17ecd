#!/usr/bin/env bash
# Installs the Debian 12 packages a job uses, if any is missing (apt-get as root, or through sudo, without recommends).
# Usage: scripts/ensure-packages.sh SET... [package...]; the sets:
#   main      the main job: configure and build an example, draw its figures
#   tests     every test suite: GoogleTest, Ninja, NASA CEA (rocketcea) for the propulsion checks, Open MPI for the
#             campaigns over ranks
#   sanitize  the sanitizer passes: clang and its sanitizer run-times
#   bench     the benchmarks: Google Benchmark, and time for the compile-time figure
set -euo pipefail
packages=()
for a in "$@"; do
  case "$a" in
    main) packages+=(cmake make g++ libeigen3-dev libboost-dev nlohmann-json3-dev libcli11-dev gnuplot-nox) ;;
    tests) packages+=(cmake ninja-build g++ libeigen3-dev libboost-dev nlohmann-json3-dev libcli11-dev gnuplot-nox
                      libgtest-dev rocketcea libopenmpi-dev openmpi-bin) ;;
    sanitize) packages+=(clang-14 libclang-rt-14-dev) ;;
    bench) packages+=(cmake make g++ libeigen3-dev libboost-dev nlohmann-json3-dev libbenchmark-dev time) ;;
    *) packages+=("$a") ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
echo "installing: ${missing[*]}"
"${as_root[@]}" apt-get update -q
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
