#!/usr/bin/env bash
# Scatter over realisations of the same specimen: the full run (short-term test and creep
# stages) once per seed k = 1..N, with the grain placement and the law / strength draws both
# seeded by k (sample.seed = hybrid.seed = k). sigma_peak, the stage stresses (fractions of
# each run's own sigma_peak) and the failure time all change with the realisation; this is
# the error bar the single documented run does not have (docs/ucmct.md).
# Writes OUT/seed_ensemble.csv, one row per seed and stage:
#   seed,sigma_peak_Pa,E_Pa,nu,stage,stress_ratio,creep_strain,min_strain_rate_per_h,
#   duration_lab_h,failed
# prints the mean and sample standard deviation of sigma_peak and E, and the verdict of theory
# §7.2.2 (docs/creep_signature.md, "Per ensemble"):
# - each seed judged per theory §7.2.1 as scripts/run_example.sh judges a run, plus (iv) no
#   tertiary creep below 0.7 sigma_peak (OUT/seed_k/signatures.json), and the tally: every
#   requirement met in >= 4 of 5 seeds (OUT/seed_tally.txt);
# - the seeds' stage-wise mean (OUT/mean_history.csv: the stages that held in every seed,
#   each aligned where it settles under its load; rptdem_history_mean): primary, secondary
#   and damage-strain coupling >= 0.5 in its holds, (i') creep per MPa of load step rising
#   with stress, (ii') the log-creep coefficient ~ sigma^n with n >= 2, (iv)
#   (OUT/mean_signatures.json). A failed stage has no common clock, so the mean has no
#   failure stage: its criteria are judged per seed only. Creep rupture (iii) is
#   scripts/creep_rupture.sh.
# A seed whose OUT/seed_k/summary.json exists is not run again, so an interrupted ensemble
# resumes, and seeds run by hand in parallel (same options, --out OUT/seed_k) are reused.
#   scripts/seed_ensemble.sh BUILD_DIR OUT_DIR N [--jobs J] [--peaks-from DIR]
#                            [--preset quick] [extra --set args...]
# --jobs J: J seeds at a time, each on one thread (results do not depend on the thread
#   count, docs/engine.md); default 1, on the program's default threads.
# --peaks-from DIR: creep stages only, each seed k at the sigma_peak and peak strain of
#   DIR/seed_k/summary.json (an ensemble of the same sample and LM fraction), which also
#   gives its E and nu. For settings that leave the short-term test unchanged (time map,
#   kappa bounds), at the cost of the creep stages alone.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
[ $# -ge 3 ] || { echo "usage: seed_ensemble.sh BUILD_DIR OUT_DIR N [--jobs J] [--peaks-from DIR] [rptdem_ucmct options...]" >&2; exit 2; }
build="$1"; out="$2"; n="$3"; shift 3
jobs=1; peaks=""
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs="${2:-}"; shift 2 || { echo "seed_ensemble: --jobs needs a value" >&2; exit 2; } ;;
    --peaks-from) peaks="${2:-}"; shift 2 || { echo "seed_ensemble: --peaks-from needs a value" >&2; exit 2; } ;;
    *) break ;;
  esac
done
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "seed_ensemble: N = '$n' is not a positive integer (seeds)" >&2; exit 2; }
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "seed_ensemble: --jobs '$jobs' is not a positive integer (runs at a time)" >&2; exit 2; }
exe="$build/examples/ucmct/rptdem_ucmct"
tools="$build/examples/tools"
for x in "$exe" "$tools/rptdem_creep_signature" "$tools/rptdem_history_mean"; do
  [ -x "$x" ] || { echo "seed_ensemble: $x not found; build it first: cmake --build $build --target rptdem_ucmct rptdem_creep_signature rptdem_history_mean" >&2; exit 2; }
done
source "$here/scripts/verdict_args.sh"
# num FILE KEY: a number from summary.json (one line per key, the keys used here unique there).
num() { ucmct_value "$1" "$2"; }
# The history columns, as scripts/run_example.sh names them.
cols=(--time t_lab_h --strain axial_strain --stress axial_stress_Pa
      --stress-target stress_target_Pa --cracks cracks_total --failure-column failed
      --unbalanced unbalanced_ratio)
# --peaks-from: every seed's short-term result must be there before anything runs.
if [ -n "$peaks" ]; then
  for k in $(seq 1 "$n"); do
    j="$peaks/seed_$k/summary.json"
    [ -f "$j" ] || { echo "seed_ensemble: --peaks-from: $j not found" >&2; exit 2; }
    p="$(num "$j" sigma_peak_Pa)"
    awk -v p="$p" 'BEGIN { exit !(p > 0) }' ||
      { echo "seed_ensemble: --peaks-from: sigma_peak_Pa = '$p' Pa in $j is not positive" >&2; exit 2; }
  done
fi
mkdir -p "$out"
csv="$out/seed_ensemble.csv"
echo "seed,sigma_peak_Pa,E_Pa,nu,stage,stress_ratio,creep_strain,min_strain_rate_per_h,duration_lab_h,failed" > "$csv"
# The seeds to run: those without a summary.json.
threads=()
if [ "$jobs" -gt 1 ]; then
  case " $* " in *" --threads "*) ;; *) threads=(--threads 1) ;; esac
