// The stage-wise ensemble mean (creep_signature/ensemble.hpp): realisations whose loads come
// on at different times are aligned there, so the mean is the mean of their closed-form
// creep curves; a stage that any run failed in, or that a run lacks, is left out with a note.
#include "creep_signature/analysis.hpp"
#include "creep_signature/ensemble.hpp"

#include <rptdem/core/parameter_error.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

using namespace rptdem::tools;

namespace {
constexpr double T = 24.0;     // stage [h]
constexpr double dt = 0.01;    // row spacing [h]
constexpr double E = 40e9;     // [Pa]
constexpr double tau = 0.5;    // log-creep time [h]

struct run_spec {
  double t_on;     // [h] the load reaches its stage stress (a row time)
  double a;        // log creep amplitude a ln(1 + (t - t_on) / tau) [-]
  double b;        // steady creep rate [1/h]
  double cracks;   // cracks per hour in the hold [1/h]
};

double creep(const run_spec& r, double s) { return r.a * std::log1p(s / tau) + r.b * s; }

// Stages 0 and 1 at 50 and 60 MPa: the stress ramps linearly from 0 to its value over
// [0, t_on] of each stage, the elastic strain follows it, creep runs from t_on.
// `fail_stage` >= 0 flags that stage's last row as failed.
history make_run(const run_spec& r, long fail_stage = -1) {
  history h;
  double eps0 = 0.0, t0 = 0.0;
  for (long k = 0; k < 2; ++k) {
    const double sigma = 50e6 + 10e6 * static_cast<double>(k);
    const auto rows = static_cast<int>(std::lround(T / dt));
    for (int i = 0; i <= rows; ++i) {
      const double t = dt * i;
      const double q = sigma * std::min(1.0, t / r.t_on);
      const double s = std::max(0.0, t - r.t_on);
      h.time.push_back(t0 + t);
      h.stage.push_back(k);
      h.stress.push_back(q);
      h.stress_target.push_back(sigma);
      h.strain.push_back(eps0 + q / E + creep(r, s));
      h.cracks.push_back(r.cracks * s);
      h.failure_flag.push_back(k == fail_stage && i == rows ? 1.0 : 0.0);
    }
    eps0 += creep(r, T - r.t_on);
    t0 += T + dt;
  }
  return h;
}

const run_spec run_a{0.5, 2e-5, 1e-7, 2.0}, run_b{2.0, 4e-5, 3e-7, 6.0};

// 0.75 %: run b's row at 0.995 t_on is within it, the row before (0.99 t_on) is not.
constexpr double tolerance = 0.0075;

ensemble_options aligned() {
  ensemble_options o;
  o.hold_tolerance = tolerance;
  return o;
}
}  // namespace

TEST_CASE("ensemble mean: aligned at each run's load on, the mean of the closed forms") {
  const auto m = ensemble_mean({make_run(run_a), make_run(run_b)}, aligned());
  REQUIRE(m.stages.size() == 2);
  CHECK(m.runs == 2);
  CHECK(m.notes.empty());
  const auto& s = m.stages[0];
  // Aligned at the first row within 0.75 % of 50 MPa: t_on for run a, 0.995 t_on for b.
  REQUIRE(s.start_times.size() == 2);
  CHECK(s.start_times[0] == doctest::Approx(0.5).epsilon(1e-12));
  CHECK(s.start_times[1] == doctest::Approx(1.99).epsilon(1e-12));
  CHECK(s.duration == doctest::Approx(T - 1.99).epsilon(1e-12));
  CHECK(s.tau.front() == 0.0);
  CHECK(s.tau.back() == doctest::Approx(s.duration).epsilon(1e-15));
  CHECK(std::is_sorted(s.tau.begin(), s.tau.end()));
  // Run b is 0.01 h (0.5 %) short of its load at its aligned start: creep from there on is
  // its closed form shifted by that row, the elastic rest of the ramp included.
  double worst = 0.0;
  for (std::size_t j = 0; j < s.tau.size(); ++j) {
    const double x = s.tau[j];
    const double ea = 50e6 / E + creep(run_a, x);
    const double tb = 1.99 + x;
    const double eb = 50e6 * std::min(1.0, tb / 2.0) / E + creep(run_b, std::max(0.0, tb - 2.0));
    worst = std::max(worst, std::abs(s.strain[j] - 0.5 * (ea + eb)));
    CHECK(s.cracks[j] == doctest::Approx(0.5 * (2.0 * x + 6.0 * std::max(0.0, tb - 2.0)))
                             .epsilon(1e-9));
  }
  // Linear interpolation of rows dt apart: error <= max|y''| dt^2 / 8, y'' <= a / tau^2
  // (run b: 4e-5 / 0.25 = 1.6e-4), so <= 2e-9; the ramp's kink at t_on is a row.
  CHECK(worst < 2e-9);
  CHECK(s.stress_target.front() == doctest::Approx(50e6));
}

