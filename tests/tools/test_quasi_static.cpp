// The quasi-static part of a stage (theory §7.2.0): rows with R_u above 1e-3 or kappa at its
// floor are not quasi-static; a failed stage that ends in such rows ends in a collapse, the
// failure event, whose strain is reported apart from creep and never counts as tertiary.
// Expected strains and times come from the closed-form histories.
#include "helpers.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rptdem::tools;
namespace syn = rptdem::tools::synthetic;

namespace {

constexpr double T = 100.0;
constexpr double floor_kappa = 100.0;
const auto creep = syn::power(1e-3, 1.0 / 3.0);  // Andrade: decays throughout, no tertiary

analysis_options qs_options() {
  analysis_options o;
  o.ramp_fraction = 0.0;  // the hold starts at the first row
  o.kappa_floor = floor_kappa;
  return o;
}

// A failed stage: Andrade creep, then from t_c a collapse at the kappa floor with R_u 5e-3
// adding `jump` of strain linearly up to T, where the failure flag is set.
constexpr double t_c = 0.98 * T, jump = 5e-3;
stage_rows collapsing_stage(bool with_columns) {
  stage_rows s = test::make_stage(creep, syn::uniform_times(T, 5001));
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    const double t = s.time[i];
    const bool collapse = t > t_c + 1e-9;
    if (collapse) s.strain[i] += jump * (t - t_c) / (T - t_c);
    s.failure_flag.push_back(i + 1 == s.time.size() ? 1.0 : 0.0);
    if (with_columns) {
      s.unbalanced.push_back(collapse ? 5e-3 : 1e-5);
      s.kappa.push_back(collapse ? floor_kappa : 1e6);
    }
  }
  return s;
}

}  // namespace

TEST_CASE("a collapse at the kappa floor is the failure event, not tertiary creep") {
  // Without the columns the whole stage counts: the collapse looks like tertiary creep.
  const auto blind = analyse_stage(collapsing_stage(false), qs_options());
  REQUIRE(blind.failure.failed);
  CHECK_FALSE(blind.quasi_static.evaluated);
  CHECK(blind.tertiary.pass);
  CHECK(blind.creep_strain == doctest::Approx(creep.strain(T) + jump).epsilon(1e-9));

  const auto r = analyse_stage(collapsing_stage(true), qs_options());
  REQUIRE(r.failure.failed);
  const auto& q = r.quasi_static;
  CHECK(q.evaluated);
  CHECK(q.t_end == doctest::Approx(t_c).epsilon(1e-12));
  CHECK(q.time == doctest::Approx(t_c).epsilon(1e-12));  // quasi-static time to failure
  CHECK(q.other_rows == 0);
  REQUIRE(q.collapse.present);
  CHECK(q.collapse.dynamic);
  CHECK(q.collapse.rows == 100);  // the rows after 0.98 T, 0.02 apart
  CHECK(q.collapse.duration == doctest::Approx(T - t_c).epsilon(1e-9));
  CHECK(q.collapse.strain == doctest::Approx(jump + creep.strain(T) - creep.strain(t_c)).epsilon(1e-9));
  // Every row of it is at the floor: from the first one (0.02 after t_c) to failure.
  CHECK(q.collapse.floor_duration == doctest::Approx(T - t_c - 0.02).epsilon(1e-9));
  const double first = t_c + 0.02;
  CHECK(q.collapse.floor_strain ==
        doctest::Approx(jump * (T - first) / (T - t_c) + creep.strain(T) - creep.strain(first))
            .epsilon(1e-9));
  CHECK(r.creep_strain == doctest::Approx(creep.strain(t_c)).epsilon(1e-9));
  // The quasi-static part only decays: its end rate is below the minimum binned rate.
  REQUIRE(r.tertiary.evaluated);
  CHECK(r.tertiary.rise_ratio < 1.0);
  CHECK_FALSE(r.tertiary.pass);
  // The secondary interval is judged against the quasi-static time to failure.
  CHECK(r.secondary.length_fraction ==
        doctest::Approx((r.secondary.t_end - r.secondary.t_begin) / t_c).epsilon(1e-9));
}

