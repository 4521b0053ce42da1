#!/usr/bin/env bash
# Bad pair_coeff lines stop LAMMPS with a message naming the argument.
#   usage: errors.sh RPTDEM_LMP TESTS_DIR
LMP=$1 TESTS=$2
source "$TESTS/common.sh"
expect_error() {  # COEFF EXPECTED_TEXT
  if "$LMP" -in "$TESTS/two_spheres.in" -log err.log -screen none -var newton on -var px 1 \
      -var xlo -0.05 -var xhi 0.0699 -var steps 10 -var amp 0 -var drift 0 -var crossings 1 \
      -var binsize 0 -var pair_file "$TESTS/pair_rptdem.in" -var coeff "$1" -var out e.dump \
      > /dev/null 2>&1; then
    echo "FAIL: '$1' was accepted"; exit 1
  fi
  if grep -qF -- "$2" err.log; then
    echo "ok: '$1' -> $(grep -m1 ERROR err.log)"
  else
    echo "FAIL: '$1': expected '$2' in:"; grep ERROR err.log; exit 1
  fi
}
expect_error "-1 5e5 0.5 none" "'kn' = -1 [N/m]"
expect_error "1e6 abc 0.5 none" "ks = 'abc' [N/m] is not a finite number"
expect_error "1e6 5e5 0.5" "missing RPT set"
expect_error "1e6 5e5 0.5 granite" "RPT set 'granite' is unknown"
expect_error "1e6 5e5 0.5 eyring 100e3 293 3e-10" "missing n1 [1/N]"
expect_error "1e6 5e5 0.5 eyring 100e3 -293 3e-10 1e9" "'temperature' = -293 [K]"
expect_error "1e6 5e5 0.5 slate kappa -1" "kappa = -1 [-] must be >= 0"
expect_error "1e6 5e5 0.5 slate speed 2" "unknown keyword 'speed'"
echo "errors: passed"
