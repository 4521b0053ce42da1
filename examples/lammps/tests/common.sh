# Shared by the LAMMPS adapter tests: run rptdem_lmp on two_spheres.in and compare dumps.
# Expects LMP (the executable) and TESTS (this folder); runs in a fresh temporary folder.
set -euo pipefail
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# run_two_spheres OUT PAIR_FILE COEFF [extra -var NAME VALUE pairs...] (environment: RUN,
# a launcher prefix such as "mpirun -np 2", empty for a serial run)
run_two_spheres() {
  local out=$1 pair=$2 coeff=$3
  shift 3
  ${RUN:-} "$LMP" -in "$TESTS/two_spheres.in" -log "$out.log" -screen none \
    -var newton "${NEWTON:-on}" -var px "${PX:-1}" -var xlo -0.05 -var xhi 0.0699 \
    -var steps "${STEPS:-20000}" -var amp 3e-4 -var drift "${DRIFT:-0}" \
    -var crossings "${CROSSINGS:-1}" -var binsize "${BINSIZE:-0}" \
    -var pair_file "$TESTS/$pair" -var coeff "$coeff" \
    -var out "$out" "$@" ||
    { echo "FAIL: LAMMPS run for $out failed:"; tail -n 5 "$out.log"; exit 1; }
}

# compare A B COLS: prints "max|diff| max|value| ratio rows"
compare() { awk -v cols="$3" -f "$TESTS/compare_dumps.awk" "$1" "$2"; }

# below VALUE LIMIT LABEL: fails unless VALUE <= LIMIT
below() {
  if awk -v v="$1" -v l="$2" 'BEGIN { exit !(v ~ /^[0-9.eE+-]+$/ && v + 0 <= l + 0) }'; then
    echo "ok: $3 = $1 (limit $2)"
  else
    echo "FAIL: $3 = $1 exceeds $2"; exit 1
  fi
}
