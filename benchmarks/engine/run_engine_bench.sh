#!/usr/bin/env bash
# Engine benchmark side by side with LAMMPS (docs/engine.md).
#   benchmarks/engine/run_engine_bench.sh [BUILD_DIR] [REPETITIONS]
# Builds nothing: BUILD_DIR (default build-bench) must hold benchmarks/engine/rptdem_bench_engine.
# LAMMPS inputs: benchmarks/engine/lammps/prep.in builds the 3D packing once (50,000
# spheres), bench.in times gran/hooke/history on it; the engine reads the same packing.
# Without `lmp` on PATH LAMMPS is skipped with a message (the engine then uses its own
# lattice packing).
# Prints medians: seconds per contact-step and per particle-step, 1 thread, 2 threads fixed
# and 2 threads at the engine's choice (team "auto", engine/thread_team.hpp), and the ratio
# rptdem / LAMMPS per contact-step on the same 3D packing. The repetitions of the cases are
# interleaved at random, and the load average is printed before and after: a shared
# machine's other work slows the 2-thread rows first (docs/performance.md).
# Environment: BENCH_FILTER=REGEX runs only the matching engine cases; LAMMPS_TIMING=0 skips
# the LAMMPS timings (the packing is still built once, or reused); COMPETE=N runs N busy
# processes (`yes > /dev/null`) beside the engine timings, as other users of a shared
# machine would.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BUILD="${1:-$ROOT/build-bench}"
REPS="${2:-5}"
BIN="$BUILD/benchmarks/engine/rptdem_bench_engine"
LMP_IN="$ROOT/benchmarks/engine/lammps"
WORK="$BUILD/bench-engine-work"
mkdir -p "$WORK"
[ -x "$BIN" ] || { echo "missing $BIN: build target rptdem_bench_engine first" >&2; exit 1; }

have_lmp=0
if command -v lmp >/dev/null 2>&1; then
  have_lmp=1
else
  echo "LAMMPS skipped: need 'lmp' on PATH (Debian package lammps)" >&2
fi

DATA=""
if [ $have_lmp = 1 ]; then
  DATA="$WORK/packing_50k.data"
  if [ ! -f "$DATA" ]; then
    echo "building the 50k-sphere packing with LAMMPS (prep.in, once)..." >&2
    (cd "$WORK" && lmp -in "$LMP_IN/prep.in" -var nx 50 -var ny 40 -var nz 25 -var file packing_50k \
       -log prep.log -screen none)
  fi
fi

COMPETITORS=()
stop_competitors() {
  for p in "${COMPETITORS[@]}"; do kill "$p" 2>/dev/null || true; done
  COMPETITORS=()
}
trap stop_competitors EXIT
for _ in $(seq 1 "${COMPETE:-0}"); do
  yes > /dev/null &
  COMPETITORS+=("$!")
done
if [ "${COMPETE:-0}" -gt 0 ]; then echo "with ${COMPETE} competing busy process(es)"; fi
echo "rptdem engine ($REPS interleaved repetitions, medians)..." >&2
echo "load average before: $(cat /proc/loadavg)"
RPTDEM_BENCH_DATA="$DATA" "$BIN" --benchmark_repetitions="$REPS" \
  --benchmark_enable_random_interleaving=true ${BENCH_FILTER:+--benchmark_filter="$BENCH_FILTER"} \
  --benchmark_report_aggregates_only=true --benchmark_format=json > "$WORK/engine.json"
echo "load average after:  $(cat /proc/loadavg)"
stop_competitors

