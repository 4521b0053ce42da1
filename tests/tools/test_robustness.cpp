// Robustness of the signatures: noise, uneven sampling, few rows, zero and negative rates.
// Expected verdicts are those of the exact curves (test_signatures.cpp derives them).
#include "helpers.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rptdem::tools;
namespace syn = rptdem::tools::synthetic;
using test::make_stage;

namespace {

const analysis_options opt{};
constexpr double T = 100.0;

struct expected_verdict {
  const char* name;
  syn::curve c;
  double t_end;
  bool primary, tertiary, failure;
};

// Verdicts from the exact rates: log and Burgers decelerate (ratio 8.5 and 5.1 >= 3) and
// never accelerate; the three-stage curve (data to 105) passes 100 x its minimum at ~103.4;
// linear creep has ratio 1.
const expected_verdict cases[] = {
    {"log", syn::log_primary(1e-3, 1.0), T, true, false, false},
    {"burgers", syn::burgers(1e-3, 2.0, 1e-5), T, true, false, false},
    {"three-stage", syn::three_stage(1e-3, 1.0, 1e-5, 0.5, 2.0, 110.0), 105.0, true, true, true},
    {"linear", syn::linear(1e-5), T, false, false, false},
};

// End of the analysed span from the exact rates: T, or for the diverging curve the time
// where the exact rate first reaches divergence_factor x its minimum.
double exact_end(const expected_verdict& e) {
  if (!e.failure) return e.t_end;
  const auto [min_rate, t_min] = test::exact_min_rate(e.c, e.t_end);
  double t = t_min;
  while (e.c.rate(t) < opt.divergence_factor * min_rate) t += 1e-4;
  return t;
}

}  // namespace

TEST_CASE("the expected verdicts follow from the exact rates") {
  for (const auto& e : cases) {
    CAPTURE(e.name);
    const double t1 = exact_end(e);
    const double ratio = e.c.rate(0.05 * t1) / e.c.rate(0.5 * t1);
    CHECK((ratio >= opt.primary_ratio_min) == e.primary);
    CHECK(test::exact_secondary_fraction(e.c, t1, opt.secondary_band) >= 0.2);
    const double rise = e.c.rate(t1) / test::exact_min_rate(e.c, t1).first;
    CHECK((rise >= opt.tertiary_rise_min) == e.tertiary);
    if (e.failure) CHECK(t1 < e.t_end);
  }
}

TEST_CASE("noise: verdicts of the exact curves survive Gaussian noise of 1e-6 strain") {
  // sigma = 1e-6 is 0.02-0.1 % of the stage creep strain (1e-3 ... 1e-2), ~10 % of the
  // strain a steady rate of 1e-5 adds per window (2 time units).
  for (const auto& e : cases) {
    for (std::size_t rows : {301u, 2001u}) {
      for (unsigned seed = 1; seed <= 5; ++seed) {
        CAPTURE(e.name);
        CAPTURE(rows);
        CAPTURE(seed);
        const auto t = syn::uniform_times(e.t_end, rows);
        const auto r = analyse_stage(make_stage(e.c, t, 1e-6, seed), opt);
        REQUIRE(r.analysed);
        CHECK(r.linear.primary.pass == e.primary);
        CHECK(r.linear.secondary.pass);
        CHECK(r.linear.tertiary.pass == e.tertiary);
        CHECK(r.failure.failed == e.failure);
        // The early rate is far above the noise: within 5 % of the noise-free estimate.
        const double clean = test::smoothed_rate(e.c, 0.05 * e.t_end, 0.01 * e.t_end);
        CHECK(r.linear.primary.rate_early == doctest::Approx(clean).epsilon(0.05));
      }
    }
  }
}

TEST_CASE("uneven sampling: same verdicts, same rates as uniform sampling") {
  for (const auto& e : cases) {
    CAPTURE(e.name);
    const auto r = analyse_stage(make_stage(e.c, syn::uneven_times(e.t_end, 2001, 11)), opt);
    REQUIRE(r.analysed);
    CHECK(r.linear.primary.pass == e.primary);
    CHECK(r.linear.secondary.pass);
    CHECK(r.linear.tertiary.pass == e.tertiary);
    CHECK(r.failure.failed == e.failure);
    CHECK(r.linear.primary.rate_early ==
          doctest::Approx(test::smoothed_rate(e.c, 0.05 * e.t_end, 0.01 * e.t_end))
              .epsilon(2e-3));
  }
}

