#!/usr/bin/env bash
# Sensitivity of creep strain to the LM fraction (theory §4, 7.2
# "model-control trends"): one single-stage creep run (the calibration UCCT) per LM fraction
# r_LM in {0, 0.05, 0.10, 0.20, 0.30}, all at the same absolute stage stress, so only the
# law assignment changes. Writes OUT/lm_sweep.csv (r_LM, creep strain, instantaneous strain,
# min rate, failed), OUT/lm_fraction_sweep.png (axial strain against lab time) and
# OUT/lm_sweep_creep_strain.png (creep strain against r_LM).
#   scripts/lm_fraction_sweep.sh BUILD_DIR OUT_DIR PEAK_PA [RATIO] [extra --set args...]
# PEAK_PA: sigma_peak of the reference sample (summary.json short_term.sigma_peak_Pa).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$1"; out="$2"; peak="$3"; ratio="${4:-0.7}"; shift 4 || shift $#
exe="$build/examples/ucmct/rptdem_ucmct"
mkdir -p "$out"
echo "r_lm,stress_Pa,instantaneous_strain,creep_strain,min_strain_rate_per_h,failed" > "$out/lm_sweep.csv"
plots=()
for r in 0 0.05 0.1 0.2 0.3; do
  d="$out/lm_$r"
  "$exe" --config "$here/ucmct.toml" --quiet --out "$d" --set hybrid.lm_fraction="$r" \
    --set short.run=false --set creep.peak_override="$peak" --set "creep.ratios=[$ratio]" "$@"
  # stages.csv: stage,stress_ratio,stress_Pa,duration_lab_h,inst,creep,min_rate,cracks,failed
  awk -F, -v r="$r" 'NR == 2 { print r "," $3 "," $5 "," $6 "," $7 "," $9 }' "$d/stages.csv" >> "$out/lm_sweep.csv"
  plots+=("'$d/history.csv' using (column(\"t_lab_h\")):(100*column(\"axial_strain\")) with lines title 'r_{LM} = $r'")
done
{
  echo "set terminal pngcairo size 1000,650; set output '$out/lm_fraction_sweep.png'"
  echo "set datafile separator ','; set key top left; set grid"
  echo "set xlabel 't_{lab} [h]'; set ylabel 'axial strain [%]'"
  echo "set title 'single-stage creep at $ratio x sigma_{peak} ($peak Pa): LM fraction'"
  printf 'plot %s\n' "$(IFS=,; echo "${plots[*]}")"
} > "$out/lm_fraction_sweep.gp"
gnuplot "$out/lm_fraction_sweep.gp"
# The sensitivity itself: creep strain of the stage (to failure where it failed) against r_LM.
{
  echo "set terminal pngcairo size 800,550; set output '$out/lm_sweep_creep_strain.png'"
  echo "set datafile separator ','; set grid; set logscale y; set key top left"
  echo "set xlabel 'LM fraction r_{LM}'; set ylabel 'creep strain of the stage [-]'"
  echo "set title 'creep strain at $ratio x sigma_{peak} in 24 h against r_{LM} (open: failed, to failure)'"
  echo "plot '$out/lm_sweep.csv' using 1:(column(6) == 0 ? column(4) : 1/0) with linespoints pt 7 title 'held 24 h', \\"
  echo "     '' using 1:(column(6) == 1 ? column(4) : 1/0) with points pt 6 ps 2 title 'failed'"
} > "$out/lm_sweep_creep_strain.gp"
gnuplot "$out/lm_sweep_creep_strain.gp"
cat "$out/lm_sweep.csv"
