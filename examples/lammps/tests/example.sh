#!/usr/bin/env bash
# The example creep.in runs on 2 ranks, gives the serial run's thermo output, and its
# contacts creep faster the higher their m = F_t/F_n.
#   usage: example.sh RPTDEM_LMP TESTS_DIR MPIRUN
LMP=$1 TESTS=$2 MPIRUN=${3:-}
source "$TESTS/common.sh"
[ -n "$MPIRUN" ] || { echo "FAIL: no mpirun found (install openmpi-bin)"; exit 1; }
thermo() { awk '/^ *Step/ { on = 1; next } /^Loop time/ { on = 0 } on' "$1"; }
"$LMP" -in "$TESTS/../creep.in" -log serial.log -screen none -var dump serial.dump
$MPIRUN --allow-run-as-root --oversubscribe -np 2 "$LMP" -in "$TESTS/../creep.in" \
  -log mpi.log -screen none -var dump mpi.dump
diff <(thermo serial.log) <(thermo mpi.log) > /dev/null ||
  { echo "FAIL: 1 and 2 ranks print different thermo output"; exit 1; }
echo "ok: 1 and 2 ranks print the same thermo output"
# Creep over the second half of the run: slip(end) - slip(half) for pairs 1, 4, 8.
read -r c1 c4 c8 < <(thermo serial.log | awk '$1 == 10000 { a = $3; b = $4; c = $5 }
  $1 == 20000 { print $3 - a, $4 - b, $5 - c }')
echo "creep slip in the second half: m 0.30 $c1 m, m 0.36 $c4 m, m 0.44 $c8 m"
awk -v a="$c1" -v b="$c4" -v c="$c8" 'BEGIN { exit !(a > 0 && b > 2 * a && c > 10 * b) }' ||
  { echo "FAIL: creep does not grow with m as the sinh law does"; exit 1; }
echo "example: passed"
