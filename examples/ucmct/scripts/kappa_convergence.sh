#!/usr/bin/env bash
# Time-map convergence (issue 5 item 8; physics.md 1.6.5, 1.6.8): the same stages run with
# kappa = K and K / 4 (4x the steps per stage, the same lab time); the creep strain per stage
# must change by less than 10 % (quasi-static equivalence). Prints a markdown table and
# writes OUT/kappa_convergence.csv.
#   scripts/kappa_convergence.sh BUILD_DIR OUT_DIR PEAK_PA K [RATIOS] [extra --set args...]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$1"; out="$2"; peak="$3"; k="$4"; ratios="${5:-[0.5,0.7]}"; shift 5 || shift $#
exe="$build/examples/ucmct/rptdem_ucmct"
k4=$(awk -v k="$k" 'BEGIN { printf "%.6g", k / 4 }')
mkdir -p "$out"
for kk in "$k" "$k4"; do
  t0=$SECONDS; "$exe" --config "$here/ucmct.toml" --quiet \
    --out "$out/kappa_$kk" --set host.kappa="$kk" --set short.run=false \
    --set creep.peak_override="$peak" --set "creep.ratios=$ratios" "$@"
  echo "kappa=$kk wall $((SECONDS - t0)) s"
done
paste -d, "$out/kappa_$k/stages.csv" "$out/kappa_$k4/stages.csv" | awk -F, -v a="$k" -v b="$k4" '
  NR == 1 { print "stage,stress_ratio,creep_strain_k" a ",creep_strain_k" b ",rel_change,inst_k" a ",inst_k" b ",failed_k" a ",failed_k" b; next }
  { rc = ($6 != 0) ? ($15 - $6) / $6 : 0; print $1 "," $2 "," $6 "," $15 "," rc "," $5 "," $14 "," $9 "," $18 }' \
  > "$out/kappa_convergence.csv"
echo "| stage | sigma/sigma_peak | creep strain, kappa=$k | creep strain, kappa=$k4 | change |"
echo "|---|---|---|---|---|"
awk -F, 'NR > 1 { printf "| %d | %.2f | %.4g | %.4g | %+.1f %% |\n", $1, $2, $3, $4, 100 * $5 }' "$out/kappa_convergence.csv"
