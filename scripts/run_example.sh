#!/usr/bin/env bash
# Runs the main example end to end: the paper's first case, the uniaxial compression
# multistage creep test on slate (docs/ucmct.md), default preset (11,849 grains; 7 to 13
# minutes on two cores), then checks its creep signatures. Results in out/ucmct/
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
# The verdict of theory §7.2 on every signature the UCMCT asks for (JSON; docs/ucmct.md
# lists which are met); informative here, so it never fails the run. Each stage's creep is
# counted as in summary.json: from the first row whose platen stress is within
# creep.load_on_tol (0.5 %) of the stage stress and whose R_u is at most creep.static_ratio
# (1e-5: settled under the load), the values the run used. The stress trends are asked over
# every stage and over
# stages 1-3 alone, whose load steps are equal (0.1 sigma_peak; stage 0's is 0.5 from the
# genesis stress) and which all hold (docs/ucmct.md, "Why the hold signatures are not met").
setting() {  # setting KEY: the run's creep.KEY, from its summary.json
  local v
  v="$(sed -n "s/^ *\"$1\": \([-0-9.eE+]*\),\{0,1\}$/\1/p" "$out/summary.json")"
  [ -n "$v" ] || { echo "run_example: creep.$1 not found in $out/summary.json" >&2; exit 1; }
  echo "$v"
}
tol="$(setting load_on_tol)"; ratio="$(setting static_ratio)"
"$build/examples/tools/rptdem_creep_signature" "$out/history.csv" --time t_lab_h \
  --strain axial_strain --stress axial_stress_Pa --stress-target stress_target_Pa \
  --hold-tolerance "$tol" --unbalanced unbalanced_ratio --static-ratio "$ratio" \
  --cracks cracks_total --failure-column failed \
  --require primary:0-3 --require no-failure:0-3 --require no-tertiary:0-3 \
  --require secondary:0-4 --require tertiary:4 --require failure:4 --require crack-burst:4 \
  --require damage-correlation:0-4 --require creep-strain-increasing \
  --require stress-dependence --require creep-strain-increasing:1-3 \
  --require stress-dependence:1-3 --quiet -o "$out/signatures.json" > /dev/null || true
echo "run_example: results in $out (history.csv, summary.json, plots/, vtk/, signatures.json)"
