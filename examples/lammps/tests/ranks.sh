#!/usr/bin/env bash
# 1 and 2 MPI ranks give the same forces and torques, newton on and off, with creep on and
# both spheres drifting together across the rank boundary (x = 0.00995 m) six times while
# they shear; neighbour lists are rebuilt every step, so the contact history moves between
# ranks and between the i and j sides of the pair (the law's swap rule).
#   usage: ranks.sh RPTDEM_LMP TESTS_DIR MPIRUN
LMP=$1 TESTS=$2 MPIRUN=${3:-}
source "$TESTS/common.sh"
if [ -z "$MPIRUN" ]; then
  echo "FAIL: no mpirun found (install openmpi-bin)"; exit 1
fi
coeff="1e6 5e5 0.5 slate kappa 1e9 damp 0.05 0.05"
# One neighbour bin holds both spheres, so with newton on the pair is kept by the rank whose
# sphere is lower in y: the shear path swaps the sides of the pair whenever the spheres sit
# on different ranks (with the default bins the side would never change).
export DRIFT=0.03 CROSSINGS=3 BINSIZE=0.2
for newton in on off; do
  NEWTON=$newton PX=1 RUN="" run_two_spheres "serial_$newton.dump" pair_rptdem.in "$coeff"
  NEWTON=$newton PX=2 RUN="$MPIRUN --allow-run-as-root --oversubscribe -np 2" \
    run_two_spheres "mpi_$newton.dump" pair_rptdem.in "$coeff"
  read -r dmax fmax ratio rows < <(compare "serial_$newton.dump" "mpi_$newton.dump" 4-9)
  echo "newton $newton: max |diff| $dmax of max |value| $fmax over $rows rows"
  below "$ratio" 1e-12 "newton $newton: 1 vs 2 ranks difference / max value"
done
# The rank boundary must have been crossed, and creep must have acted (else the RPT part of
# the history would go untested).
crossed=$(awk '/ITEM: ATOMS/ { getline; if ($2 > 0.00995) r++; else l++ }
  END { print (r > 1000 && l > 1000) ? "yes" : "no" }' serial_on.dump)
[ "$crossed" = yes ] || { echo "FAIL: sphere 1 never crossed the rank boundary"; exit 1; }
NEWTON=on PX=1 RUN="" run_two_spheres plain.dump pair_rptdem.in "1e6 5e5 0.5 none"
read -r dmax fmax ratio rows < <(compare serial_on.dump plain.dump 4-6)
echo "creep effect: max |F(creep) - F(no creep)| = $dmax N"
awk -v r="$ratio" 'BEGIN { exit !(r > 1e-3) }' || { echo "FAIL: creep did not act"; exit 1; }
echo "ranks: passed"
