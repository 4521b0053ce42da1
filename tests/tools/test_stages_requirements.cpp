// Multistage analysis (the first criteria's stress fit, kept as an informative figure),
// --require specs and the JSON verdict structure.
#include "creep_signature/report.hpp"
#include "helpers.hpp"

#include <rptdem/core/parameter_error.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <string>

using namespace rptdem::tools;
namespace syn = rptdem::tools::synthetic;

namespace {

constexpr double T = 100.0;

// Stages of linear creep at stresses 10, 20, ... with rates b_k (any list), T each.
history multistage(const std::vector<double>& rates, bool with_cracks = false) {
  history h;
  // Built whole, not assigned member by member: GCC 12 at -O3 reports a false
  // -Wrestrict inside std::string::operator=(const char*) here (GCC PR 105329).
  h.columns = {.time = "t", .strain = "eps", .stage = "stage", .failure_flag = "",
               .cracks = "", .stress = "sigma", .stress_target = "", .unbalanced = "", .kappa = ""};
  double t0 = 0.0, e0 = 0.0;
  for (std::size_t k = 0; k < rates.size(); ++k) {
    for (int i = 0; i <= 200; ++i) {
      const double t = T * i / 200.0;
      h.time.push_back(t0 + t);
      h.strain.push_back(e0 + rates[k] * t);
      h.stage.push_back(static_cast<long>(k));
      h.stress.push_back(10.0 * static_cast<double>(k + 1));
      if (with_cracks) h.cracks.push_back(1e3 * t);
    }
    t0 += T + 0.5;
    e0 += rates[k] * T;
  }
  h.rows_read = h.time.size();
  return h;
}

}  // namespace

TEST_CASE("stress dependence: rate_min = b0 exp(k sigma) gives slope k and R^2 = 1") {
  const double b0 = 1e-6, k = 0.08;  // per stress unit
  std::vector<double> rates;
  for (int s = 1; s <= 4; ++s) rates.push_back(b0 * std::exp(k * 10.0 * s));
  const auto a = analyse(multistage(rates), analysis_options{});
  REQUIRE(a.stages.size() == 4);
  const auto& sd = a.stress;
  CHECK(sd.evaluated);
  CHECK(sd.stages_used == 4);
  CHECK(sd.slope == doctest::Approx(k).epsilon(1e-6));
  CHECK(sd.intercept == doctest::Approx(std::log(b0)).epsilon(1e-6));
  CHECK(sd.r2 == doctest::Approx(1.0).epsilon(1e-9));
  CHECK(sd.pass);
  CHECK(sd.creep_strain_increasing);
  for (std::size_t i = 0; i < 4; ++i)
    CHECK(a.stages[i].creep_strain == doctest::Approx(rates[i] * T * 0.98).epsilon(1e-9));
}

TEST_CASE("stress dependence: off the exponential, too few stages, non-positive rates") {
  SUBCASE("one stage e^3 off the line: R^2 below 0.9") {
    // y = ln b = {0.8, 1.6, 4.8, 3.2} at x = {1, 2, 3, 4} (x 10): by hand, Sxy = 5.2,
    // Sxx = 5, Syy = 9.44, R^2 = Sxy^2 / (Sxx Syy) = 27.04 / 47.2 = 0.573.
    const auto a = analyse(multistage({std::exp(0.8), std::exp(1.6), std::exp(4.8), std::exp(3.2)}),
                           analysis_options{});
    CHECK(a.stress.r2 == doctest::Approx(27.04 / 47.2).epsilon(1e-9));
    CHECK_FALSE(a.stress.pass);
    CHECK_FALSE(a.stress.creep_strain_increasing);
  }
  SUBCASE("two stages only") {
    const auto a = analyse(multistage({1e-6, 2e-6}), analysis_options{});
    CHECK(a.stress.stages_used == 2);
    CHECK_FALSE(a.stress.pass);
  }
  SUBCASE("a stage without creep is left out, with a note") {
    const auto a = analyse(multistage({1e-6, 0.0, 4e-6, 8e-6}), analysis_options{});
    CHECK(a.stress.stages_used == 3);
    CHECK_FALSE(a.stress.notes.empty());
  }
}

