// Failure criteria (theory §5.6 item 4, 5.4 servo) and the crack criteria of 7.2
// (burst, damage-strain rank correlation).
#include "helpers.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

using namespace rptdem::tools;
namespace syn = rptdem::tools::synthetic;
using test::make_stage;

namespace {
constexpr double T = 100.0;
const auto three_curve = syn::three_stage(1e-3, 1.0, 1e-5, 0.5, 2.0, 110.0);
const auto burgers_curve = syn::burgers(1e-3, 2.0, 1e-5);
}  // namespace

TEST_CASE("failure strain (5.6 4(iii)): failure at the first row beyond it") {
  analysis_options opt;
  // Burgers strain a(1 - e^-t/tau) + b t reaches 1.5005e-3 at t = 50.05 (e^-25 negligible);
  // rows every 0.1: the first row beyond is t = 50.1.
  opt.failure_strain = 1.5005e-3;
  const auto r = analyse_stage(make_stage(burgers_curve, syn::uniform_times(T, 1001)), opt);
  CHECK(r.failure.failed);
  CHECK(r.failure.cause == failure_cause::failure_strain);
  CHECK(r.failure.time == doctest::Approx(50.1).epsilon(1e-9));
  CHECK(r.duration == doctest::Approx(50.1).epsilon(1e-9));  // the stage is cut there
}

TEST_CASE("non-finite strain (the run blew up) is failure at that row") {
  auto s = make_stage(burgers_curve, syn::uniform_times(T, 1001));
  s.strain[800] = std::numeric_limits<double>::infinity();
  const auto r = analyse_stage(s, analysis_options{});
  CHECK(r.failure.failed);
  CHECK(r.failure.cause == failure_cause::non_finite_strain);
  CHECK(r.failure.time == doctest::Approx(80.0));
  CHECK(r.analysed);
}

TEST_CASE("servo criterion (5.4): stress below 0.9 target for > 1 % of the stage") {
  auto s = make_stage(burgers_curve, syn::uniform_times(T, 1001));  // rows every 0.1
  s.stress.assign(s.time.size(), 10.0);
  s.stress_target.assign(s.time.size(), 10.0);
  SUBCASE("a short dip (0.5 % of the stage) is not failure") {
    for (std::size_t i = 300; i < 305; ++i) s.stress[i] = 8.0;
    CHECK_FALSE(analyse_stage(s, analysis_options{}).failure.failed);
  }
  SUBCASE("a dip of 0.9 x target is not below it") {
    for (std::size_t i = 300; i < 400; ++i) s.stress[i] = 9.0;
    CHECK_FALSE(analyse_stage(s, analysis_options{}).failure.failed);
  }
  SUBCASE("losing the load from t = 60 on is failure once 1 % of T has passed") {
    for (std::size_t i = 600; i < s.time.size(); ++i) s.stress[i] = 5.0;
    const auto r = analyse_stage(s, analysis_options{});
    CHECK(r.failure.failed);
    CHECK(r.failure.cause == failure_cause::servo);
    // Below since t = 60; the time below exceeds 0.01 * 100 = 1 after 11 rows of 0.1.
    CHECK(r.failure.time == doctest::Approx(61.1).epsilon(1e-9));
  }
  SUBCASE("the loading ramp (first 2 %) does not count") {
    for (std::size_t i = 0; i < 20; ++i) s.stress[i] = 10.0 * i / 20.0;
    CHECK_FALSE(analyse_stage(s, analysis_options{}).failure.failed);
  }
}

TEST_CASE("a failure flag replaces divergence detection, and is honoured at any row") {
  // Data to 105: divergence would cut at ~103.4; the flag says 104.
  auto s = make_stage(three_curve, syn::uniform_times(105.0, 2101));
  s.failure_flag.assign(s.time.size(), 0.0);
  for (std::size_t i = 2080; i < s.time.size(); ++i) s.failure_flag[i] = 1.0;  // t >= 104
  const auto r = analyse_stage(s, analysis_options{});
  CHECK(r.failure.cause == failure_cause::flag);
  CHECK(r.failure.time == doctest::Approx(104.0));
  // A flag column that never fires: no failure, even though the strain diverges.
  std::fill(s.failure_flag.begin(), s.failure_flag.end(), 0.0);
  CHECK_FALSE(analyse_stage(s, analysis_options{}).failure.failed);
}

