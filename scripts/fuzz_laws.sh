#!/usr/bin/env bash
# The long fuzz run of every law (tests/fuzz/test_fuzz_laws.cpp): the test command runs it
# at scale 1 (about 50,000 steps per law); this runs it at SCALE times that for each of
# SEEDS seeds (default 50 x 4: about 10 million steps per law, a few minutes).
#   bash scripts/fuzz_laws.sh [BUILD_DIR] [SCALE] [SEEDS]
# A failure prints the law, seed, contact and step; RPTDEM_FUZZ_SEED=S RPTDEM_FUZZ_SCALE=N
# replay it. Build the sanitizer tree (scripts/run_tests.sh) and pass it as BUILD_DIR to run
# the long one under ASan + UBSan.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
scale=${2:-50}
seeds=${3:-4}
[[ "$scale" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz_laws: SCALE '$scale' is not a positive integer" >&2; exit 2; }
[[ "$seeds" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz_laws: SEEDS '$seeds' is not a positive integer" >&2; exit 2; }
cmake --build "$build" -j "$(nproc 2> /dev/null || echo 2)" --target rptdem_fuzz_tests > /dev/null
bin=$(find "$build" -type f -name rptdem_fuzz_tests -perm -u+x | head -n 1)
for s in $(seq 1 "$seeds"); do
  echo "fuzz_laws: seed $s, scale $scale"
  RPTDEM_FUZZ_SEED=$s RPTDEM_FUZZ_SCALE=$scale "$bin"
done
echo "fuzz_laws: all passed"