TEST_CASE("stress dependence over chosen stages: stress_dependence(stages, opt, {1, 2, 3})") {
  // Stage 0 creeps 5x faster than the exponential through stages 1-3 (a first stage loaded
  // from zero): over all four stages the fit fails and creep strain is not increasing; over
  // stages 1-3 the line is exact (slope k, R^2 = 1).
  const double b0 = 1e-6, k = 0.08;
  std::vector<double> rates{5.0 * b0 * std::exp(k * 20.0)};
  for (int s = 2; s <= 4; ++s) rates.push_back(b0 * std::exp(k * 10.0 * s));
  const auto a = analyse(multistage(rates), analysis_options{});
  CHECK_FALSE(a.stress.pass);
  CHECK_FALSE(a.stress.creep_strain_increasing);
  const auto sub = stress_dependence(a.stages, a.options, {1, 2, 3});
  CHECK(sub.pass);
  CHECK(sub.stage_ids == std::vector<long>{1, 2, 3});
  CHECK(sub.slope == doctest::Approx(k).epsilon(1e-6));
  CHECK(sub.r2 == doctest::Approx(1.0).epsilon(1e-9));
  CHECK(sub.creep_strain_increasing);
  CHECK_FALSE(stress_dependence(a.stages, a.options, {1, 2}).pass);  // < stress_stages_min
  // Its requirement names are retired, each naming its replacement (theory §7.2.2).
  CHECK_THROWS_WITH_AS(parse_requirement("stress-dependence:1-3"),
                       doctest::Contains("use stress-exponent"), input_error);
  CHECK_THROWS_WITH_AS(parse_requirement("no-creep-strain-increasing"),
                       doctest::Contains("use creep-per-step"), input_error);
}

TEST_CASE("requirements: grammar") {
  const auto r = parse_requirement("no-failure:0-3,5,last");
  CHECK(r.sig == signature::failure);
  CHECK(r.negated);
  REQUIRE(r.stages.size() == 3);
  CHECK(r.stages[0].lo == 0);
  CHECK(r.stages[0].hi == 3);
  CHECK(r.stages[1].lo == 5);
  CHECK(r.stages[2].k == stage_selector::kind::last);
  CHECK(parse_requirement("stress-exponent").sig == signature::stress_exponent);
  CHECK(parse_requirement("stress-exponent").stages.empty());  // every stage
  CHECK(parse_requirement("creep-per-step:1-3").stages[0].hi == 3);
  CHECK(parse_requirement("tertiary:all").stages[0].k == stage_selector::kind::all);
  for (const char* bad : {"primery:0", "primary", "primary:", "primary:a", "primary:3-1",
                          "stress-exponent:", "tertiary:1-x", "failure:0,,1",
                          "stress-dependence", "creep-strain-increasing:1-3"})
    CHECK_THROWS_AS(parse_requirement(bad), input_error);
}

TEST_CASE("requirements: met, failed, missing and unanalysed stages") {
  analysis_result a;
  for (long id = 0; id < 3; ++id) {
    stage_result s;
    s.id = id;
    s.analysed = id != 2;
    s.primary.evaluated = true;
    s.primary.pass = id == 0;
    s.failure.failed = false;
    a.stages.push_back(s);
  }
  auto run = [&](const char* spec) { return check(parse_requirement(spec), a); };
  CHECK(run("primary:0").met);
  const auto one = run("primary:0-1");
  CHECK_FALSE(one.met);
  CHECK(one.failed_stages == std::vector<long>{1});
  CHECK(run("no-primary:1").met);
  const auto missing = run("primary:0,7");
  CHECK_FALSE(missing.met);
  CHECK(missing.missing_stages == std::vector<long>{7});
  const auto unknown = run("no-primary:2");  // too few rows to tell either way
  CHECK_FALSE(unknown.met);
  CHECK(unknown.unanalysed_stages == std::vector<long>{2});
  CHECK(run("no-failure:0-1").met);
  CHECK_FALSE(run("no-failure:all").met);  // stage 2 is not analysed
  CHECK(run("primary:first").met);
  CHECK_FALSE(run("primary:last").met);
  CHECK_FALSE(run("stress-exponent").met);  // no stress column: not evaluated
  CHECK_FALSE(run("creep-per-step:0-1").met);
}

