// Trends across stages of theory §7.2.2 (i') and (ii'): multistage log creep whose
// coefficient follows a power of the stage stress, with a first load step five times the
// others. The expected n, ratios and stage sets follow from the closed forms.
#include "helpers.hpp"

#include "creep_signature/requirements.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rptdem::tools;
namespace syn = rptdem::tools::synthetic;

namespace {

constexpr double T = 100.0, tau = 1e-7 * T;  // log creep a ln(1 + t/tau): dε/d ln t = a

// Stages at 50, 60, 70, 80 MPa (the first loaded from 0: a step of 50, then steps of 10),
// stresses in Pa; creep a_k = A (sigma_k / 50 MPa)^n from the load on, one row before it at
// the previous stress. `failed`: the last stage's flag is set at its end.
history multistage(double n, bool failed = false) {
  history h;
  h.columns = {"t", "eps", "stage", "failed", "", "sigma", "sigma_target", "", ""};
  const double A = 1e-4;
  double t0 = 0.0, e0 = 0.0, before = 0.0;
  for (long k = 0; k < 4; ++k) {
    const double sigma = (50.0 + 10.0 * static_cast<double>(k)) * 1e6;
    const auto c = syn::log_primary(A * std::pow(sigma / 50e6, n), tau);
    h.time.push_back(t0);  // the stress before the load step
    h.strain.push_back(e0);
    h.stage.push_back(k);
    h.stress.push_back(before);
    h.stress_target.push_back(sigma);
    h.failure_flag.push_back(0.0);
    const auto times = syn::log_times(1e-5 * T, T, 1500);
    for (std::size_t i = 0; i < times.size(); ++i) {
      h.time.push_back(t0 + 1e-6 * T + times[i]);
      h.strain.push_back(e0 + c.strain(times[i]));
      h.stage.push_back(k);
      h.stress.push_back(sigma);
      h.stress_target.push_back(sigma);
      h.failure_flag.push_back(failed && k == 3 && i + 1 == times.size() ? 1.0 : 0.0);
    }
    t0 += 1.1 * T;
    e0 += c.strain(T);
    before = sigma;
  }
  h.rows_read = h.time.size();
  return h;
}

analysis_options trend_options() {
  analysis_options o;
  o.hold_tolerance = 0.005;  // the hold starts where the stress reaches the stage's
  o.stress_per_mpa = 1e6;    // stresses in Pa
  return o;
}

}  // namespace

TEST_CASE("(ii') log-creep coefficient ~ sigma^3: n = 3 over the equal-step holds 1-3") {
  const auto a = analyse(multistage(3.0), trend_options());
  REQUIRE(a.stages.size() == 4);
  CHECK(a.stages[0].load_step == doctest::Approx(50e6));
  CHECK(a.stages[2].load_step == doctest::Approx(10e6));
  CHECK(a.stages[1].log_creep_coefficient == doctest::Approx(1e-4 * std::pow(1.2, 3)).epsilon(1e-3));
  const auto& t = a.trends;
  CHECK(t.reference_step == doctest::Approx(10.0));
  CHECK(t.stage_ids == std::vector<long>{1, 2, 3});  // stage 0's step of 50 MPa is exempt
  CHECK(t.exponent == doctest::Approx(3.0).epsilon(1e-3));
  CHECK(t.r2 == doctest::Approx(1.0).epsilon(1e-6));
  CHECK(t.exponent_pass);
  // (i'): creep per MPa of step a_k ln(1 + T/tau) / 10 rises as sigma^3: (80/60)^3 = 2.37.
  CHECK(t.creep_per_step[0] ==
        doctest::Approx(1e-4 * std::pow(1.2, 3) * std::log1p(T / tau) / 10.0).epsilon(1e-3));
  CHECK(t.creep_ratio == doctest::Approx(std::pow(80.0 / 60.0, 3)).epsilon(1e-3));
  CHECK(t.creep_increasing);
  CHECK(t.creep_pass);
  auto run = [&](const char* spec) { return check(parse_requirement(spec), a); };
  CHECK(run("stress-exponent").met);
  CHECK(run("creep-per-step").met);
  CHECK_FALSE(run("no-stress-exponent").met);
}

TEST_CASE("(i'), (ii') not met by linear stress dependence (n = 1)") {
  const auto a = analyse(multistage(1.0), trend_options());
  const auto& t = a.trends;
  CHECK(t.exponent == doctest::Approx(1.0).epsilon(1e-3));
  CHECK_FALSE(t.exponent_pass);
  CHECK(t.creep_ratio == doctest::Approx(80.0 / 60.0).epsilon(1e-3));  // 1.33 < 1.5
  CHECK(t.creep_increasing);
  CHECK_FALSE(t.creep_pass);
  CHECK_FALSE(check(parse_requirement("stress-exponent"), a).met);
  CHECK_FALSE(check(parse_requirement("creep-per-step"), a).met);
}

TEST_CASE("a failed stage is left out; fewer than 3 holds give no sigma^n verdict") {
  const auto a = analyse(multistage(3.0, true), trend_options());
  CHECK(a.trends.stage_ids == std::vector<long>{1, 2});
  CHECK(a.trends.exponent == doctest::Approx(3.0).epsilon(1e-3));  // two points: still a line
  CHECK_FALSE(a.trends.exponent_pass);                             // but < stress_stages_min
  CHECK(a.trends.creep_pass);  // (80 -> 70) 1.2^3 ... (70/60)^3 = 1.59 >= 1.5
}

TEST_CASE("over chosen stages: a stage id with no row leaves the requirement unmet") {
  const auto a = analyse(multistage(3.0), trend_options());
  const auto sub = check(parse_requirement("stress-exponent:1-3"), a);
  CHECK(sub.met);
  REQUIRE(sub.trend.has_value());
  CHECK(sub.trend->stage_ids == std::vector<long>{1, 2, 3});
  const auto two = check(parse_requirement("stress-exponent:2-3"), a);
  CHECK_FALSE(two.met);  // two holds
  const auto missing = check(parse_requirement("creep-per-step:1-3,7"), a);
  CHECK_FALSE(missing.met);
  CHECK(missing.missing_stages == std::vector<long>{7});
}
