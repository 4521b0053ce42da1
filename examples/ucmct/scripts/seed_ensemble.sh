#!/usr/bin/env bash
# Scatter over realisations of the same specimen: the full run (short-term test and creep
# stages) once per seed k = 1..N, with the grain placement and the law / strength draws both
# seeded by k (sample.seed = hybrid.seed = k). sigma_peak, the stage stresses (fractions of
# each run's own sigma_peak) and the failure time all change with the realisation; this is
# the error bar the single documented run does not have (docs/ucmct.md).
# Writes OUT/seed_ensemble.csv, one row per seed and stage:
#   seed,sigma_peak_Pa,E_Pa,nu,stage,stress_ratio,creep_strain,min_strain_rate_per_h,
#   duration_lab_h,failed
# and prints the mean and sample standard deviation of sigma_peak and E.
#   scripts/seed_ensemble.sh BUILD_DIR OUT_DIR N [--preset quick] [extra --set args...]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$1"; out="$2"; n="$3"; shift 3
exe="$build/examples/ucmct/rptdem_ucmct"
mkdir -p "$out"
csv="$out/seed_ensemble.csv"
echo "seed,sigma_peak_Pa,E_Pa,nu,stage,stress_ratio,creep_strain,min_strain_rate_per_h,duration_lab_h,failed" > "$csv"
# num FILE KEY: a number from summary.json (one line per key, the keys used here unique there).
num() { sed -n "s/^ *\"$2\": \([-0-9.eE+]*\),\{0,1\}$/\1/p" "$1"; }
for k in $(seq 1 "$n"); do
  d="$out/seed_$k"
  "$exe" --config "$here/ucmct.toml" --quiet --out "$d" \
    --set sample.seed="$k" --set hybrid.seed="$k" "$@"
  # The short-term numbers, then the stage rows from stages.csv (stage,stress_ratio,
  # stress_Pa,duration_lab_h,inst,creep,min_rate,cracks,failed).
  j="$d/summary.json"
  st="$(num "$j" sigma_peak_Pa),$(num "$j" young_modulus_Pa),$(num "$j" poisson_ratio)"
  awk -F, -v k="$k" -v st="$st" 'NR > 1 { print k "," st "," $1 "," $2 "," $6 "," $7 "," $4 "," $9 }' \
    "$d/stages.csv" >> "$csv"
done
# Mean and sample standard deviation over the seeds (one row per seed: its first stage).
awk -F, 'NR > 1 && $5 == 0 { n++; p += $2; pp += $2 * $2; e += $3; ee += $3 * $3
    if (n == 1 || $2 < lo) lo = $2; if (n == 1 || $2 > hi) hi = $2 }
  END { if (n == 0) exit 1
    sp = n > 1 ? sqrt((pp - p * p / n) / (n - 1)) : 0; se = n > 1 ? sqrt((ee - e * e / n) / (n - 1)) : 0
    printf "sigma_peak: mean %.4g MPa, sd %.3g MPa, min %.4g, max %.4g (%d seeds)\n", p / n * 1e-6, sp * 1e-6, lo * 1e-6, hi * 1e-6, n
    printf "E: mean %.4g GPa, sd %.3g GPa\n", e / n * 1e-9, se * 1e-9 }' "$csv"
cat "$csv"
