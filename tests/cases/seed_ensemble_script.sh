#!/usr/bin/env bash
# ctest ucmct_seed_ensemble: examples/ucmct/scripts/seed_ensemble.sh.
#   seed_ensemble_script.sh SCRIPT BUILD_DIR WORK_DIR
# 1. Bad arguments exit 2 with a message naming the argument, before any output is made.
# 2. One reduced quick seed (one 2 h stage at 0.7), then the same seed's creep stage alone
#    with --peaks-from: at an unchanged setting the rerun's stages.csv must equal the full
#    run's byte for byte (the overrides carry sigma_peak and peak strain at full precision),
#    and the ensemble CSV must carry the full run's E and nu.
set -uo pipefail
script="$1"; build="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
fail=0
expect_2() {  # expect_2 PATTERN ARGS...: exit code 2, PATTERN in stderr, no output directory
  local pattern="$1"; shift
  local err rc=0
  err="$(bash "$script" "$build" "$work/bad" "$@" 2>&1 >/dev/null)" || rc=$?
  if [ "$rc" != 2 ] || ! grep -qF -- "$pattern" <<<"$err" || [ -e "$work/bad" ]; then
    echo "FAIL: seed_ensemble.sh $* gave rc=$rc, stderr: $err" >&2; fail=1
  fi
}
expect_2 "N = '0'" 0
expect_2 "N = 'two'" two
expect_2 "--jobs '0'" 1 --jobs 0
expect_2 "--jobs needs a value" 1 --jobs
expect_2 "$work/none/seed_1/summary.json not found" 1 --peaks-from "$work/none"
mkdir -p "$work/zero/seed_1"
printf '{\n  "short_term": {\n    "sigma_peak_Pa": 0.0,\n    "strain_at_peak": 0.003\n  }\n}\n' \
  > "$work/zero/seed_1/summary.json"
expect_2 "sigma_peak_Pa = '0.0' Pa" 1 --peaks-from "$work/zero"

reduced=(--preset quick --set creep.ratios=[0.7] --set creep.stage_lab_h=2.0)
bash "$script" "$build" "$work/full" 1 "${reduced[@]}" > "$work/full.log" 2>&1 ||
  { echo "FAIL: full run (see $work/full.log)" >&2; exit 1; }
bash "$script" "$build" "$work/rerun" 1 --jobs 2 --peaks-from "$work/full" "${reduced[@]}" \
  > "$work/rerun.log" 2>&1 || { echo "FAIL: rerun (see $work/rerun.log)" >&2; exit 1; }
grep -q '"ran": false' "$work/rerun/seed_1/summary.json" ||
  { echo "FAIL: the rerun ran the short-term test" >&2; fail=1; }
cmp "$work/full/seed_1/stages.csv" "$work/rerun/seed_1/stages.csv" ||
  { echo "FAIL: the rerun's stages.csv differs from the full run's" >&2; fail=1; }
cmp "$work/full/seed_ensemble.csv" "$work/rerun/seed_ensemble.csv" ||
  { echo "FAIL: the rerun's seed_ensemble.csv (sigma_peak, E, nu, stages) differs" >&2; fail=1; }
exit "$fail"
