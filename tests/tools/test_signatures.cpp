// Creep-stage signatures (theory §7.2) on analytic creep curves: the expected values come
// from the curves' exact rates, never from the checker's own output.
#include "helpers.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rptdem::tools;
namespace syn = rptdem::tools::synthetic;
using test::make_stage;

namespace {

const analysis_options opt{};
constexpr double T = 100.0;  // stage duration [time unit]

// Log-time primary creep, eps = a ln(1 + t/tau): exact rate a/(tau + t).
const auto log_curve = syn::log_primary(1e-3, 1.0);
// Burgers: Kelvin primary a(1 - exp(-t/tau)) + steady b t; exact rate a/tau e^-t/tau + b.
const auto burgers_curve = syn::burgers(1e-3, 2.0, 1e-5);
// Three-stage: log primary + steady + c/(t_f - t)^2, singular at t_f = 110; failure is
// declared at t = 100 (the cut), where the exact rate is 2c/10^3 ~ 30x its minimum.
const auto three_curve = syn::three_stage(1e-3, 1.0, 1e-5, 0.5, 2.0, 110.0);
// Steady creep only.
const auto linear_curve = syn::linear(1e-5);

// Half-width of the smoothing window: 1 % of the stage duration.
constexpr double h = 0.5 * 0.02 * T;
// The checker's rate is the exact rate averaged by a triangular kernel (box * box); with
// dense sampling it must equal test::smoothed_rate of the exact curve up to the
// piecewise-linear interpolation error, ~ (dt/h)^2 / 12 relative.
constexpr double interpolation_error = 1e-3;

}  // namespace

TEST_CASE("log-time primary curve: primary yes (ratio (tau+T/2)/(tau+T/20)), tertiary no") {
  const auto r = analyse_stage(make_stage(log_curve, syn::uniform_times(T, 2001)), opt);
  REQUIRE(r.analysed);
  // Exact rates: (tau + T/2) / (tau + T/20) = 8.5 >= 3. Smoothing biases the early rate up
  // by ~2 % (0.5 var f''/f of the triangular kernel), which the closed form includes.
  const double exact = (1.0 + 0.5 * T) / (1.0 + 0.05 * T);
  const double smoothed = test::smoothed_rate(log_curve, 0.05 * T, h) /
                          test::smoothed_rate(log_curve, 0.5 * T, h);
  CHECK(smoothed == doctest::Approx(exact).epsilon(0.03));
  CHECK(r.linear.primary.ratio == doctest::Approx(smoothed).epsilon(interpolation_error));
  CHECK(r.linear.primary.rate_early ==
        doctest::Approx(test::smoothed_rate(log_curve, 0.05 * T, h)).epsilon(interpolation_error));
  CHECK(r.linear.primary.monotone);
  CHECK(r.linear.primary.pass);
  CHECK_FALSE(r.linear.tertiary.pass);
  CHECK_FALSE(r.linear.tertiary.accelerating);
  // The rate only falls, so its minimum is at the end: rise ratio 1.
  CHECK(r.linear.tertiary.rise_ratio == doctest::Approx(1.0).epsilon(1e-9));
  CHECK(r.rate_min == doctest::Approx(log_curve.rate(T)).epsilon(1e-3));
  CHECK_FALSE(r.failure.failed);
  // The late part of log creep is flat enough for the +-30 % band of the secondary criterion.
  const double sec = test::exact_secondary_fraction(log_curve, T, opt.secondary_band);
  CHECK(r.linear.secondary.length_fraction == doctest::Approx(sec).epsilon(0.03));
  CHECK(r.linear.secondary.pass == (sec >= 0.2));
}

TEST_CASE("Burgers primary + secondary curve: secondary over the steady part") {
  const auto r = analyse_stage(make_stage(burgers_curve, syn::uniform_times(T, 2001)), opt);
  REQUIRE(r.analysed);
  // Exact rates at 0.05 T and 0.5 T: 1 + (a/tau)/b e^-2.5 = 5.10 >= 3. The triangular
  // kernel multiplies the Kelvin term by (sinh(u)/u)^2, u = h/tau: 1 + 4.104 * 1.086 = 5.46.
  const double exact = burgers_curve.rate(0.05 * T) / burgers_curve.rate(0.5 * T);
  REQUIRE(exact >= 3.0);
  const double u = h / burgers_curve.tau;
  const double kernel = std::pow(std::sinh(u) / u, 2);
  const double smoothed = 1.0 + (exact - 1.0) * kernel;
  CHECK(test::smoothed_rate(burgers_curve, 0.05 * T, h) /
            test::smoothed_rate(burgers_curve, 0.5 * T, h) ==
        doctest::Approx(smoothed).epsilon(1e-9));
  CHECK(r.linear.primary.ratio == doctest::Approx(smoothed).epsilon(interpolation_error));
  CHECK(r.linear.primary.pass);
  const double sec = test::exact_secondary_fraction(burgers_curve, T, opt.secondary_band);
  REQUIRE(sec > 0.8);  // the Kelvin term is below 30 % of b after ~5 tau
  CHECK(r.linear.secondary.pass);
  CHECK(r.linear.secondary.length_fraction == doctest::Approx(sec).epsilon(0.02));
  CHECK(r.linear.secondary.mean_rate == doctest::Approx(1e-5).epsilon(0.05));
  CHECK(r.rate_min == doctest::Approx(1e-5).epsilon(1e-3));
  CHECK_FALSE(r.linear.tertiary.pass);
  CHECK_FALSE(r.failure.failed);
}

