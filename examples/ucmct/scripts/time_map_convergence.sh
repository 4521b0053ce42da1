#!/usr/bin/env bash
# Time-map convergence (theory §7.2.0): the same seeds run at three refinement levels of the
# controls that set kappa. Level L divides by 2^L the holds' lag fraction
# (creep.lag_fraction), their quasi-static limits (creep.adapt_ru, creep.adapt_servo_tol),
# the floor of kappa (kappa.hold_min) and the load steps' kappa (kappa.ramp), and multiplies
# the load steps' length (creep.ramp_steps) by 2^L: the load steps ramp 2^L times slower in
# DEM time and last as long in lab time. Genesis and the short-term test do not depend on
# these controls, so every level starts from the same sample and sigma_peak per seed (the
# refined levels take level 0's: seed_ensemble.sh --peaks-from).
# Per level, over the seeds (examples/ucmct/scripts/seed_ensemble.sh runs them and resumes):
# each hold's mean creep strain, the mean rate on log-spaced bins of the time since the hold's
# settled start (5 per decade from 1e-3 T_k, the quasi-static part only), and the median time
# to failure of the last stage. Level L passes when halving its controls (level L+1) changes
# the creep strain of every hold below the failure stage by <= 10 %, the binned rate by
# <= 20 % (median over the bins) and the median time to failure by <= 25 %.
#   examples/ucmct/scripts/time_map_convergence.sh BUILD_DIR OUT_DIR N [--jobs J] [--levels L]
#                                                  [rptdem_ucmct options...]
# e.g. ... build out/convergence 5 --jobs 2 --preset quick
# Writes OUT/convergence_stages.csv (level,seed,stage,stress_ratio,creep_strain,
# quasi_static_lab_h,failed,collapse_strain), OUT/convergence_rates.csv (level,stage,
# bin,t_h,mean_rate_per_h,seeds), OUT/convergence.csv (the comparison of each level with the next)
# and OUT/convergence_rates.png (the binned rates of every level overlaid, per stage).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
[ $# -ge 3 ] || { echo "usage: time_map_convergence.sh BUILD_DIR OUT_DIR N [--jobs J] [--levels L] [rptdem_ucmct options...]" >&2; exit 2; }
build="$1"; out="$2"; n="$3"; shift 3
jobs=1; levels=3
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs="${2:-}"; shift 2 || { echo "time_map_convergence: --jobs needs a value" >&2; exit 2; } ;;
    --levels) levels="${2:-}"; shift 2 || { echo "time_map_convergence: --levels needs a value" >&2; exit 2; } ;;
    *) break ;;
  esac
done
[[ "$levels" =~ ^[2-9]$ ]] || { echo "time_map_convergence: --levels '$levels' must be 2 to 9 (a level and its refinement at least)" >&2; exit 2; }
mkdir -p "$out"
# The level-0 value of KEY: the config seed 1 of level 0 resolved (its preset and --set
# included), read from its config.toml.
val() {
  awk -F'[=#]' -v t="[${1%%.*}]" -v k="${1#*.}" '/^\[/ { sec = $0 } sec == t && $1 ~ "^"k" *$" { print $2 + 0 }' \
    "$out/level_0/seed_1/config.toml"
}
for l in $(seq 0 $((levels - 1))); do
  scaled=()
  if [ "$l" -gt 0 ]; then
    f=$((1 << l))
    for key in creep.lag_fraction creep.adapt_ru creep.adapt_servo_tol kappa.hold_min kappa.ramp; do
      scaled+=(--set "$key=$(awk -v x="$(val $key)" -v f="$f" 'BEGIN { printf "%.6g", x / f }')")
    done
    scaled+=(--set "creep.ramp_steps=$(( $(val creep.ramp_steps) * f ))")
  fi
  # The refined levels reuse level 0's short-term test of each seed (it does not depend on
  # these controls): the same sigma_peak, the creep stages alone.
  peaks=()
  [ "$l" -gt 0 ] && peaks=(--peaks-from "$out/level_0")
  echo "time_map_convergence: level $l ${scaled[*]}"
  "$here/seed_ensemble.sh" "$build" "$out/level_$l" "$n" --jobs "$jobs" "${peaks[@]}" "$@" "${scaled[@]}" \
    > "$out/level_$l.log"
done

# Per level and seed, the stage rows of stages.csv (stage,stress_ratio,stress_Pa,
# duration_lab_h,inst,creep,min_rate,cracks,failed,collapse_strain,t_lab_start_h,
# hold_start_lab_h,quasi_static_lab_h).
st="$out/convergence_stages.csv"
echo "level,seed,stage,stress_ratio,creep_strain,quasi_static_lab_h,failed,collapse_strain" > "$st"
for l in $(seq 0 $((levels - 1))); do
  for k in $(seq 1 "$n"); do
    awk -F, -v l="$l" -v k="$k" 'NR > 1 { print l "," k "," $1 "," $2 "," $6 "," $13 "," $9 "," $10 }' \
      "$out/level_$l/seed_$k/stages.csv" >> "$st"
  done
done

