#!/usr/bin/env bash
# rptdem/linear against LAMMPS's gran/hooke/history, per contact-step, on 1 and 2 MPI ranks,
# on one packing (examples/lammps/README.md, "Speed").
#   benchmarks/lammps/run_pair_bench.sh BUILD_DIR [REPETITIONS] [NX NY NZ]
# BUILD_DIR holds examples/lammps/rptdem_lmp (configure with -DRPTDEM_LAMMPS=ON). The
# packing (NX x NY x NZ spheres, default 50 x 40 x 25 = 50,000) is made once by
# benchmarks/engine/lammps/prep.in and kept in BUILD_DIR/pair-bench-work. Rounds are
# interleaved (every style and rank count once per round), so a change of the machine's load
# hits all of them alike; the load average is printed before and after. Prints the medians of
# the Pair time and the whole loop per contact-step and the ratios rptdem / LAMMPS.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BUILD="${1:?usage: run_pair_bench.sh BUILD_DIR [REPETITIONS] [NX NY NZ]}"
REPS="${2:-3}"
NX="${3:-50}"; NY="${4:-40}"; NZ="${5:-25}"
LMP="$BUILD/examples/lammps/rptdem_lmp"
[ -x "$LMP" ] || { echo "missing $LMP: configure with -DRPTDEM_LAMMPS=ON and build rptdem_lmp" >&2; exit 2; }
command -v mpirun > /dev/null || { echo "mpirun not found (Debian package openmpi-bin)" >&2; exit 2; }
case "$REPS" in ''|*[!0-9]*|0) echo "REPETITIONS must be a positive integer, got '$REPS'" >&2; exit 2;; esac
WORK="$BUILD/pair-bench-work"
mkdir -p "$WORK"
DATA="$WORK/packing_${NX}x${NY}x${NZ}.data"
if [ ! -f "$DATA" ]; then
  echo "building the packing (prep.in, once)..." >&2
  (cd "$WORK" && "$LMP" -in "$ROOT/benchmarks/engine/lammps/prep.in" -var nx "$NX" -var ny "$NY" \
     -var nz "$NZ" -var file "packing_${NX}x${NY}x${NZ}" -log prep.log -screen none)
fi
MPI=(mpirun --allow-run-as-root --oversubscribe)
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
rm -f "$WORK"/bench_*.log
for r in $(seq 1 "$REPS"); do
  for np in 1 2; do
    for style in gran rptdem rptdem_rpt; do
      (cd "$WORK" && "${MPI[@]}" -np "$np" "$LMP" -in "$ROOT/benchmarks/lammps/pair_bench.in" \
         -var data "$DATA" -var style "$style" -log "bench_${style}_np${np}_r${r}.log" -screen none)
    done
  done
done
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$WORK" <<'PY'
import glob, os, re, statistics, sys
work = sys.argv[1]
res = {}
for f in glob.glob(os.path.join(work, "bench_*_np*_r*.log")):
    style, np_ = re.match(r"bench_(.+)_np(\d)_r\d+\.log", os.path.basename(f)).groups()
    txt = open(f).read()
    loop = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps", txt)
    pair = re.findall(r"^Pair\s*\|\s*[0-9.eE+-]+\s*\|\s*([0-9.eE+-]+)", txt, re.M)
    m = re.search(r"BENCH_RESULT .* contacts ([0-9.eE+-]+)", txt)
    if not loop or not pair or not m:
        sys.exit("no timing in " + f)
    steps, contacts = int(loop[-1][2]), float(m.group(1))
    res.setdefault((style, int(np_)), []).append(
        (float(pair[-1]) / (steps * contacts), float(loop[-1][0]) / (steps * contacts), contacts))
print("%-12s %5s %9s %5s %16s %16s" % ("style", "ranks", "contacts", "runs", "Pair ns/c-step", "loop ns/c-step"))
med = {}
for (style, np_), v in sorted(res.items(), key=lambda kv: (kv[0][1], kv[0][0])):
    p = statistics.median(x[0] for x in v); l = statistics.median(x[1] for x in v)
    med[(style, np_)] = (p, l)
    print("%-12s %5d %9.0f %5d %16.1f %16.1f" % (style, np_, v[0][2], len(v), p * 1e9, l * 1e9))
for np_ in (1, 2):
    g = med.get(("gran", np_))
    for style in ("rptdem", "rptdem_rpt"):
        s = med.get((style, np_))
        if g and s:
            print("ratio %-10s / gran/hooke/history, %d rank(s): Pair %.2f, loop %.2f"
                  % (style, np_, s[0] / g[0], s[1] / g[1]))
PY
