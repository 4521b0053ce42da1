#!/usr/bin/env bash
# rptdem/hybrid: a bonded flat joint breaks at its tensile strength and the breaks are
# counted; with lm_fraction 1 it is rptdem/linear; a bonded chain across the rank boundary
# gives the same forces, torques and counts on 1 and 2 ranks, newton on and off.
#   usage: hybrid.sh RPTDEM_LMP TESTS_DIR MPIRUN
LMP=$1 TESTS=$2 MPIRUN=${3:-}
source "$TESTS/common.sh"
[ -n "$MPIRUN" ] || { echo "FAIL: no mpirun found (install openmpi-bin)"; exit 1; }
thermo() { awk '/^ *Step/ { on = 1; next } /^Loop time/ { on = 0 } on' "$1"; }

# 1. Pull test: peak tension sigma_c pi R^2 = 314.159 N, then all 8 elements broken.
for lmf in 0 1; do
  "$LMP" -in "$TESTS/hybrid_pull.in" -log "pull$lmf.log" -screen none -var lmf "$lmf" \
    -var newton on -var px 1 || { echo "FAIL: pull run"; tail -n 5 "pull$lmf.log"; exit 1; }
done
read -r peak broken bonded < <(thermo pull0.log | awk '{ f = $6 < 0 ? -$6 : $6;
  if (f > p) p = f; b = $2; n = $3 } END { print p, b, n }')
echo "flat joint: peak tension $peak N, elements broken $broken, bonded contacts after $bonded"
awk -v p="$peak" 'BEGIN { exit !(p > 0.99 * 314.159265 && p <= 314.159266) }' ||
  { echo "FAIL: peak tension $peak N, expected just under 314.159 N"; exit 1; }
[ "$broken" = 8 ] && [ "$bonded" = 0 ] || { echo "FAIL: expected 8 breaks, 0 bonded"; exit 1; }
read -r fj peak1 < <(thermo pull1.log | awk '{ f = $6 < 0 ? -$6 : $6; if (f > p) p = f;
  if ($4 > n) n = $4 } END { print n + 0, p + 0 }')
[ "$fj" = 0 ] && [ "$peak1" = 0 ] ||
  { echo "FAIL: lm_fraction 1 made a flat joint ($fj) or a force ($peak1 N)"; exit 1; }
echo "ok: lm_fraction 1 bonds nothing"

# 2. All-LM hybrid = rptdem/linear on the shear path.
coeff="1e6 5e5 0.5 slate kappa 1e9"
run_two_spheres linear.dump pair_rptdem.in "$coeff"
run_two_spheres hybrid.dump pair_hybrid_lm.in "$coeff"
read -r dmax fmax ratio rows < <(compare linear.dump hybrid.dump 4-9)
below "$dmax" 0 "all-LM hybrid vs rptdem/linear max |diff| [N, N m]"

# 3. Bonded chain, 1 vs 2 ranks.
for newton in on off; do
  for np in 1 2; do
    $MPIRUN --allow-run-as-root --oversubscribe -np "$np" "$LMP" -in "$TESTS/hybrid_chain.in" \
      -log "chain_${newton}_$np.log" -screen none -var newton "$newton" -var px "$np" \
      -var out "chain_${newton}_$np.dump" ||
      { echo "FAIL: chain run"; tail -n 5 "chain_${newton}_$np.log"; exit 1; }
  done
  read -r dmax fmax ratio rows < <(compare "chain_${newton}_1.dump" "chain_${newton}_2.dump" 4-9)
  below "$ratio" 1e-12 "newton $newton: chain 1 vs 2 ranks difference / max value"
  diff <(thermo "chain_${newton}_1.log") <(thermo "chain_${newton}_2.log") > /dev/null ||
    { echo "FAIL: newton $newton: counts differ between 1 and 2 ranks"; exit 1; }
  echo "ok: newton $newton: counts (broken, bonded, fj, lm) at the end:" \
    "$(thermo "chain_${newton}_2.log" | tail -n 1)"
done
read -r broken < <(thermo chain_on_1.log | tail -n 1 | awk '{ print $2 }')
[ "$broken" -gt 0 ] || { echo "FAIL: no bond broke in the chain"; exit 1; }
echo "hybrid: passed"