TEST_CASE("pure linear creep: no primary, secondary over the whole stage, no tertiary") {
  const auto r = analyse_stage(make_stage(linear_curve, syn::uniform_times(T, 501)), opt);
  REQUIRE(r.analysed);
  CHECK(r.linear.primary.ratio == doctest::Approx(1.0).epsilon(1e-9));
  CHECK_FALSE(r.linear.primary.pass);
  CHECK_FALSE(r.linear.primary.monotone);
  CHECK(r.linear.secondary.pass);
  CHECK(r.linear.secondary.length_fraction == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(r.linear.secondary.mean_rate == doctest::Approx(1e-5).epsilon(1e-9));
  CHECK(r.rate_min == doctest::Approx(1e-5).epsilon(1e-9));
  CHECK_FALSE(r.linear.tertiary.pass);
  CHECK_FALSE(r.failure.failed);
  CHECK(r.creep_strain == doctest::Approx(1e-5 * T * (1 - opt.ramp_fraction)).epsilon(1e-9));
}

TEST_CASE("three-stage curve cut at failure (flag): tertiary and failure") {
  auto s = make_stage(three_curve, syn::uniform_times(T, 2001));
  s.failure_flag.assign(s.time.size(), 0.0);
  s.failure_flag.back() = 1.0;
  const auto r = analyse_stage(s, opt);
  REQUIRE(r.analysed);
  CHECK(r.failure.failed);
  CHECK(r.failure.cause == failure_cause::flag);
  CHECK(r.failure.time == doctest::Approx(T));
  CHECK(r.failure.time_to_failure == doctest::Approx(T));
  const auto [min_rate, t_min] = test::exact_min_rate(three_curve, T);
  CHECK(r.rate_min == doctest::Approx(min_rate).epsilon(0.02));
  CHECK(r.t_rate_min == doctest::Approx(t_min).epsilon(0.1));
  // Exact rise at the cut: rate(100)/min ~ 30; the one-sided end estimate sees less.
  REQUIRE(three_curve.rate(T) / min_rate > 25.0);
  CHECK(r.linear.tertiary.rise_ratio >= opt.tertiary_rise_min);
  CHECK(r.linear.tertiary.rise_ratio <= three_curve.rate(T) / min_rate * 1.01);
  CHECK(r.linear.tertiary.accelerating);
  CHECK(r.linear.tertiary.pass);
  const double sec = test::exact_secondary_fraction(three_curve, T, opt.secondary_band);
  CHECK(r.linear.secondary.pass == (sec >= 0.2));
}

TEST_CASE("three-stage curve without a flag: failure by strain divergence (5.6 4(i))") {
  // Data run on to t = 105; the exact rate passes 100 x its minimum at t_c where
  // 2c/(t_f - t_c)^3 + (rest) = 100 min; the checker must cut there (within a window).
  const double t_end = 105.0;
  const auto r = analyse_stage(make_stage(three_curve, syn::uniform_times(t_end, 2101)), opt);
  REQUIRE(r.analysed);
  const auto [min_rate, t_min] = test::exact_min_rate(three_curve, t_end);
  double t_c = t_min;
  while (three_curve.rate(t_c) < opt.divergence_factor * min_rate) t_c += 1e-4;
  CHECK(r.failure.failed);
  CHECK(r.failure.cause == failure_cause::divergence);
  CHECK(r.failure.time == doctest::Approx(t_c).epsilon(opt.window_fraction * t_end / t_c));
  // The analysis ends at the last row at or before the failure time (rows every 0.05).
  CHECK(r.t_end <= r.failure.time);
  CHECK(r.t_end > r.failure.time - 0.05 - 1e-9);
  CHECK(r.linear.tertiary.pass);
}

TEST_CASE("stable creep never triggers divergence failure or tertiary") {
  for (const auto& c : {log_curve, burgers_curve, linear_curve}) {
    const auto r = analyse_stage(make_stage(c, syn::uniform_times(T, 1001)), opt);
    CHECK_FALSE(r.failure.failed);
    CHECK_FALSE(r.linear.tertiary.pass);
  }
}

TEST_CASE("a step up to a faster steady rate is not tertiary (no acceleration at the end)") {
  // eps = b t, then 20 b after T/2: the final rate is 20 x the minimum, but constant over
  // the last 10 % of the stage, so d(rate)/dt > 0 fails there.
  stage_rows s;
  s.time = syn::uniform_times(T, 1001);
  for (double t : s.time) s.strain.push_back(t < 50.0 ? 1e-5 * t : 5e-4 + 2e-4 * (t - 50.0));
  const auto r = analyse_stage(s, opt);
  REQUIRE(r.analysed);
  CHECK(r.linear.tertiary.rise_ratio == doctest::Approx(20.0).epsilon(1e-6));
  CHECK_FALSE(r.linear.tertiary.accelerating);
  CHECK_FALSE(r.linear.tertiary.pass);
}

TEST_CASE("primary needs a monotone decrease: a reloading bump fails it despite the ratio") {
  // Log creep plus a second Kelvin unit switched on at 0.3 T: the rate jumps up by
  // a2/tau2 = 1e-4 (exact) in the middle of [0.05 T, 0.5 T] and decays again with tau2 = 2,
  // so rate(0.05 T)/rate(0.5 T) stays 8.5 but the decrease is not monotone.
  stage_rows s;
  s.time = syn::uniform_times(T, 2001);
  const auto kelvin = syn::burgers(2e-4, 2.0, 0.0);
  for (double t : s.time) s.strain.push_back(log_curve.strain(t) + (t > 30.0 ? kelvin.strain(t - 30.0) : 0.0));
  const auto r = analyse_stage(s, opt);
  REQUIRE(r.analysed);
  CHECK(r.linear.primary.ratio >= opt.primary_ratio_min);
  CHECK_FALSE(r.linear.primary.monotone);
  CHECK_FALSE(r.linear.primary.pass);
}