# Log-binned rates: per seed and stage, bins j of t (from the settled hold start) with edges
# 1e-3 T_k 10^(j/5) (T_k = creep.stage_lab_h) inside the quasi-static part; the rate of a bin is the strain difference
# across it (strain interpolated at its edges) over its width. Mean over the seeds per bin
# (the bins of one index, at the first seed's centre: the seeds' T_k differ by seconds).
rates="$out/convergence_rates.csv"
echo "level,stage,bin,t_h,mean_rate_per_h,seeds" > "$rates"
for l in $(seq 0 $((levels - 1))); do
  for k in $(seq 1 "$n"); do
    d="$out/level_$l/seed_$k"
    awk -F, -v stages="$d/stages.csv" -v tk="$(val creep.stage_lab_h)" '
      BEGIN {
        while ((getline line < stages) > 0) {
          if (++m == 1) continue
          split(line, f, ",")
          s = f[1]; t0[s] = f[11] + f[12]; qs[s] = f[13]
        }
      }
      NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
      { s = $c["stage"]; n[s]++; T[s, n[s]] = $c["t_lab_h"]; E[s, n[s]] = $c["axial_strain"] }
      function at(s, t,   i) {  # strain of stage s at lab time t, linear between rows
        for (i = 2; i <= n[s]; i++)
          if (T[s, i] >= t) return E[s, i - 1] + (E[s, i] - E[s, i - 1]) * (t - T[s, i - 1]) / (T[s, i] - T[s, i - 1])
        return E[s, n[s]]
      }
      END {
        for (s in t0) {
          lo = 1e-3 * tk
          for (j = 0; ; j++) {
            a = lo * 10 ^ (j / 5); b = lo * 10 ^ ((j + 1) / 5)
            if (b > qs[s] || b > tk) break
            printf "%s,%d,%.6g,%.8g\n", s, j, sqrt(a * b), (at(s, t0[s] + b) - at(s, t0[s] + a)) / (b - a)
          }
        }
      }' "$d/history.csv"
  done | awk -F, -v l="$l" '{ k = $1 "," $2; if (!(k in t)) t[k] = $3; sum[k] += $4; cnt[k]++ }
    END { for (k in sum) { split(k, f, ","); printf "%s,%s,%s,%s,%.8g,%d\n", l, f[1], f[2], t[k], sum[k] / cnt[k], cnt[k] } }' |
    sort -t, -k2,2n -k3,3n >> "$rates"
done

# Level L against level L+1: the worst relative change of a hold's mean creep strain (holds
# below the failure stage), the median relative change of the binned rate (bins every seed
# of both levels has), and the change of the median time to failure.
cmp_csv="$out/convergence.csv"
echo "level,refined,worst_hold_creep_change,median_rate_change,t_f_median_h,t_f_median_refined_h,t_f_change,pass" > "$cmp_csv"
for l in $(seq 0 $((levels - 2))); do
  r=$((l + 1))
  awk -F, -v l="$l" -v r="$r" -v n="$n" -v rates="$rates" '
    function median(v, m,   i, j, x) {  # sorts v[1..m] in place
      for (i = 2; i <= m; i++) { x = v[i]; for (j = i - 1; j >= 1 && v[j] > x; j--) v[j + 1] = v[j]; v[j + 1] = x }
      return m % 2 ? v[(m + 1) / 2] : 0.5 * (v[m / 2] + v[m / 2 + 1])
    }
    NR == 1 { next }
    { if ($3 > last) last = $3
      key = $1 "," $3; cs[key] += $5; nc[key]++
      if ($7 == 1) { tf[$1, ++nf[$1]] = $6 } }
    END {
      worst = 0
      for (s = 0; s < last; s++) {
        a = cs[l "," s] / nc[l "," s]; b = cs[r "," s] / nc[r "," s]
        if (b != 0 && (x = (a > b ? a - b : b - a) / (b > 0 ? b : -b)) > worst) worst = x
      }
      while ((getline line < rates) > 0) {
        split(line, f, ",")
        if (f[6] != n) continue
        if (f[1] == l) A[f[2], f[3]] = f[5]
        if (f[1] == r) B[f[2], f[3]] = f[5]
      }
      m = 0
      for (k in A) if ((k in B) && B[k] != 0) { x = A[k] / B[k] - 1; v[++m] = x < 0 ? -x : x }
      dr = m ? median(v, m) : -1
      for (i = 1; i <= nf[l]; i++) p[i] = tf[l, i]
      for (i = 1; i <= nf[r]; i++) q[i] = tf[r, i]
      ta = nf[l] ? median(p, nf[l]) : -1; tb = nf[r] ? median(q, nf[r]) : -1
      dt = (ta > 0 && tb > 0) ? (ta > tb ? ta - tb : tb - ta) / tb : -1
      pass = worst <= 0.10 && dr >= 0 && dr <= 0.20 && (dt < 0 || dt <= 0.25)
      printf "%d,%d,%.4g,%.4g,%.6g,%.6g,%.4g,%s\n", l, r, worst, dr, ta, tb, dt, pass ? "yes" : "no"
    }' "$st" >> "$cmp_csv"
done
column -s, -t "$cmp_csv"

# The binned rates of every level overlaid, one panel per stage (gnuplot, as the other
# figures of the project).
if command -v gnuplot > /dev/null; then
  stages=$(awk -F, 'NR > 1 { print $2 }' "$rates" | sort -un | tr '\n' ' ')
  {
    echo "set terminal pngcairo size 1200,450 font ',10'"
    echo "set output '$out/convergence_rates.png'"
    echo "set datafile separator ','"
    echo "set logscale xy; set format y '%.0e'; set key bottom left"
    echo "set xlabel 'time since the settled hold start [h]'; set ylabel 'mean strain rate [1/h]'"
    echo "set multiplot layout 1,$(echo $stages | wc -w)"
    for s in $stages; do
      echo "set title 'stage $s'"
      printf "plot"
      for l in $(seq 0 $((levels - 1))); do
        printf " '%s' using (\$1 == %d && \$2 == %d ? \$4 : 1/0):5 with linespoints title 'level %d'," "$rates" "$l" "$s" "$l"
      done
      echo ""
    done
    echo "unset multiplot"
  } | sed 's/,$//' > "$out/convergence_rates.gp"
  gnuplot "$out/convergence_rates.gp" || echo "time_map_convergence: gnuplot failed; see $out/convergence_rates.gp" >&2
fi