LMP_PAIR=(); LMP_STEP=(); LMP_C=""
if [ $have_lmp = 1 ] && [ "${LAMMPS_TIMING:-1}" != 0 ]; then
  for t in 1 2; do
    for r in $(seq 1 "$REPS"); do
      log="lmp_t${t}_r${r}.log"
      if [ "$t" = 1 ]; then
        (cd "$WORK" && lmp -in "$LMP_IN/bench.in" -var data "$DATA" -log "$log" -screen none)
      elif command -v mpirun >/dev/null 2>&1; then
        (cd "$WORK" && mpirun --allow-run-as-root --oversubscribe -np 2 lmp -in "$LMP_IN/bench.in" \
           -var data "$DATA" -log "$log" -screen none) ||
          echo "mpirun -np 2 failed: LAMMPS 2-rank row skipped" >&2
      else
        echo "no mpirun: LAMMPS 2-rank row skipped" >&2
      fi
    done
  done
fi

python3 - "$WORK" "$REPS" "$have_lmp" "${LAMMPS_TIMING:-1}" <<'PY'
import json, re, statistics, sys, glob, os
work, reps, have_lmp = sys.argv[1], int(sys.argv[2]), sys.argv[3] == "1" and sys.argv[4] != "0"
j = json.load(open(os.path.join(work, "engine.json")))
rows = {}
for b in j["benchmarks"]:
    # medians; with one repetition there are no aggregates, only the run itself
    if b.get("aggregate_name", "median" if reps == 1 else "") != "median": continue
    parts = b["run_name"].split("/")  # NAME/THREADS/AUTO[/real_time]
    rows[(parts[0], int(parts[1]), int(parts[2]))] = b
print("%-28s %3s %5s %9s %8s %9s %10s %14s %14s %9s" % ("benchmark", "thr", "team", "particles",
      "contacts", "rebuilds", "ms/step", "ns/contact-step", "ns/particle-step", "vs 1 thr"))
for (name, thr, auto), b in sorted(rows.items()):
    one = rows.get((name, 1, 0))
    speedup = one["s_per_step"] / b["s_per_step"] if one else float("nan")
    print("%-28s %3d %5s %9d %8d %9.3f %10.3f %14.1f %14.1f %9.2f" % (name.replace("BM_engine_", ""),
          thr, "auto" if auto else "fixed", b["particles"], b["contacts"],
          b.get("rebuilds_per_step", float("nan")), b["s_per_step"] * 1e3,
          b["s_per_contact_step"] * 1e9, b["s_per_particle_step"] * 1e9, speedup))
if not have_lmp:
    print("LAMMPS: skipped"); sys.exit(0)
for thr in (1, 2):
    pair, loop, ncont = [], [], None
    for f in sorted(glob.glob(os.path.join(work, "lmp_t%d_r*.log" % thr))):
        txt = open(f).read()
        loops = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", txt)
        pairs = re.findall(r"^Pair\s*\|\s*[0-9.eE+-]+\s*\|\s*([0-9.eE+-]+)", txt, re.M)
        m = re.search(r"BENCH_RESULT .* contacts ([0-9.eE+-]+)", txt)
        if not loops or not pairs or not m: continue
        t, procs, steps, atoms = float(loops[-1][0]), int(loops[-1][1]), int(loops[-1][2]), int(loops[-1][3])
        ncont = float(m.group(1))
        # core-seconds per contact-step would multiply by procs; we report wall time per
        # contact-step, as for the engine (same cores used).
        loop.append(t / (steps * ncont)); pair.append(float(pairs[-1]) / (steps * ncont))
    if not loop:
        print("LAMMPS %d rank(s): no result" % thr); continue
    lp, ll = statistics.median(pair), statistics.median(loop)
    print("%-36s %3d %9s %8d %14.1f %14s   (Pair only: %.1f ns)" % ("lammps gran/hooke/history", thr, "-", ncont, ll * 1e9, "-", lp * 1e9))
    e = rows.get(("BM_engine_3d_packing_lm", thr, 0))
    if e:
        print("  ratio rptdem LM (no RPT) / LAMMPS whole step, %d thread(s): %.2f" % (thr, e["s_per_contact_step"] / ll))
    e = rows.get(("BM_engine_3d_packing_lm_rpt", thr, 0))
    if e:
        print("  ratio rptdem LM + RPT   / LAMMPS whole step, %d thread(s): %.2f" % (thr, e["s_per_contact_step"] / ll))
PY
