// RPT kinetics against theory §1.4-1.6: constants, the exact relaxation, step-size
// independence, the time-scale identity, the inverse law, and overflow safety.
#include <doctest/doctest.h>

#include "rptdem/kinetics/presets.hpp"
#include "rptdem/kinetics/rate_laws.hpp"
#include "rptdem/kinetics/rpt.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

using namespace rptdem;

namespace {
// The closed form of theory §1.6.4 in its textbook tanh form, evaluated only where it
// does not saturate (beta m < 15): a reference independent of the u-form implementation.
double closed_form_m(double beta, double m0, double c) {
  return 2.0 / beta * std::atanh(std::tanh(0.5 * beta * m0) * std::exp(-c));
}
double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }
}  // namespace

TEST_CASE("Eyring alpha and beta reproduce Table 1 to 5 significant digits") {
  const auto s = presets::slate();
  CHECK(rel(s.alpha, 5.44246e-15) < 5e-6);
  CHECK(rel(s.beta, 37.07063) < 5e-6);
  const auto p = presets::pseudo_rock();
  CHECK(rel(p.alpha, 1.68312e-27) < 5e-6);
  CHECK(rel(p.beta, 34.59925) < 5e-6);
}

TEST_CASE("forward law table of theory §1.4") {
  const auto s = presets::slate();
  const auto p = presets::pseudo_rock();
  CHECK(rel(sinh_law::rate(s, 0.5), 3.052e-07) < 5e-4);
  CHECK(rel(sinh_law::rate(s, 1.0), 3.422e+01) < 5e-4);
  CHECK(rel(sinh_law::rate(p, 1.5), 2.914e-05) < 5e-4);
  CHECK(rel(sinh_law::rate(p, 1.2), 9.049e-10) < 5e-4);
  CHECK(rel(sinh_law::rate(s, 0.05), 1.694e-14) < 5e-4);
  // exp law: guard below 3/beta, paper form above.
  CHECK(exp_law::rate(s, 0.05) == 0.0);
  CHECK(rel(exp_law::rate(s, 0.2), 0.5 * s.alpha * std::exp(s.beta * 0.2)) < 1e-15);
  CHECK(rel(sinh_law::log_rate(s, 0.7), std::log(5.064e-04)) < 1e-3);
}

TEST_CASE("golden relaxation table of theory §1.6.4 to 1e-12") {
  // The table was computed from the rounded alpha and beta printed in theory §1.4.
  rpt_params slate;
  slate.alpha = 5.44246e-15;
  slate.beta = 37.07063;
  rpt_params pseudo;
  pseudo.alpha = 1.68312e-27;
  pseudo.beta = 34.59925;
  const double ks = 2e10;
  struct row {
    const rpt_params* p;
    double fn, m0, dt, c, m1;
  };
  const row rows[] = {
      {&slate, 3.3e4, 0.5, 1e-7, 1.222760e-14, 0.499999981504496},
      {&slate, 3.3e4, 0.6, 1.0, 1.222760e-07, 0.447970752018939},
      {&slate, 3.3e4, 0.5, 12.0, 1.467312e-06, 0.380709598322108},
      {&slate, 3.3e4, 0.3, 86400.0, 1.056465e-02, 0.141368018335837},
      {&pseudo, 924.0, 1.3, 1e-7, 1.260491e-25, 1.299999937686090},
      {&pseudo, 924.0, 1.2, 12.0, 1.512589e-17, 1.136073625718406},
      {&pseudo, 924.0, 1.3, 12.0, 1.512589e-17, 1.139314091536976},
  };
  for (const row& r : rows) {
    const double c = r.p->beta * ks * r.p->alpha * r.dt / r.fn;
    CHECK(rel(c, r.c) < 1e-6);
    CHECK(rel(sinh_law::relax(*r.p, r.m0, c), r.m1) < 1e-12);
    // Through the policy: F_s = m0 F_n relaxes to m1 F_n.
    const auto u = rpt<>::relax(*r.p, r.m0 * r.fn, r.fn, ks, r.dt, 1.0);
    CHECK(rel(u.m1, r.m1) < 1e-12);
    CHECK(rel(u.factor * r.m0, r.m1) < 1e-12);
  }
}

