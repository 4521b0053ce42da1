#!/usr/bin/env bash
# Creep rupture (theory §7.2.2 (iii)): single-stage creep runs of the same samples at several
# stresses where the specimen settles (default 0.80, 0.85, 0.90 sigma_peak), N seeds each.
# The median time to failure must decrease strictly with stress; the script reports the
# least-squares line ln t_f = a + b sigma/sigma_peak through the medians and plots it.
# Each stress is an ensemble of seed_ensemble.sh (OUT/r_RATIO/: one run per seed 1..N with
# creep.ratios=[RATIO], its per-seed signatures and their tally; an interrupted study
# resumes), so --jobs and --peaks-from act as there: --peaks-from DIR runs the creep stage
# alone at each seed's sigma_peak and peak strain of DIR/seed_k/summary.json (e.g. the
# seed_ensemble.sh output of the same preset), skipping the short-term test.
#   scripts/creep_rupture.sh BUILD_DIR OUT_DIR N [--ratios "0.80 0.85 0.90"] [--jobs J]
#                            [--peaks-from DIR] [rptdem_ucmct options...]
# Writes OUT/creep_rupture.csv (ratio,seed,sigma_peak_Pa,failed,t_f_h: t_f the stage's
# duration, its lab time to failure, when it failed; a run that held its T_k is censored,
# t_f > T_k), OUT/creep_rupture_medians.csv (ratio,runs,failed,median_t_f_h; "inf" when
# half the runs or more held), OUT/creep_rupture.png and .gp (gnuplot); prints the verdict.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
usage="usage: creep_rupture.sh BUILD_DIR OUT_DIR N [--ratios \"R1 R2 ...\"] [--jobs J] [--peaks-from DIR] [rptdem_ucmct options...]"
[ $# -ge 3 ] || { echo "$usage" >&2; exit 2; }
build="$1"; out="$2"; n="$3"; shift 3
ratios="0.80 0.85 0.90"; pass=()
while [ $# -gt 0 ]; do
  case "$1" in
    --ratios) ratios="${2:-}"; shift 2 || { echo "creep_rupture: --ratios needs a value" >&2; exit 2; } ;;
    --jobs|--peaks-from) [ $# -ge 2 ] || { echo "creep_rupture: $1 needs a value" >&2; exit 2; }
      pass+=("$1" "$2"); shift 2 ;;
    *) break ;;
  esac
done
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "creep_rupture: N = '$n' is not a positive integer (seeds)" >&2; exit 2; }
count=0
for r in $ratios; do
  awk -v r="$r" 'BEGIN { exit !(r > 0 && r < 1) }' ||
    { echo "creep_rupture: --ratios: '$r' is not a stress ratio in (0, 1) (sigma / sigma_peak)" >&2; exit 2; }
  count=$((count + 1))
done
[ "$count" -ge 2 ] || { echo "creep_rupture: --ratios '$ratios': at least two stresses" >&2; exit 2; }
command -v gnuplot > /dev/null || echo "creep_rupture: gnuplot not found: no plot" >&2
mkdir -p "$out"
csv="$out/creep_rupture.csv"
echo "ratio,seed,sigma_peak_Pa,failed,t_f_h" > "$csv"
for r in $ratios; do
  d="$out/r_$r"
  mkdir -p "$d"
  echo "creep_rupture: $r sigma_peak, $n seeds ($d/ensemble.log)"
  bash "$here/scripts/seed_ensemble.sh" "$build" "$d" "$n" "${pass[@]}" \
    --set "creep.ratios=[$r]" "$@" > "$d/ensemble.log" 2>&1 ||
    { echo "creep_rupture: the runs at $r failed to complete (see $d/ensemble.log)" >&2; exit 1; }
  # seed_ensemble.csv: seed,sigma_peak_Pa,E_Pa,nu,stage,stress_ratio,creep_strain,
  # min_strain_rate_per_h,duration_lab_h,failed
  awk -F, -v r="$r" 'NR > 1 { print r "," $1 "," $2 "," $10 "," $9 }' "$d/seed_ensemble.csv" >> "$csv"
