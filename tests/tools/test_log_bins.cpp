// Log-binned rates and the primary criterion of theory §7.2.1 on power-law and log-time
// creep: the expected exponents, ratios and bin rates come from the closed forms.
#include "helpers.hpp"

#include "creep_signature/log_bins.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rptdem::tools;
namespace syn = rptdem::tools::synthetic;

namespace {

constexpr double T = 100.0;  // stage duration [time unit]

// The hold starts at the first row (no ramp), rows evenly spaced in log time (about 330 a
// decade, as a DEM history under a growing kappa records them).
analysis_options hold_at_first_row() {
  analysis_options o;
  o.ramp_fraction = 0.0;
  return o;
}
stage_rows log_sampled(const syn::curve& c, std::size_t n = 2000) {
  return test::make_stage(c, syn::log_times(1e-4 * T, T, n));
}

// The checker's edges: 1e-3 T to 0.5 T in ceil(5 log10(500)) = 14 bins of one ratio.
const double r = std::pow(500.0, 1.0 / 14.0);

// Least-squares slope of ln(bin rate) on ln(centre) over the 14 primary bins, from the
// closed-form strain of the curve (exact bin integrals).
double exact_exponent(const syn::curve& c) {
  std::vector<double> x, y;
  for (int j = 0; j < 14; ++j) {
    const double lo = 1e-3 * T * std::pow(r, j), hi = lo * r;
    x.push_back(std::log(std::sqrt(lo * hi)));
    y.push_back(std::log((c.strain(hi) - c.strain(lo)) / (hi - lo)));
  }
  return -fit_line(x, y).slope;
}

}  // namespace

TEST_CASE("log edges: >= 5 a decade, one ratio, an edge exactly at the split") {
  const auto e = log_edges(0.1, 50.0, 100.0, 5.0);
  REQUIRE(e.size() == 17);  // 14 bins up to 50, then 50 r = 78 and 100
  CHECK(e.front() == 0.1);
  CHECK(e[14] == 50.0);
  CHECK(e.back() == 100.0);
  for (std::size_t j = 1; j < 16; ++j) CHECK(e[j] / e[j - 1] == doctest::Approx(r).epsilon(1e-12));
  CHECK(std::log10(r) <= 0.2);  // >= 5 bins a decade
  CHECK(log_edges(1.0, 0.5, 10.0, 5.0).size() == 6);  // no split inside: 5 bins, one decade
  CHECK(log_edges(1.0, 5.0, 1.0, 5.0).empty());
}

TEST_CASE("Andrade creep t^(1/3): p = 2/3, ratio 10^(2/3), rho = -1, primary met") {
  const auto c = syn::power(1e-3, 1.0 / 3.0);
  const auto s = analyse_stage(log_sampled(c), hold_at_first_row());
  REQUIRE(s.analysed);
  REQUIRE(s.primary.evaluated);
  CHECK(s.primary.bins == 14);
  CHECK(exact_exponent(c) == doctest::Approx(2.0 / 3.0).epsilon(1e-12));  // scale invariance
  CHECK(s.primary.exponent == doctest::Approx(2.0 / 3.0).epsilon(1e-4));
  CHECK(s.primary.exponent_r2 == doctest::Approx(1.0).epsilon(1e-6));
  CHECK(s.primary.ratio == doctest::Approx(std::pow(10.0, 2.0 / 3.0)).epsilon(1e-4));
  CHECK(s.primary.rank_correlation == doctest::Approx(-1.0));
  CHECK(s.primary.pass);
  // A bin's rate is its strain increment over its width: the first bin, from the closed form.
  const double lo = 1e-3 * T, hi = lo * r;
  CHECK(s.bins.rate[0] == doctest::Approx((c.strain(hi) - c.strain(lo)) / (hi - lo)).epsilon(1e-5));
  CHECK(s.bins.t[0] == doctest::Approx(std::sqrt(lo * hi)).epsilon(1e-12));
  CHECK(s.bins.merged == 0);
  // eps_min is the last (narrower) bin [0.5 r T, T]; it only decays: no tertiary.
  const double last_lo = 0.5 * T * r;
  CHECK(s.binned_rate_min ==
        doctest::Approx((c.strain(T) - c.strain(last_lo)) / (T - last_lo)).epsilon(1e-5));
  CHECK_FALSE(s.tertiary.pass);
}

