#!/usr/bin/env bash
# With creep off, rptdem/linear and LAMMPS's gran/hooke/history (damping off) give the same
# forces on a two-sphere path that shears to sliding, reverses and slides back.
# Where the conventions differ (see the README):
#  - gran/hooke/history projects its shear displacement onto the new contact plane each
#    step; rptdem rotates the shear force. The magnitudes differ by cos(dtheta) per elastic
#    step, O(dtheta^2): the difference falls as 1/steps (measured 5.7e-9, 2.9e-9, 1.4e-9 of
#    the largest force for 1e4, 2e4, 4e4 steps), hence the 1e-8 limit.
#  - torques: gran/hooke/history's lever arm is the radius R, rptdem's the distance to the
#    mid-overlap point R - overlap/2, so torques differ by overlap/(2R) = 0.5 % here.
#   usage: parity.sh RPTDEM_LMP TESTS_DIR
LMP=$1 TESTS=$2
source "$TESTS/common.sh"
run_two_spheres gran.dump pair_gran.in "1e6 5e5 0 0 0.5 0"
run_two_spheres rpt.dump pair_rptdem.in "1e6 5e5 0.5 none"
read -r dmax fmax ratio rows < <(compare gran.dump rpt.dump 4-6)
echo "forces: max |diff| $dmax N of max |F| $fmax N over $rows rows"
below "$ratio" 1e-8 "force difference / max force"
read -r dmax tmax ratio rows < <(compare gran.dump rpt.dump 7-9)
echo "torques: max |diff| $dmax N m of max |T| $tmax N m"
below "$ratio" 6e-3 "torque difference / max torque (lever-arm convention, overlap/2R)"

# The path must reach sliding both ways: |F_t| = mu F_n on sphere 2 (atom 1 sits at 0).
slide=$(awk '/ITEM: ATOMS/ { getline; getline; r = sqrt($2 * $2 + $3 * $3);
  fn = ($4 * $2 + $5 * $3) / r; ft = ($5 * $2 - $4 * $3) / r;
  if (ft >= 0.4999 * fn) p++; if (-ft >= 0.4999 * fn) m++ } END { print p + 0, m + 0 }' rpt.dump)
read -r plus minus <<< "$slide"
echo "sliding steps: $plus forward, $minus backward"
[ "$plus" -gt 100 ] && [ "$minus" -gt 100 ] ||
  { echo "FAIL: the path does not slide both ways"; exit 1; }
echo "parity: passed"