TEST_CASE("relaxation equals the closed form for step sizes 1e-9 s to 1e5 s") {
  const auto p = presets::slate();
  const double ks = 2e10, fn = 3.3e4;
  for (double m0 : {0.05, 0.2, 0.35}) {  // beta m0 < 15: tanh form is safe as a reference
    for (double dt = 1e-9; dt <= 1e5 * 1.0001; dt *= 10.0) {
      const double c = p.beta * ks * p.alpha * dt / fn;
      const double m1 = sinh_law::relax(p, m0, c);
      const double ref = closed_form_m(p.beta, m0, c);
      CHECK(rel(m1, ref) < 1e-10);
      CHECK(m1 <= m0);
      CHECK(m1 >= 0.0);
    }
  }
}

TEST_CASE("n small relaxation steps equal one big step") {
  const auto p = presets::slate();
  for (double m0 : {0.3, 0.6, 1.5, 5.0}) {
    const double c_total = 2.0e-3;
    const int n = 1000;
    double m = m0;
    for (int i = 0; i < n; ++i) m = sinh_law::relax(p, m, c_total / n);
    CHECK(rel(m, sinh_law::relax(p, m0, c_total)) < 1e-11);
  }
  // The exp law has the same semigroup property (u1 = u0 + C/2).
  double m = 0.9;
  for (int i = 0; i < 100; ++i) m = exp_law::relax(p, m, 1e-8);
  CHECK(rel(m, exp_law::relax(p, 0.9, 1e-6)) < 1e-11);
}

TEST_CASE("time-scale identity: (kappa, alpha) gives the history of (1, kappa alpha)") {
  const double kappa = 7200.0;
  const auto a = presets::slate();
  auto b = presets::slate();
  b.alpha = a.alpha * kappa;
  double fs_a = 0.55 * 3.3e4, fs_b = fs_a;
  for (int i = 0; i < 2000; ++i) {
    const double fn = 3.3e4 * (1.0 + 0.1 * std::sin(0.01 * i));
    fs_a *= rpt<>::relax(a, fs_a, fn, 2e10, 1e-7, kappa).factor;
    fs_b *= rpt<>::relax(b, fs_b, fn, 2e10, 1e-7, 1.0).factor;
    fs_a += 1.0;  // reloading between relaxations
    fs_b += 1.0;
  }
  CHECK(fs_a == fs_b);
}

TEST_CASE("kappa = 0 is a step without RPT: no relaxation, the stored friction coefficient") {
  auto p = presets::slate();
  const double fn = 3.3e4, ks = 2e10;
  for (coupling v : {coupling::slip, coupling::rate_friction, coupling::friction_ratchet}) {
    p.variant = v;
    const auto u = rpt<>::relax(p, 0.9 * fn, fn, ks, 1.0, 0.0);
    CHECK_FALSE(u.crept);
    CHECK(u.factor == 1.0);
    CHECK(u.creep_slip == 0.0);
    CHECK(u.creep_energy == 0.0);
    CHECK_FALSE(rpt<>::relax(p, 10.0, 0.0, ks, 1.0, 0.0).crept);  // even without normal load
    CHECK(rpt<>::next_mu(p, 0.6, u) == 0.6);
    CHECK(rpt<>::friction(p, 0.6, 1e-9, 1e-7, 0.0) == 0.6);
  }
}

TEST_CASE("creep slip at fixed m equals alpha sinh(beta m) dt") {
  // Over one step the exact slip differs from rate * dt by O(C cosh(beta m)); the step is
  // chosen so that this is 1e-8, far below the 1e-6 tolerance.
  const auto p = presets::slate();
  const double ks = 2e10, fn = 3.3e4;
  for (double m : {0.1, 0.3, 0.5, 0.6, 0.9}) {
    const double dt = 1e-8 * fn / (p.beta * ks * p.alpha * std::cosh(p.beta * m));
    const auto u = rpt<>::relax(p, m * fn, fn, ks, dt, 1.0);
    const double expected = p.alpha * std::sinh(p.beta * m) * dt;
    CHECK(rel(u.creep_slip, expected) < 1e-6);
    // Creep energy is the work of the shear force on the creep slip, F_s ds.
    CHECK(rel(u.creep_energy, m * fn * expected) < 1e-6);
  }
}

TEST_CASE("zero load and symmetry: no shear means no slip; no normal force releases shear") {
  const auto p = presets::slate();
  const auto none = rpt<>::relax(p, 0.0, 3.3e4, 2e10, 1.0, 1.0);
  CHECK(none.creep_slip == 0.0);
  CHECK(none.factor == 1.0);
  CHECK_FALSE(none.crept);
  const auto lost = rpt<>::relax(p, 10.0, 0.0, 2e10, 1.0, 1.0);
  CHECK(lost.factor == 0.0);
  CHECK(lost.creep_slip == doctest::Approx(10.0 / 2e10));
  // sinh law is odd: reversing m reverses the rate; inverse is odd too.
  CHECK(sinh_law::rate(p, -0.4) == -sinh_law::rate(p, 0.4));
  CHECK(sinh_law::inverse(p, -1e-9) == -sinh_law::inverse(p, 1e-9));
}