TEST_CASE("log creep a ln(1 + t/tau), tau << 1e-3 T: p = 1, ratio 10, primary met") {
  const auto c = syn::log_primary(1e-3, 1e-7 * T);
  const double p = exact_exponent(c);
  CHECK(p == doctest::Approx(1.0).epsilon(1e-3));
  const auto s = analyse_stage(log_sampled(c), hold_at_first_row());
  REQUIRE(s.primary.evaluated);
  CHECK(s.primary.exponent == doctest::Approx(p).epsilon(1e-4));
  CHECK(s.primary.ratio == doctest::Approx(10.0).epsilon(1e-3));
  CHECK(s.primary.pass);
  // dε/d ln t of a ln(1 + t/tau) is a (1 + tau/t)^-1 = a to 1e-4 over the bins.
  CHECK(s.log_creep_coefficient == doctest::Approx(1e-3).epsilon(1e-4));
}

TEST_CASE("a slow decay p = 0.3 fails on ratio and exponent; steady creep p = 0 fails") {
  const auto slow = analyse_stage(log_sampled(syn::power(1e-3, 0.7)), hold_at_first_row());
  REQUIRE(slow.primary.evaluated);
  CHECK(slow.primary.exponent == doctest::Approx(0.3).epsilon(1e-4));
  CHECK(slow.primary.ratio == doctest::Approx(std::pow(10.0, 0.3)).epsilon(1e-4));  // 2.0 < 3
  CHECK(slow.primary.rank_correlation == doctest::Approx(-1.0));  // it decays, but slowly
  CHECK_FALSE(slow.primary.pass);
  const auto steady = analyse_stage(log_sampled(syn::linear(1e-5)), hold_at_first_row());
  REQUIRE(steady.primary.evaluated);
  CHECK(steady.primary.exponent == doctest::Approx(0.0).epsilon(1e-6));
  CHECK(steady.primary.ratio == doctest::Approx(1.0).epsilon(1e-9));
  CHECK_FALSE(steady.primary.pass);
}

TEST_CASE("a local rise from a crack burst: the linear monotone test fails, log bins pass") {
  // Andrade creep plus a strain step of 2 % of the creep at 0.2 T, spread over 0.5 % of T.
  const auto c = syn::power(1e-3, 1.0 / 3.0);
  auto s = log_sampled(c);
  const double step = 0.02 * c.strain(T);
  for (std::size_t i = 0; i < s.time.size(); ++i)
    s.strain[i] += step * std::clamp((s.time[i] - 0.2 * T) / (0.005 * T), 0.0, 1.0);
  const auto r0 = analyse_stage(s, hold_at_first_row());
  CHECK_FALSE(r0.linear.primary.monotone);
  REQUIRE(r0.primary.evaluated);
  CHECK(r0.primary.rank_correlation <= -0.8);
  CHECK(r0.primary.exponent >= 0.5);
  CHECK(r0.primary.pass);
}

TEST_CASE("sparse early rows: bins join until each holds min_bin_rows rows") {
  // 201 rows evenly spaced over T: the first rows are 0.5 apart, wider than the first bins.
  const auto c = syn::power(1e-3, 1.0 / 3.0);
  const auto s = analyse_stage(test::make_stage(c, syn::uniform_times(T, 201)), hold_at_first_row());
  REQUIRE(s.bins.size() > 3);
  CHECK(s.bins.merged > 0);
  for (std::size_t j = 0; j < s.bins.size(); ++j) {
    std::size_t rows = 0;
    for (double t : syn::uniform_times(T, 201))
      if (t >= s.bins.lo[j] && t <= s.bins.hi[j]) ++rows;
    CHECK(rows >= 2);
  }
  // The joined first bins, their rates from segments 0.5 long against a t^(1/3) curve, bias
  // the fit: p = 0.689 against 2/3 here; the ratio of the late, well-sampled rates is exact.
  CHECK(s.primary.exponent == doctest::Approx(2.0 / 3.0).epsilon(0.05));
  CHECK(s.primary.ratio == doctest::Approx(std::pow(10.0, 2.0 / 3.0)).epsilon(1e-3));
}

TEST_CASE("rate_at: exact between centres for a power law; nearest bin outside") {
  log_bins b;
  for (double t : {1.0, 10.0, 100.0}) {
    b.t.push_back(t);
    b.rate.push_back(std::pow(t, -0.7));
  }
  CHECK(rate_at(b, 3.0) == doctest::Approx(std::pow(3.0, -0.7)).epsilon(1e-12));
  CHECK(rate_at(b, 0.1) == b.rate.front());
  CHECK(rate_at(b, 1e3) == b.rate.back());
  CHECK(std::isnan(rate_at(log_bins{}, 1.0)));
}