TEST_CASE("ensemble mean: the checker reads the written mean; its creep strain is the mean's") {
  const auto m = ensemble_mean({make_run(run_a), make_run(run_b)}, aligned());
  column_names names{"t_h", "eps", "stage", "failed", "n", "sigma", "sigma_target", "", ""};
  std::ostringstream os;
  write_ensemble_csv(os, m, names, {"a.csv", "b.csv"});
  std::istringstream is(os.str());
  const history h = make_history(read_csv(is, "mean"), names);
  analysis_options opt;
  opt.hold_tolerance = tolerance;
  const auto a = analyse(h, opt);
  REQUIRE(a.stages.size() == 2);
  // Stage 1 of the mean, from its first row (both runs within tolerance there) to its end:
  // run a's creep over D; run b's from 0.01 h before its load is full, with the elastic
  // strain of the last 0.5 % of its ramp.
  const double D = m.stages[1].duration;
  const double ca = creep(run_a, D) - creep(run_a, 0.0);
  const double cb = creep(run_b, D - 0.01) + 60e6 * 0.005 / E;
  CHECK(a.stages[1].hold_from_stress);
  CHECK(a.stages[1].t_hold == doctest::Approx(m.stages[0].duration).epsilon(1e-12));
  CHECK(a.stages[1].creep_strain == doctest::Approx(0.5 * (ca + cb)).epsilon(1e-6));
  CHECK(a.stages[1].failure.failed == false);
}

TEST_CASE("ensemble mean: failed or missing stages are left out, with a note naming why") {
  const auto m = ensemble_mean({make_run(run_a), make_run(run_b, 1)}, aligned());
  REQUIRE(m.stages.size() == 1);
  CHECK(m.stages[0].id == 0);
  REQUIRE(m.notes.size() == 1);
  CHECK(m.notes[0].find("stage 1 left out: history 2 failed") != std::string::npos);

  history short_run = make_run(run_a);
  const auto keep = static_cast<std::ptrdiff_t>(
      std::count(short_run.stage.begin(), short_run.stage.end(), 0L));
  for (auto* v : {&short_run.time, &short_run.strain, &short_run.stress,
                  &short_run.stress_target, &short_run.cracks, &short_run.failure_flag})
    v->erase(v->begin() + keep, v->end());
  short_run.stage.erase(short_run.stage.begin() + keep, short_run.stage.end());
  const auto m2 = ensemble_mean({short_run, make_run(run_b)}, aligned());
  REQUIRE(m2.stages.size() == 1);
  REQUIRE(m2.notes.size() == 1);
  CHECK(m2.notes[0] == "stage 1 left out: only 1 of 2 histories have it");
}

TEST_CASE("ensemble mean: without alignment each run starts at its stage's first row") {
  const auto m = ensemble_mean({make_run(run_a), make_run(run_b)}, ensemble_options{});
  REQUIRE(m.stages.size() == 2);
  CHECK(m.stages[0].start_times[0] == 0.0);
  CHECK(m.stages[0].start_times[1] == 0.0);
  CHECK(m.stages[0].duration == doctest::Approx(T));
}