TEST_CASE("flag already set on the first rows: failed, not analysed, noted") {
  auto s = make_stage(three_curve, syn::uniform_times(T, 101));
  s.failure_flag.assign(s.time.size(), 1.0);
  const auto r = analyse_stage(s, analysis_options{});
  CHECK(r.failure.failed);
  CHECK(r.failure.time == doctest::Approx(0.0));
  CHECK_FALSE(r.analysed);
}

TEST_CASE("cracks following the strain: rank correlation 1, burst at failure") {
  // N = K eps: dN/dt = K eps_dot, so the ranks coincide (Spearman = 1 up to the grid
  // sampling of the same function), and dN/dt near failure / secondary mean equals the
  // strain-rate ratio, > 10 here: exact rate(100) / mean rate over the secondary ~ 30.
  auto s = make_stage(three_curve, syn::uniform_times(T, 2001));
  s.failure_flag.assign(s.time.size(), 0.0);
  s.failure_flag.back() = 1.0;
  for (double e : s.strain) s.cracks.push_back(1e6 * e);
  const auto r = analyse_stage(s, analysis_options{});
  REQUIRE(r.cracks.evaluated);
  CHECK(r.cracks.rank_correlation == doctest::Approx(1.0).epsilon(1e-9));
  CHECK(r.cracks.correlated);
  CHECK(r.cracks.burst);
  CHECK(r.cracks.burst_ratio >= 10.0);
  // The burst ratio is the strain-rate ratio scaled by K / K.
  CHECK(r.cracks.peak_rate == doctest::Approx(1e6 * r.linear.tertiary.rate_end).epsilon(1e-6));
}

TEST_CASE("cracks against the strain: no correlation, no burst") {
  // N = 1000 ln(1 + t): dN/dt = 1000/(1 + t) only falls, while the strain rate falls, passes
  // its minimum near t = 60 and rises 30x: the two do not share the three phases.
  auto s = make_stage(three_curve, syn::uniform_times(T, 2001));
  for (double t : s.time) s.cracks.push_back(1000.0 * std::log1p(t));
  const auto r = analyse_stage(s, analysis_options{});
  REQUIRE(r.cracks.evaluated);
  CHECK(r.cracks.rank_correlation < 0.7);
  CHECK_FALSE(r.cracks.correlated);
  CHECK_FALSE(r.cracks.burst);  // the crack rate falls towards the end
}

TEST_CASE("crack column with NaN only: crack criteria not evaluated, noted") {
  auto s = make_stage(burgers_curve, syn::uniform_times(T, 101));
  s.cracks.assign(s.time.size(), std::numeric_limits<double>::quiet_NaN());
  const auto r = analyse_stage(s, analysis_options{});
  CHECK(r.analysed);
  CHECK_FALSE(r.cracks.evaluated);
  CHECK_FALSE(r.notes.empty());
}

TEST_CASE("rank correlation: Spearman with ties, undefined for constant series") {
  CHECK(rank_correlation({1, 2, 3, 4}, {10, 20, 30, 40}) == doctest::Approx(1.0));
  CHECK(rank_correlation({1, 2, 3, 4}, {4, 3, 2, 1}) == doctest::Approx(-1.0));
  // Monotone but non-linear: ranks are what count.
  CHECK(rank_correlation({1, 2, 3, 4, 5}, {1, 8, 27, 64, 125}) == doctest::Approx(1.0));
  // Ties: x = {1,2,2,3} ranks {1,2.5,2.5,4}; y = {1,2,3,4}: rho = 4.5 / sqrt(4.5 * 5).
  CHECK(rank_correlation({1, 2, 2, 3}, {1, 2, 3, 4}) == doctest::Approx(4.5 / std::sqrt(22.5)));
  CHECK(std::isnan(rank_correlation({1, 1, 1}, {1, 2, 3})));
  CHECK(std::isnan(rank_correlation({1, 2}, {1, 2})));
}

TEST_CASE("cracks following a Burgers strain: correlated phases, but no burst") {
  // No tertiary: dN/dt near the end equals its secondary value (ratio 1 < 10).
  auto s = make_stage(burgers_curve, syn::uniform_times(T, 2001));
  for (double e : s.strain) s.cracks.push_back(1e6 * e);
  const auto r = analyse_stage(s, analysis_options{});
  REQUIRE(r.cracks.evaluated);
  CHECK(r.cracks.burst_ratio == doctest::Approx(1.0).epsilon(0.01));
  CHECK_FALSE(r.cracks.burst);
}