TEST_CASE("no NaN or infinity for extreme finite input") {
  const auto p = presets::slate();
  const double fns[] = {1e-300, 1e-10, 1.0, 1e10};
  const double ms[] = {1e-12, 0.5, 1e6};
  const double dts[] = {1e-12, 1e-7, 1e5};
  for (double fn : fns)
    for (double m : ms)
      for (double dt : dts) {
        const double fs = std::fmin(m * fn, 1e12);
        const auto u = rpt<>::relax(p, fs, fn, 2e10, dt, 1.0);
        CHECK(std::isfinite(u.factor));
        CHECK(std::isfinite(u.creep_slip));
        CHECK(std::isfinite(u.creep_energy));
        CHECK(u.factor >= 0.0);
        CHECK(u.factor <= 1.0);
        const auto e = rpt<exp_law>::relax(p, fs, fn, 2e10, dt, 1.0);
        CHECK(std::isfinite(e.factor));
        CHECK(e.factor >= 0.0);
        CHECK(e.factor <= 1.0);
      }
  // Infinite C (F_n -> 0+) drives m to zero.
  CHECK(sinh_law::relax(p, 0.6, INFINITY) == 0.0);
  CHECK(std::isfinite(sinh_law::relax(p, 1e6, 1e-300)));
}

TEST_CASE("inverse law matches the table of theory §1.5 and inverts the forward law") {
  const auto s = presets::slate();
  const auto ps = presets::pseudo_rock();
  CHECK(sinh_law::inverse(s, 1e-12) == doctest::Approx(0.1593).epsilon(5e-4));
  CHECK(sinh_law::inverse(s, 1e-6) == doctest::Approx(0.5320).epsilon(5e-4));
  CHECK(sinh_law::inverse(s, 1.0) == doctest::Approx(0.9047).epsilon(5e-4));
  CHECK(sinh_law::inverse(ps, 1e-9) == doctest::Approx(1.2029).epsilon(5e-4));
  CHECK(sinh_law::inverse(ps, 1.0) == doctest::Approx(1.8018).epsilon(5e-4));
  for (double m : {1e-10, 1e-5, 0.01, 0.1, 0.3, 0.9, 1.5}) {
    CHECK(rel(sinh_law::inverse(s, sinh_law::rate(s, m)), m) < 1e-9);
  }
  CHECK(rel(exp_law::inverse(s, exp_law::rate(s, 0.5)), 0.5) < 1e-12);
}

TEST_CASE("exp law: guard at m_cut, no sign reversal") {
  auto p = presets::slate();
  CHECK(p.exp_cutoff() == doctest::Approx(3.0 / p.beta));
  CHECK(exp_law::relax(p, 0.05, 1.0) == 0.05);  // below the cut: no creep
  const double m1 = exp_law::relax(p, 0.6, 1e3);  // a huge step stops at the cut, not below
  CHECK(m1 == doctest::Approx(p.exp_cutoff()));
  p.m_cut = 0.0;
  CHECK(exp_law::relax(p, 0.6, 1e3) == 0.0);
  // Closed form above the cut: exp(-beta m1) = exp(-beta m0) + C/2.
  p.m_cut = -1.0;
  const double c = 1e-9;
  CHECK(rel(std::exp(-p.beta * exp_law::relax(p, 0.7, c)), std::exp(-p.beta * 0.7) + c / 2) <
        1e-12);
}

