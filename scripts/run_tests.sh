#!/usr/bin/env bash
# Builds everything (RelWithDebInfo) with warnings as errors (RPTDEM_WERROR, off by default
# for users), runs the whole test suite with ctest, then builds and runs the unit,
# conformance, I/O and tool tests and the fuzz test of every law again under
# AddressSanitizer + UndefinedBehaviorSanitizer.
# The LAMMPS adapter (examples/lammps) is built and tested too: its packages are installed
# and its CMake option is on here (it is off by default for users).
# Build trees: build/ and build-sanitize/ (override with RPTDEM_BUILD_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh liblammps-dev libopenmpi-dev openmpi-bin
jobs=$(nproc 2> /dev/null || echo 2)
build=${RPTDEM_BUILD_DIR:-build}

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRPTDEM_NATIVE=ON \
  -DRPTDEM_LAMMPS=ON -DRPTDEM_WERROR=ON > /dev/null
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" --output-on-failure -j "$jobs"

# Second pass: unit tests and the law fuzz test under ASan + UBSan (any report aborts the run).
san="$build-sanitize"
cmake -S . -B "$san" -DCMAKE_BUILD_TYPE=Debug -DRPTDEM_SANITIZE=ON -DRPTDEM_WERROR=ON \
  -DRPTDEM_BUILD_BENCHMARKS=OFF -DRPTDEM_BUILD_EXAMPLES=ON > /dev/null
targets=(rptdem_unit_tests rptdem_fuzz_tests)
available=$(cmake --build "$san" --target help)  # not piped into grep -q: SIGPIPE + pipefail
for t in rptdem_conformance_tests rptdem_engine_io_tests rptdem_tools_tests; do
  if grep -qx "\.\.\. $t" <<< "$available"; then targets+=("$t"); fi
done
cmake --build "$san" -j "$jobs" --target "${targets[@]}"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${targets[@]}"; do
  bin=$(find "$san" -type f -name "$t" -perm -u+x | head -n 1)
  echo "sanitizers: $t"
  "$bin"
done
echo "run_tests: all passed (ctest and sanitizers)"