TEST_CASE("ensemble mean: bad input is refused, naming what is wrong") {
  CHECK_THROWS_AS(ensemble_mean({make_run(run_a)}, aligned()), input_error);
  history no_cracks = make_run(run_b);
  no_cracks.cracks.clear();
  CHECK_THROWS_WITH_AS(ensemble_mean({make_run(run_a), no_cracks}, aligned()),
                       doctest::Contains("history 2 does not have the same optional columns"),
                       input_error);
  history no_target_a = make_run(run_a), no_target_b = make_run(run_b);
  no_target_a.stress_target.clear();
  no_target_b.stress_target.clear();
  CHECK_THROWS_WITH_AS(ensemble_mean({no_target_a, no_target_b}, aligned()),
                       doctest::Contains("needs the stress and stress-target columns"),
                       input_error);
  ensemble_options bad;
  bad.hold_tolerance = -0.1;
  CHECK_THROWS_WITH_AS(ensemble_mean({make_run(run_a), make_run(run_b)}, bad),
                       doctest::Contains("'hold_tolerance' = -0.1"), rptdem::parameter_error);
  bad = ensemble_options{};
  bad.uniform_points = 1;
  CHECK_THROWS_WITH_AS(ensemble_mean({make_run(run_a), make_run(run_b)}, bad),
                       doctest::Contains("'uniform_points' = 1"), rptdem::parameter_error);
  bad.uniform_points = 100000000000;  // a grid no machine holds: refused, not std::bad_alloc
  CHECK_THROWS_WITH_AS(ensemble_mean({make_run(run_a), make_run(run_b)}, bad),
                       doctest::Contains("'uniform_points' = 1e+11"),
                       rptdem::parameter_error);
  bad = ensemble_options{};
  bad.geometric_points = static_cast<std::size_t>(-1);
  CHECK_THROWS_AS(ensemble_mean({make_run(run_a), make_run(run_b)}, bad), rptdem::parameter_error);
}

TEST_CASE("ensemble mean: with static_ratio each run is aligned where it settles") {
  // Unbalanced ratio 1e-3 until the run settles, 0.3 h (run a) and 0.1 h (run b) after its
  // load is on, 1e-6 after; rows are 0.01 h apart, so both are row times.
  auto with_settling = [](const run_spec& r, double settle) {
    history h = make_run(r);
    for (std::size_t i = 0; i < h.time.size(); ++i) {
      const double t = h.time[i] - static_cast<double>(h.stage[i]) * (T + dt);
      h.unbalanced.push_back(t < r.t_on + settle - 1e-9 ? 1e-3 : 1e-6);
    }
    return h;
  };
  ensemble_options opt = aligned();
  opt.static_ratio = 1e-5;
  const auto m = ensemble_mean({with_settling(run_a, 0.3), with_settling(run_b, 0.1)}, opt);
  REQUIRE(m.stages.size() == 2);
  CHECK(m.notes.empty());
  CHECK(m.stages[1].start_times[0] == doctest::Approx(T + dt + 0.8).epsilon(1e-12));
  CHECK(m.stages[1].start_times[1] == doctest::Approx(T + dt + 2.1).epsilon(1e-12));
  const double D = m.stages[1].duration;
  CHECK(D == doctest::Approx(T - 2.1).epsilon(1e-12));

  // The checker on the written mean, with the same ratio, starts the hold at its first row
  // (every run settled there) and finds the mean of the runs' creep from where they settled.
  column_names names{"t_h", "eps", "stage", "failed", "n", "sigma", "sigma_target", "ru", ""};
  std::ostringstream os;
  write_ensemble_csv(os, m, names, {"a.csv", "b.csv"});
  std::istringstream is(os.str());
  const history h = make_history(read_csv(is, "mean"), names);
  REQUIRE(h.unbalanced.size() == h.time.size());
  analysis_options a_opt;
  a_opt.hold_tolerance = tolerance;
  a_opt.static_ratio = 1e-5;
  const auto a = analyse(h, a_opt);
  REQUIRE(a.stages.size() == 2);
  CHECK(a.stages[1].hold_settled);
  CHECK(a.stages[1].t_hold == doctest::Approx(m.stages[0].duration).epsilon(1e-12));
  const double ca = creep(run_a, D + 0.3) - creep(run_a, 0.3);
  const double cb = creep(run_b, D + 0.1) - creep(run_b, 0.1);
  CHECK(a.stages[1].creep_strain == doctest::Approx(0.5 * (ca + cb)).epsilon(1e-6));

  // Asked for, but a run has no unbalanced column: refused, naming it.
  CHECK_THROWS_WITH_AS(ensemble_mean({make_run(run_a), make_run(run_b)}, opt),
                       doctest::Contains("needs the unbalanced-ratio column"), input_error);
}
