#!/usr/bin/env bash
# Runs the main example end to end: the paper's first case, the uniaxial compression
# multistage creep test on slate (docs/ucmct.md), default preset (11,849 grains; its run
# time under the current time-map controller is not yet measured: docs/time_map.md, Cost),
# then checks its creep signatures. Results in out/ucmct/
# (override with RPTDEM_OUT). Installs what is missing, builds, runs. A second run into the
# same folder is refused; `bash scripts/run_example.sh --force` moves the first to
# out/ucmct.previous.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
jobs=$(nproc 2> /dev/null || echo 2)
build=${RPTDEM_BUILD_DIR:-build}
out=${RPTDEM_OUT:-out/ucmct}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRPTDEM_NATIVE=ON > /dev/null
cmake --build "$build" -j "$jobs" --target rptdem_ucmct rptdem_creep_signature
"$build/examples/ucmct/rptdem_ucmct" --config examples/ucmct/ucmct.toml --preset default \
  --out "$out" "$@"
# The per-run verdict of theory §7.2.1 (docs/creep_signature.md): signatures.json, and a
# table of it at the end. Each stage's creep is counted as in summary.json (from the settled
# hold start), and only while the run is quasi-static (R_u <= 1e-3, kappa above its floor);
# a collapse at the kappa floor is the failure event, its strain kept apart. Informative: a
# signature not met does not fail the run.
source examples/ucmct/scripts/verdict_args.sh
ucmct_columns "$out"
ucmct_per_run "$out"
echo "run_example: the creep signatures of theory §7.2.1 (per run):"
"$build/examples/tools/rptdem_creep_signature" "$out/history.csv" "${columns[@]}" \
  "${per_run[@]}" --quiet --table -o "$out/signatures.json" || true
echo "run_example: results in $out (history.csv, summary.json, plots/, vtk/, signatures.json)"