TEST_CASE("coupling variants") {
  auto p = presets::slate();
  const double fn = 3.3e4, ks = 2e10;
  SUBCASE("slip keeps mu") {
    const auto u = rpt<>::relax(p, 0.6 * fn, fn, ks, 1.0, 1.0);
    CHECK(rpt<>::next_mu(p, 0.6, u) == 0.6);
    CHECK(rpt<>::friction(p, 0.6, 1e-3, 1e-7, 1.0) == 0.6);
  }
  SUBCASE("friction ratchet lowers mu to m1 and never restores it") {
    p.variant = coupling::friction_ratchet;
    const auto u = rpt<>::relax(p, 0.6 * fn, fn, ks, 1.0, 1.0);
    const double mu = rpt<>::next_mu(p, 0.6, u);
    CHECK(mu == u.m1);
    CHECK(mu < 0.6);
    // A later relaxation that ends above the current coefficient never raises it...
    unit_relaxation above;
    above.crept = true;
    above.m1 = 0.59;
    CHECK(rpt<>::next_mu(p, mu, above) == mu);
    // ...one that ends below lowers it further (mu_c = min over the history of m1).
    const auto later = rpt<>::relax(p, 0.01 * fn, fn, ks, 1e-9, 1.0);
    CHECK(rpt<>::next_mu(p, mu, later) == later.m1);
  }
  SUBCASE("rate friction: mu from the inverse law of the slip rate, within [floor, mu]") {
    p.variant = coupling::rate_friction;
    p.mu_floor = 0.1;
    const double dt = 1e-7;
    const double rate = 1e-6;  // m/s in RPT time
    CHECK(rpt<>::friction(p, 0.9, rate * dt, dt, 1.0) == doctest::Approx(0.5320).epsilon(5e-4));
    CHECK(rpt<>::friction(p, 0.9, 0.0, dt, 1.0) == 0.1);
    CHECK(rpt<>::friction(p, 0.4, rate * dt, dt, 1.0) == 0.4);
    CHECK_FALSE(rpt<>::relax(p, 0.5 * fn, fn, ks, 1.0, 1.0).crept);
  }
}

namespace {
// The u form of theory §1.6.4 in long double (64-bit mantissa): 2^11 times finer than the
// double implementation, so its relative error is a bound on the code's own.
struct ld_step {
  long double m1, drop;
};
ld_step long_double_step(double beta_d, double m0_d, double c_d) {
  const long double beta = beta_d, m0 = m0_d, c = c_d;
  const long double u0 = std::exp(-beta * m0), w0 = -std::expm1(-beta * m0);
  const long double e1 = -std::expm1(-c), q = std::exp(-c);
  const long double den = (1.0L + q) + u0 * e1;
  const long double g = e1 * w0 * (1.0L + u0) / (den * u0);
  const long double u1 = (e1 + u0 * (1.0L + q)) / den;
  const long double drop = std::log1p(g) / beta;
  const long double m1 = u1 < 0.5L ? -std::log(u1) / beta : -std::log1p(-2.0L * q * w0 / den) / beta;
  return {m1, drop};
}
}  // namespace

TEST_CASE("relaxation step against a long-double evaluation on both sides of every branch") {
  // The step switches between series and transcendental forms at C = 1e-3 and g = 1e-3,
  // between exp and expm1 at beta m0 = ln 2 and C = ln 2, and between computing m1 and the
  // drop at m1 = m0/2; the grid brackets each switch.
  const auto p = presets::slate();
  std::vector<double> xs{1e-12, 1e-6, 1e-4, 0.01, 0.5, 0.69, 0.6931471805599453, 0.7, 1.0,
                         3.0, 10.0, 30.0, 100.0};
  std::vector<double> cs{1e-30, 1e-15, 1e-9, 1e-6, 1e-4, 9.99e-4, 1e-3, 1.001e-3, 1e-2, 0.1,
                         0.69, 0.7, 1.0, 3.0, 20.0};
  std::vector<std::pair<double, double>> grid;  // (beta m0, C)
  for (double x : xs) {
    for (double c : cs) grid.emplace_back(x, c);
    for (double g : {0.999e-3, 1.001e-3}) grid.emplace_back(x, g / std::sinh(x));  // g ~ C sinh
  }
  double worst_m1 = 0.0, worst_drop = 0.0;
  for (const auto& [x, c] : grid) {
    const double m0 = x / p.beta;
    const relax_step s = sinh_law::step(p, m0, c);
    const ld_step ref = long_double_step(p.beta, m0, c);
    if (ref.m1 > 1e-300L)  // the reference has a wider exponent range than a double
      worst_m1 = std::max(worst_m1, static_cast<double>(std::fabs(s.m1 - ref.m1) / ref.m1));
    if (ref.drop > 1e-300L)
      worst_drop = std::max(worst_drop, static_cast<double>(std::fabs(s.drop - ref.drop) / ref.drop));
    CHECK(s.m1 >= 0.0);
    CHECK(s.m1 <= m0);
    CHECK(s.drop >= 0.0);
  }
  CHECK(worst_m1 < 1e-13);
  CHECK(worst_drop < 1e-13);
  MESSAGE("worst relative error: m1 " << worst_m1 << ", drop " << worst_drop);
}
