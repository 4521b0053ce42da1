#!/usr/bin/env bash
# A single contact held at fixed displacement relaxes as the closed form of the exact RPT
# relaxation (theory §1.6.4): tanh(beta m/2) = tanh(beta m0/2) exp(-beta ks alpha t_RPT/F_n),
# m = |F_s|/F_n, t_RPT = kappa dt (steps held). alpha and beta come from the Eyring set
# (dF 100 kJ/mol, T 293 K, lambda 3e-10 m, n1 1e9 /N) with the library's constants.
#   usage: relaxation.sh RPTDEM_LMP TESTS_DIR
LMP=$1 TESTS=$2
source "$TESTS/common.sh"
kappa=1e12
"$LMP" -in "$TESTS/relaxation.in" -log relax.log -screen none -var u 6e-5 -var hold 1000 \
  -var kappa "$kappa" -var out relax.dump ||
  { echo "FAIL: LAMMPS run failed:"; tail -n 5 relax.log; exit 1; }
result=$(awk -v kappa="$kappa" -v dt=1e-6 -v ks=5e5 '
  function tanh(x) { return (exp(2 * x) - 1) / (exp(2 * x) + 1) }
  function atanh(x) { return 0.5 * log((1 + x) / (1 - x)) }
  BEGIN {
    k = 1.381e-23; h = 6.626e-34; R = 8.314; T = 293; dF = 100e3; lam = 3e-10; n1 = 1e9
    alpha = lam * (2 * k * T / h) * exp(-dF / (R * T)); beta = lam / (2 * k * T * n1)
  }
  /ITEM: TIMESTEP/ { getline step; next }
  /ITEM: ATOMS/ { getline; getline
    r = sqrt($2 * $2 + $3 * $3); fn = ($4 * $2 + $5 * $3) / r; fs = ($5 * $2 - $4 * $3) / r
    if (fs < 0) fs = -fs
    if (n == 0) { s0 = step; m0 = fs / fn; fn0 = fn }
    t = (step - s0) * kappa * dt
    m = 2 / beta * atanh(tanh(beta * m0 / 2) * exp(-beta * ks * alpha * t / fn0))
    e = (fs / fn - m) / m0; if (e < 0) e = -e
    if (e > emax) emax = e
    if (fn - fn0 > dfn || fn0 - fn > dfn) dfn = (fn > fn0 ? fn - fn0 : fn0 - fn)
    last_m = fs / fn; last_c = m; n++
  }
  END { printf "%.6e %.6e %.6e %.6e %d %.6e\n", m0, last_m, last_c, emax, n, dfn / fn0 }
' relax.dump)
read -r m0 m_end m_closed err rows dfn <<< "$result"
echo "m0 = $m0, m after the hold = $m_end, closed form $m_closed ($rows samples)"
echo "normal force drift over the hold: $dfn of F_n"
below "$err" 1e-12 "max |m - m_closed| / m0"
awk -v a="$m_end" -v b="$m0" 'BEGIN { exit !(a < 0.9 * b) }' ||
  { echo "FAIL: the contact did not relax (m0 $m0, m $m_end)"; exit 1; }
echo "relaxation: passed"