TEST_CASE("rows out of time order are sorted before the analysis") {
  auto s = make_stage(cases[0].c, syn::uniform_times(T, 1001));
  auto shuffled = s;
  for (std::size_t i = 0; i + 1 < shuffled.time.size(); i += 2) {
    std::swap(shuffled.time[i], shuffled.time[i + 1]);
    std::swap(shuffled.strain[i], shuffled.strain[i + 1]);
  }
  const auto a = analyse_stage(s, opt), b = analyse_stage(shuffled, opt);
  CHECK(a.linear.primary.ratio == doctest::Approx(b.linear.primary.ratio).epsilon(1e-12));
  CHECK(a.rate_min == doctest::Approx(b.rate_min).epsilon(1e-12));
}

TEST_CASE("few rows: the stage is reported, not analysed, and nothing is claimed") {
  const auto r = analyse_stage(make_stage(cases[0].c, {0.0, 1.0, 2.0, 3.0}), opt);
  CHECK(r.rows == 4);
  CHECK_FALSE(r.analysed);
  CHECK_FALSE(r.linear.primary.pass);
  CHECK_FALSE(r.linear.secondary.pass);
  CHECK_FALSE(r.linear.tertiary.pass);
  CHECK_FALSE(r.failure.failed);
  CHECK_FALSE(r.notes.empty());
  // No time span at all.
  const auto z = analyse_stage(make_stage(cases[0].c, {5.0, 5.0, 5.0, 5.0, 5.0, 5.0}), opt);
  CHECK_FALSE(z.analysed);
}

TEST_CASE("sparse but sufficient rows: analysed, with a note that sampling is coarse") {
  // 11 rows: spacing 10 % of T, five times the 2 % window.
  const auto r = analyse_stage(make_stage(cases[0].c, syn::uniform_times(T, 11)), opt);
  CHECK(r.analysed);
  bool noted = false;
  for (const auto& n : r.notes) noted = noted || n.find("sparse sampling") != std::string::npos;
  CHECK(noted);
}

TEST_CASE("zero rate (no creep): no signature, no NaN in the decisions") {
  auto s = make_stage(syn::linear(0.0), syn::uniform_times(T, 201));
  const auto r = analyse_stage(s, opt);
  REQUIRE(r.analysed);
  CHECK(r.rate_min == 0.0);
  CHECK_FALSE(r.linear.primary.pass);
  CHECK_FALSE(r.linear.primary.ratio_infinite);
  CHECK_FALSE(r.linear.secondary.pass);  // the band needs a positive mean rate
  CHECK_FALSE(r.linear.tertiary.pass);
  CHECK(std::isnan(r.linear.tertiary.rise_ratio));
  CHECK_FALSE(r.failure.failed);
}

TEST_CASE("negative rates (recovery): no creep signature") {
  const auto r = analyse_stage(make_stage(syn::log_primary(-1e-3, 1.0), syn::uniform_times(T, 501)), opt);
  REQUIRE(r.analysed);
  CHECK(r.rate_min < 0.0);
  CHECK_FALSE(r.linear.primary.pass);
  CHECK_FALSE(r.linear.secondary.pass);
  CHECK_FALSE(r.linear.tertiary.pass);
  CHECK_FALSE(r.failure.failed);
}

TEST_CASE("creep that stops: rate at T/2 is zero, primary ratio infinite") {
  // eps = a (1 - exp(-t/tau)) with tau = 1: the rate at T/2 is a e^-50 / tau, which the
  // checker's rate cannot tell from 0 (strain constant to 1e-22); early rate is a e^-5.
  std::vector<double> t = syn::uniform_times(T, 2001), y;
  for (double x : t) y.push_back(1e-3 * (x < 40 ? -std::expm1(-x) : 1.0));
  stage_rows s;
  s.time = t;
  s.strain = y;
  const auto r = analyse_stage(s, opt);
  REQUIRE(r.analysed);
  CHECK(std::abs(r.linear.primary.rate_mid) <= 1e-12 * r.linear.primary.rate_early);
  CHECK((r.linear.primary.ratio_infinite || r.linear.primary.ratio > 1e6));
  CHECK(r.linear.primary.pass);
}
