#!/usr/bin/env bash
# Builds every target with warnings as errors in the four CMake build types, with GCC and
# with Clang, to show the project builds warning-free in each (the test command builds one
# optimised type and the sanitizer build only).
#   bash scripts/build_matrix.sh                     # gcc and clang, all four types
#   bash scripts/build_matrix.sh clang Release       # one compiler, one type
# Build trees: build-matrix/<compiler>-<type> (override the root with RPTDEM_MATRIX_DIR).
# The LAMMPS adapter is included when liblammps-dev is installed.
set -euo pipefail
cd "$(dirname "$0")/.."
root=${RPTDEM_MATRIX_DIR:-build-matrix}
compilers=${1:-"gcc clang"}
types=${2:-"Debug Release RelWithDebInfo MinSizeRel"}
jobs=$(nproc 2> /dev/null || echo 2)
lammps=OFF
if dpkg -s liblammps-dev > /dev/null 2>&1; then lammps=ON; fi

for cc in $compilers; do
  case $cc in
    gcc) cxx=g++ ;;
    clang) cxx=clang++ ;;
    *) echo "build_matrix: unknown compiler '$cc' (gcc or clang)" >&2; exit 2 ;;
  esac
  for type in $types; do
    dir="$root/$cc-$type"
    mkdir -p "$root"
    echo "build_matrix: $cc $type"
    cmake -S . -B "$dir" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE="$type" \
      -DRPTDEM_WERROR=ON -DRPTDEM_LAMMPS=$lammps > "$dir.log" 2>&1 ||
      { cat "$dir.log"; exit 1; }
    cmake --build "$dir" -j "$jobs" >> "$dir.log" 2>&1 ||
      { grep -E -B2 -A12 "error|warning" "$dir.log" | head -n 80; exit 1; }
  done
done
echo "build_matrix: all built warning-free"
