#!/usr/bin/env bash
# Time-map convergence (theory §1.6.5, 1.6.8, 7.2.0): the same stages run with
# the adaptive kappa of the holds bounded by [KMIN, K] and by [KMIN / 4, K / 4]
# (kappa.hold_min, kappa.hold_max), the ramps' kappa (kappa.ramp), the controller's
# quasi-static limits (R_u, servo error; both about proportional to kappa) and its lag cap (creep.lag_fraction; the cap is proportional to it) divided by 4 too,
# so that every kappa of the run is 4x smaller: about 4x the steps, the same lab time. The
# creep strain per stage must change by less than 10 % (quasi-static equivalence). Prints a
# markdown table and writes OUT/kappa_convergence.csv.
#   scripts/kappa_convergence.sh BUILD_DIR OUT_DIR PEAK_PA PEAK_STRAIN K KMIN [RATIOS] [extra --set args...]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$1"; out="$2"; peak="$3"; peak_strain="$4"; k="$5"; kmin="$6"; ratios="${7:-[0.5,0.7]}"
shift 7 || shift $#
exe="$build/examples/ucmct/rptdem_ucmct"
k4=$(awk -v k="$k" 'BEGIN { printf "%.6g", k / 4 }')
# A value (TABLE.KEY) of the resolved config the first run wrote (its preset and --set
# included).
val() {
  awk -F'[=#]' -v t="[${1%%.*}]" -v k="${1#*.}" '/^\[/ { sec = $0 } sec == t && $1 ~ "^"k" *$" { print $2 + 0 }' \
    "$out/kappa_$k/config.toml"
}
kmin4=$(awk -v k="$kmin" 'BEGIN { printf "%.6g", k / 4 }')
mkdir -p "$out"
for kk in "$k" "$k4"; do
  scaled=()
  if [ "$kk" != "$k" ]; then  # the ramps, the controller's limits and its lag cap too
    for key in kappa.ramp creep.adapt_ru creep.adapt_servo_tol creep.lag_fraction; do
      scaled+=(--set "$key=$(awk -v x="$(val $key)" 'BEGIN { printf "%.6g", x / 4 }')")
    done
  fi
  km=$kmin; [ "$kk" = "$k" ] || km=$kmin4
  t0=$SECONDS; "$exe" --config "$here/ucmct.toml" --quiet \
    --out "$out/kappa_$kk" --set kappa.hold_max="$kk" --set kappa.hold_min="$km" "${scaled[@]}" \
    --set short.run=false \
    --set creep.peak_override="$peak" --set creep.peak_strain_override="$peak_strain" \
    --set "creep.ratios=$ratios" "$@"
  echo "kappa=$kk wall $((SECONDS - t0)) s"
done
paste -d, "$out/kappa_$k/stages.csv" "$out/kappa_$k4/stages.csv" | awk -F, -v a="$k" -v b="$k4" '
  NR == 1 { print "stage,stress_ratio,creep_strain_k" a ",creep_strain_k" b ",rel_change,inst_k" a ",inst_k" b ",failed_k" a ",failed_k" b; next }
  { rc = ($6 != 0) ? ($15 - $6) / $6 : 0; print $1 "," $2 "," $6 "," $15 "," rc "," $5 "," $14 "," $9 "," $18 }' \
  > "$out/kappa_convergence.csv"
echo "| stage | sigma/sigma_peak | creep strain, kappa=$k | creep strain, kappa=$k4 | change |"
echo "|---|---|---|---|---|"
awk -F, 'NR > 1 { printf "| %d | %.2f | %.4g | %.4g | %+.1f %% |\n", $1, $2, $3, $4, 100 * $5 }' "$out/kappa_convergence.csv"