done
# Medians over the seeds, a run that held counting as t_f = inf (longer than its T_k).
awk -F, 'NR > 1 { k = $1; n[k]++; f[k] += $4; t[k, n[k]] = ($4 == 1 ? $5 : "inf") }
  END {
    print "ratio,runs,failed,median_t_f_h"
    for (k in n) {
      m = n[k]
      for (i = 1; i <= m; i++) v[i] = (t[k, i] == "inf" ? 1e300 : t[k, i] + 0)
      for (i = 2; i <= m; i++) { x = v[i]; j = i - 1; while (j >= 1 && v[j] > x) { v[j + 1] = v[j]; j-- } v[j + 1] = x }
      med = (m % 2 == 1) ? v[(m + 1) / 2] : 0.5 * (v[m / 2] + v[m / 2 + 1])
      printf "%s,%d,%d,%s\n", k, m, f[k], (med >= 1e299 ? "inf" : sprintf("%.6g", med))
    }
  }' "$csv" | { read -r header; echo "$header"; sort -t, -k1,1g; } > "$out/creep_rupture_medians.csv"
# The verdict: strictly decreasing medians; the line ln t_f = a + b ratio through the finite ones.
verdict="$(awk -F, 'NR > 1 { r[++m] = $1; t[m] = $4 }
  END {
    ok = m >= 2
    for (i = 2; i <= m; i++) {
      if (t[i] == "inf") ok = 0
      else if (t[i - 1] != "inf" && !(t[i] + 0 < t[i - 1] + 0)) ok = 0
    }
    for (i = 1; i <= m; i++) if (t[i] != "inf") { x = r[i]; y = log(t[i]); p++; sx += x; sy += y; sxx += x * x; sxy += x * y; syy += y * y }
    if (p >= 2 && sxx - sx * sx / p > 0) {
      b = (sxy - sx * sy / p) / (sxx - sx * sx / p); a = (sy - b * sx) / p
      vy = syy - sy * sy / p; r2 = vy > 0 ? (sxy - sx * sy / p) ^ 2 / ((sxx - sx * sx / p) * vy) : 1
      fit = sprintf("ln t_f[h] = %.4g %+.4g sigma/sigma_peak (R^2 %.3g, %d stresses)", a, b, r2, p)
      line = sprintf("%.8g|%.8g", a, b)
    } else { fit = "no fit (fewer than two stresses with a median failure time)"; line = "|" }
    printf "%s|%s|%s\n", ok ? "met" : "NOT MET", fit, line
  }' "$out/creep_rupture_medians.csv")"
IFS='|' read -r met fit a b <<< "$verdict"
if command -v gnuplot > /dev/null; then
  {
    echo "set terminal pngcairo size 900,600; set output '$out/creep_rupture.png'"
    echo "set datafile separator ','; set grid; set logscale y; set key top right; set offsets 0.02, 0.02, 0, 0"
    echo "set xlabel 'stage stress / sigma_{peak}'; set ylabel 'time to failure t_f [h]'"
    echo "set title 'creep rupture: single-stage runs, $n seeds a stress (open: held T_k)'"
    echo "plot '$csv' using 1:(column(4) == 1 ? column(5) : 1/0) with points pt 7 title 'failed', \\"
    echo "     '' using 1:(column(4) == 0 ? column(5) : 1/0) with points pt 6 ps 1.5 title 'held (t_f > T_k)', \\"
    printf "     '%s' using 1:(strcol(4) eq 'inf' ? 1/0 : column(4)) with linespoints lw 2 pt 5 title 'median t_f'" \
      "$out/creep_rupture_medians.csv"
    if [ -n "$a" ]; then
      echo ", \\"
      printf "     exp(%s + %s * x) with lines dashtype 2 title 'ln t_f fit'" "$a" "$b"
    fi
    echo
  } > "$out/creep_rupture.gp"
  gnuplot "$out/creep_rupture.gp" || echo "creep_rupture: gnuplot failed: no plot" >&2
fi
cat "$out/creep_rupture_medians.csv"
echo "creep rupture (theory §7.2.2 (iii)), median t_f strictly decreasing with stress: $met"
echo "  $fit"