TEST_CASE("tertiary creep under quasi-static control is tertiary: rise >= 10x eps_min") {
  // Log primary + steady + c / (t_f - t), the failure flag at T = 100 < t_f = 102: the exact
  // rate at T is a/(tau+T) + b + c/4 = 2.5e-3, ~ 30x the minimum; kappa stays high.
  const auto c = syn::three_stage(1e-3, 1.0, 1e-5, 1e-2, 1.0, 102.0);
  stage_rows s = test::make_stage(c, syn::uniform_times(T, 5001));
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    s.failure_flag.push_back(i + 1 == s.time.size() ? 1.0 : 0.0);
    s.unbalanced.push_back(2e-4);
    s.kappa.push_back(1e4);
  }
  const auto r = analyse_stage(s, qs_options());
  CHECK_FALSE(r.quasi_static.collapse.present);
  CHECK(r.quasi_static.t_end == doctest::Approx(T));
  REQUIRE(r.tertiary.evaluated);
  CHECK(r.tertiary.accelerating);
  // Bounds from the closed form: the smoothed end rate (one-sided window) lies below the
  // exact one; eps_min is a bin average >= the exact minimum.
  const auto [exact_min, at] = test::exact_min_rate(c, T);
  CHECK(r.binned_rate_min >= exact_min);
  CHECK(r.tertiary.rate_end <= c.rate(T));
  CHECK(r.tertiary.rise_ratio >= 10.0);
  CHECK(r.tertiary.rise_ratio <= c.rate(T) / exact_min);
  CHECK(r.tertiary.pass);
}

TEST_CASE("a burst within the hold stays in it, and is counted") {
  // R_u above 1e-3 on the rows in [30, 31]; rows 0.02 apart.
  stage_rows s = test::make_stage(creep, syn::uniform_times(T, 5001));
  for (double t : s.time) {
    s.unbalanced.push_back(t >= 30.0 - 1e-9 && t <= 31.0 + 1e-9 ? 2e-3 : 1e-5);
    s.kappa.push_back(1e6);
  }
  const auto r = analyse_stage(s, qs_options());
  const auto& q = r.quasi_static;
  CHECK(q.t_end == doctest::Approx(T));
  CHECK(q.other_rows == 51);
  // The intervals touching those rows: [29.98, 31.02].
  CHECK(q.other_time_fraction == doctest::Approx(1.04 / T).epsilon(1e-9));
  CHECK(q.other_strain == doctest::Approx(creep.strain(31.02) - creep.strain(29.98)).epsilon(1e-6));
  CHECK(r.creep_strain == doctest::Approx(creep.strain(T)).epsilon(1e-9));
}

TEST_CASE("kappa at its floor with R_u below the limit: not quasi-static, not dynamic") {
  stage_rows s = collapsing_stage(true);
  for (auto& u : s.unbalanced) u = 1e-5;
  const auto r = analyse_stage(s, qs_options());
  REQUIRE(r.quasi_static.collapse.present);
  CHECK_FALSE(r.quasi_static.collapse.dynamic);
  CHECK(r.quasi_static.t_end == doctest::Approx(t_c));
}

TEST_CASE("a hold that ends in rows not quasi-static: its part ends before them, noted") {
  stage_rows s = collapsing_stage(true);
  s.failure_flag.clear();
  analysis_options o = qs_options();
  o.divergence_factor = 1e9;  // no divergence failure either
  const auto r = analyse_stage(s, o);
  REQUIRE_FALSE(r.failure.failed);
  CHECK_FALSE(r.quasi_static.collapse.present);
  CHECK(r.quasi_static.tail_rows == 100);
  CHECK(r.quasi_static.t_end == doctest::Approx(t_c));
  bool noted = false;
  for (const auto& n : r.notes) noted = noted || n.find("not quasi-static") != std::string::npos;
  CHECK(noted);
}

TEST_CASE("a kappa column without its floor is refused, naming the option") {
  history h;
  h.columns.time = "t";
  h.columns.strain = "eps";
  h.columns.kappa = "kappa";
  for (double t : syn::uniform_times(T, 11)) {
    h.time.push_back(t);
    h.strain.push_back(creep.strain(t));
    h.stage.push_back(0);
    h.kappa.push_back(1e3);
  }
  CHECK_THROWS_WITH_AS(analyse(h, analysis_options{}), doctest::Contains("--kappa-floor"),
                       input_error);
}