fi
seed_cmd() {  # seed_cmd K ARGS...: seed K's command line, into the array cmd
  local k="$1" extra=()
  shift
  if [ -n "$peaks" ]; then
    local j="$peaks/seed_$k/summary.json"
    extra=(--set short.run=false --set creep.peak_override="$(num "$j" sigma_peak_Pa)"
           --set creep.peak_strain_override="$(num "$j" strain_at_peak)")
  fi
  # A seed folder without summary.json holds an interrupted run: it is replaced (the
  # program moves it to seed_K.previous; one still running is refused, not replaced).
  [ -d "$out/seed_$k" ] && extra+=(--force)
  cmd=("$exe" --config "$here/ucmct.toml" --quiet --out "$out/seed_$k" "${threads[@]}"
       --set sample.seed="$k" --set hybrid.seed="$k" "${extra[@]}" "$@")
}
# Background seeds ignore SIGINT (no job control in a script): on an interrupt, or when a
# failed seed ends the script (set -e), stop the others instead of leaving them running.
# The jobs are the program itself, not a subshell around it, so the kill reaches it.
# (A no-op on a normal exit, where every seed has been waited for; the exit code is kept.)
stop_seeds() { local p; p="$(jobs -p)"; [ -z "$p" ] || kill $p 2> /dev/null || true; }
trap stop_seeds EXIT
running=0
for k in $(seq 1 "$n"); do
  [ -f "$out/seed_$k/summary.json" ] && continue
  seed_cmd "$k" "$@"
  if [ "$jobs" -eq 1 ]; then
    "${cmd[@]}"
  else
    "${cmd[@]}" &
    running=$((running + 1))
    if [ "$running" -ge "$jobs" ]; then wait -n; running=$((running - 1)); fi
  fi
done
while [ "$running" -gt 0 ]; do wait -n; running=$((running - 1)); done
# Creep counted as summary.json counts it: from the load on (creep.load_on_tol), once the
# specimen has settled under it (creep.static_ratio), with the values the seeds ran with.
hold=(--hold-tolerance "$(ucmct_setting "$out/seed_1" load_on_tol 0.005)"
      --static-ratio "$(ucmct_setting "$out/seed_1" static_ratio 1e-5)")
histories=()
for k in $(seq 1 "$n"); do
  d="$out/seed_$k"
  [ -f "$d/summary.json" ] || { echo "seed_ensemble: seed $k left no $d/summary.json" >&2; exit 1; }
  histories+=("$d/history.csv")
  # The short-term numbers, then the stage rows from stages.csv (stage,stress_ratio,
  # stress_Pa,duration_lab_h,inst,creep,min_rate,cracks,failed).
  j="$d/summary.json"
  [ -n "$peaks" ] && j="$peaks/seed_$k/summary.json"
  st="$(num "$j" sigma_peak_Pa),$(num "$j" young_modulus_Pa),$(num "$j" poisson_ratio)"
  awk -F, -v k="$k" -v st="$st" 'NR > 1 { print k "," st "," $1 "," $2 "," $6 "," $7 "," $4 "," $9 }' \
    "$d/stages.csv" >> "$csv"
  # theory §7.2.1 and (iv), as JSON (the tally below counts them).
  ucmct_columns "$d"; ucmct_per_run "$d"; ucmct_below "$d" 0.7
  "$tools/rptdem_creep_signature" "$d/history.csv" "${columns[@]}" "${per_run[@]}" \
    "${below[@]}" --quiet -o "$d/signatures.json" > /dev/null || true
done
# Mean and sample standard deviation over the seeds (one row per seed: its first stage).
awk -F, 'NR > 1 && $5 == 0 { n++; p += $2; pp += $2 * $2; e += $3; ee += $3 * $3
    if (n == 1 || $2 < lo) lo = $2; if (n == 1 || $2 > hi) hi = $2 }
  END { if (n == 0) exit 1
    sp = n > 1 ? sqrt((pp - p * p / n) / (n - 1)) : 0; se = n > 1 ? sqrt((ee - e * e / n) / (n - 1)) : 0
    printf "sigma_peak: mean %.4g MPa, sd %.3g MPa, min %.4g, max %.4g (%d seeds)\n", p / n * 1e-6, sp * 1e-6, lo * 1e-6, hi * 1e-6, n
    printf "E: mean %.4g GPa, sd %.3g GPa\n", e / n * 1e-9, se * 1e-9 }' "$csv"
cat "$csv"
# Informative, like scripts/run_example.sh: a signature not met does not fail the script.
verdicts=()
for k in $(seq 1 "$n"); do verdicts+=("$out/seed_$k/signatures.json"); done
echo "seed_ensemble: theory §7.2.1 and (iv) per seed, each in >= 4 of 5 seeds (§7.2.2):"
"$tools/rptdem_creep_signature" --tally "${verdicts[@]}" > "$out/seed_tally.txt" || true
cat "$out/seed_tally.txt"
if [ "$n" -ge 2 ]; then
  # No stage held in every seed (a single-stage rupture run): there is no mean to judge.
  if ! "$tools/rptdem_history_mean" "${histories[@]}" "${cols[@]}" "${hold[@]}" \
    -o "$out/mean_history.csv"; then
    echo "seed_ensemble: no mean history (no stage held in every seed)"
    exit 0
  fi
  ucmct_below "$out/seed_1" 0.7
  holds=$(( $(wc -l < "$out/seed_1/stages.csv") - 2 ))  # the stages below the last
  mean=(--require creep-per-step --require stress-exponent "${below[@]}")
  if [ "$holds" -ge 1 ]; then
    h=0; [ "$holds" -eq 1 ] || h="0-$((holds - 1))"
    mean=(--require primary:$h --require secondary:$h --require hold-coupling:$h "${mean[@]}")
  fi
  echo "seed_ensemble: theory §7.2.2 on the seeds' mean:"
  "$tools/rptdem_creep_signature" "$out/mean_history.csv" "${cols[@]}" "${hold[@]}" \
    --stress-per-mpa 1e6 "${mean[@]}" --quiet --table -o "$out/mean_signatures.json" || true
fi