TEST_CASE("JSON verdict: structure, nulls for undefined numbers, verdict from requirements") {
  auto h = multistage({1e-6, 2e-6, 4e-6}, true);
  const analysis_options opt;
  const auto a = analyse(h, opt);
  std::vector<requirement_result> reqs{check(parse_requirement("secondary:all"), a),
                                       check(parse_requirement("primary:0"), a)};
  const auto j = make_report({"h.csv", h.columns}, opt, a, reqs);
  CHECK(j.at("tool") == "rptdem_creep_signature");
  CHECK(j.at("format_version") == 2);
  CHECK(j.at("input").at("time_column") == "t");
  CHECK(j.at("input").at("failure_column").is_null());
  CHECK(j.at("criteria").at("window_fraction") == 0.02);
  REQUIRE(j.at("stages").size() == 3);
  const auto& s0 = j.at("stages")[0];
  for (const char* key : {"stage", "rows", "analysed", "t_begin", "t_end", "duration", "window",
                          "rate_min", "t_rate_min", "t_hold", "hold_from_stress", "creep_strain",
                          "stress", "primary",
                          "secondary", "tertiary", "failure", "cracks", "notes"})
    CHECK_MESSAGE(s0.contains(key), key);
  CHECK(s0.at("primary").at("pass") == false);
  CHECK(s0.at("secondary").at("pass") == true);
  CHECK(s0.at("failure").at("cause").is_null());
  CHECK(s0.at("failure").at("time").is_null());  // NaN -> null
  CHECK(s0.at("cracks").contains("rank_correlation"));
  CHECK(j.at("stages")[0].at("notes").is_array());
  CHECK(j.at("stress_dependence").at("stages_used") == 3);
  REQUIRE(j.at("requirements").size() == 2);
  CHECK(j.at("requirements")[0].at("met") == true);
  CHECK(j.at("requirements")[1].at("met") == false);
  CHECK(j.at("requirements")[1].at("failed_stages") == nlohmann::json::array({0}));
  CHECK(j.at("verdict") == "fail");
  CHECK(make_report({"h.csv", h.columns}, opt, a, {reqs[0]}).at("verdict") == "pass");
  CHECK(make_report({"h.csv", h.columns}, opt, a, {}).at("verdict") == "pass");
  // Round trip: the dump is valid JSON.
  CHECK(nlohmann::json::parse(j.dump()) == j);
}

TEST_CASE("options: validate() names the bad option") {
  analysis_options o;
  o.window_fraction = -1;
  try {
    o.validate();
    FAIL("no throw");
  } catch (const rptdem::parameter_error& e) {
    CHECK(e.name() == "window_fraction");
  }
  o = {};
  o.primary_mid = 0.01;  // below primary_early
  CHECK_THROWS_AS(o.validate(), rptdem::parameter_error);
  // Counts are bounded above too: a negative count wrapped to unsigned is refused.
  o = {};
  o.min_rows = static_cast<std::size_t>(-1);
  CHECK_THROWS_AS(o.validate(), rptdem::parameter_error);
  o = {};
  o.grid_intervals = 100000000;
  CHECK_THROWS_AS(o.validate(), rptdem::parameter_error);
}

TEST_CASE("requirements: a stage number beyond the ids a history holds is refused") {
  CHECK_THROWS_AS(parse_requirement("primary:-99999999999999999999-5"), input_error);
  CHECK_THROWS_AS(parse_requirement("primary:0-9223372036854775807"), input_error);
  CHECK_NOTHROW(parse_requirement("primary:-3-5"));
}
