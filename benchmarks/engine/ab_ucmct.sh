#!/usr/bin/env bash
# A/B timing of two builds on the default UCMCT's creep phase (docs/engine.md, Performance).
#   benchmarks/engine/ab_ucmct.sh BUILD_A BUILD_B [ROUNDS] [WORK_DIR]
# Makes one checkpoint with BUILD_A (genesis of the default sample and the first creep
# checkpoint, about 73,000 steps; the short-term test is skipped, its sigma_peak and peak
# strain are given), then restarts copies of it with A and B alternately, ROUNDS times
# (default 3). Each restart runs to its second checkpoint, about 10,000 steps of the 0.5
# stage's load step and hold, on 2 threads. Prints every time, the medians and B/A, and
# fails if the two builds' histories differ (an optimisation must not change a result).
# The machine is shared and its speed drifts: only times of the same round compare.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
A="$1"; B="$2"; ROUNDS="${3:-3}"; WORK="${4:-$(mktemp -d)}"
for b in "$A" "$B"; do
  [ -x "$b/examples/ucmct/rptdem_ucmct" ] || { echo "missing $b/examples/ucmct/rptdem_ucmct" >&2; exit 1; }
done
# sigma_peak and strain at peak of the default preset's short-term test (docs/ucmct.md).
args=(--config "$ROOT/examples/ucmct/ucmct.toml" --preset default --threads 2
      --set short.run=false --set creep.peak_override=99291241.3571729
      --set creep.peak_strain_override=0.0032484190352606965)
mkdir -p "$WORK"
if [ ! -f "$WORK/ck0/restart.ckpt" ]; then
  echo "making the checkpoint with $A (about 2 minutes)..." >&2
  rc=0
  "$A/examples/ucmct/rptdem_ucmct" "${args[@]}" --out "$WORK/ck0" \
    --set checkpoint.stop_after=2 > "$WORK/ck0.log" 2>&1 || rc=$?
  [ "$rc" = 3 ] || { echo "checkpoint run ended with $rc, not 3 (see $WORK/ck0.log)" >&2; exit 1; }
fi

run() {  # run NAME BUILD -> prints wall seconds
  rm -rf "$WORK/$1"; cp -r "$WORK/ck0" "$WORK/$1"
  local t0 t1 rc=0
  t0=$(date +%s.%N)
  "$2/examples/ucmct/rptdem_ucmct" "${args[@]}" --out "$WORK/$1" --set checkpoint.stop_after=2 \
    --restart "$WORK/$1/restart.ckpt" > "$WORK/$1.log" 2>&1 || rc=$?
  t1=$(date +%s.%N)
  [ "$rc" = 3 ] || { echo "restart $1 ended with $rc, not 3 (see $WORK/$1.log)" >&2; exit 1; }
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }'
}

ta=(); tb=()
for r in $(seq 1 "$ROUNDS"); do
  x=$(run "a$r" "$A"); y=$(run "b$r" "$B")
  ta+=("$x"); tb+=("$y")
  cmp -s "$WORK/a$r/history.csv" "$WORK/b$r/history.csv" ||
    { echo "round $r: the histories of A and B differ" >&2; exit 1; }
  echo "round $r: A $x s  B $y s  B/A $(awk -v a="$x" -v b="$y" 'BEGIN { printf "%.3f", b / a }')"
done
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
ma=$(median "${ta[@]}"); mb=$(median "${tb[@]}")
echo "median: A $ma s  B $mb s  B/A $(awk -v a="$ma" -v b="$mb" 'BEGIN { printf "%.3f", b / a }')  (histories identical)"
