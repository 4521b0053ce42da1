// The UCMCT case (issue 5): the per-stage numbers against closed forms, and the `quick`
// preset end to end (short-term test, two creep stages, failure) with the creep-signature
// checker (physics.md 7.2). Expected values come from physics and from the output contract,
// never from a previous run of the code.
#include "stage_stats.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

TEST_SUITE("ucmct_stats") {
  TEST_CASE("stage_summary: linear creep has a constant rate and exact strains") {
    // ramp 0 -> 1e-3 over [0, 1] h, then 2e-5 / h for 23 h.
    std::vector<ucmct::sample_row> r;
    for (int k = 0; k <= 10; ++k) r.push_back({0.1 * k, 1e-4 * k});
    for (int k = 1; k <= 230; ++k) r.push_back({1.0 + 0.1 * k, 1e-3 + 2e-5 * 0.1 * k});
    const auto n = ucmct::stage_summary(r, 0.0, 1.0, 24.0);
    CHECK(n.instantaneous_strain == doctest::Approx(1e-3).epsilon(1e-12));
    CHECK(n.creep_strain == doctest::Approx(23.0 * 2e-5).epsilon(1e-12));
    CHECK(n.min_rate_per_h == doctest::Approx(2e-5).epsilon(1e-9));
  }

  TEST_CASE("stage_summary: logarithmic primary creep, rate a / (tau + t), minimum at the end") {
    // eps = a ln(1 + t / tau): decelerating creep; the minimum smoothed rate is at the end
    // and close to a / (tau + T) (the window averages over 5 % of the hold).
    const double a = 1e-4, tau = 0.5, T = 24.0;
    std::vector<ucmct::sample_row> r;
    for (int k = 0; k <= 4800; ++k) {
      const double t = T * k / 4800.0;
      r.push_back({t, a * std::log1p(t / tau)});
    }
    const auto n = ucmct::stage_summary(r, 0.0, 0.0, T);
    CHECK(n.instantaneous_strain == doctest::Approx(0.0));
    CHECK(n.creep_strain == doctest::Approx(a * std::log1p(T / tau)).epsilon(1e-9));
    CHECK(n.t_min_rate_h == doctest::Approx(T));
    CHECK(n.min_rate_per_h == doctest::Approx(a / (tau + T)).epsilon(0.03));
    // Rates decrease monotonically along the stage.
    const auto rate = ucmct::smoothed_rate(r, 0.0, T, 0.05 * T);
    for (std::size_t k = 1; k < rate.size(); ++k) CHECK(rate[k].strain <= rate[k - 1].strain);
  }

  TEST_CASE("interpolate: ends clamp, interior is linear, unsorted input not assumed") {
    const std::vector<ucmct::sample_row> r{{0.0, 0.0}, {1.0, 2.0}, {3.0, 4.0}};
    CHECK(ucmct::interpolate(r, -1.0) == 0.0);
    CHECK(ucmct::interpolate(r, 0.5) == doctest::Approx(1.0));
    CHECK(ucmct::interpolate(r, 2.0) == doctest::Approx(3.0));
    CHECK(ucmct::interpolate(r, 9.0) == 4.0);
    CHECK(std::isnan(ucmct::interpolate({}, 1.0)));
  }
}

namespace {

int run(const std::string& cmd) {
  MESSAGE(cmd);
  const int rc = std::system(cmd.c_str());
  return rc;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  REQUIRE(in.good());
  return nlohmann::json::parse(in);
}

bool non_empty(const fs::path& p) { return fs::exists(p) && fs::file_size(p) > 0; }

}  // namespace

TEST_SUITE("ucmct_quick") {
  TEST_CASE("quick preset: short-term test, two creep stages, failure in the last, signatures") {
    const fs::path out = fs::path(CASE_OUT_DIR) / "ucmct_quick";
    fs::remove_all(out);
    REQUIRE(run(std::string("\"") + UCMCT_EXE + "\" --config \"" + UCMCT_TOML +
                "\" --preset quick --quiet --out \"" + out.string() + "\"") == 0);

    // Output contract (docs/engine.md) and the case's own files.
    for (const char* f : {"history.csv", "summary.json", "config.toml", "creep_rate.csv",
                          "short_term/history.csv", "plots/axial_strain_vs_lab_time.png",
                          "plots/strain_rate_vs_lab_time.png", "plots/cracks_vs_lab_time.png",
                          "short_term/plots/stress_strain.png", "vtk/particles.pvd",
                          "vtk/contacts.pvd"})
      CHECK_MESSAGE(non_empty(out / f), f);
    std::size_t vtp = 0;
    for (const auto& e : fs::directory_iterator(out / "vtk"))
      vtp += e.path().extension() == ".vtp" ? 1 : 0;
    CHECK(vtp >= 2 * 3);  // particles + contacts at the start and at each stage end / failure

    const auto j = read_json(out / "summary.json");
    // The short-term test found a peak with a pre-peak elastic slope (physics: E > 0, the
    // peak strain consistent with sigma_peak / E within the nonlinearity of a bonded rock).
    const auto& st = j.at("short_term");
    const double peak = st.at("sigma_peak_Pa"), E = st.at("young_modulus_Pa");
    const double eps_p = st.at("strain_at_peak"), nu = st.at("poisson_ratio");
    CHECK(peak > 0.0);
    CHECK(E > 0.0);
    CHECK(eps_p >= peak / E);          // secant strain at peak is at least the elastic one
    CHECK(eps_p < 3.0 * peak / E);     // ... and a brittle rock is not far from it
    CHECK(nu > 0.0);
    CHECK(nu < 0.5);
    // Stages: stresses are the configured fractions of the measured peak; the earlier
    // stage does not fail, the last one does; creep strain grows with stress.
    const auto& stages = j.at("stages");
    REQUIRE(stages.size() == 2);
    const auto ratios = j.at("config").at("creep").at("ratios");
    for (std::size_t k = 0; k < stages.size(); ++k) {
      CHECK(stages[k].at("stress_Pa").get<double>() ==
            doctest::Approx(ratios[k].get<double>() * peak));
      CHECK(stages[k].at("instantaneous_strain").get<double>() > 0.0);
      CHECK(stages[k].at("creep_strain").get<double>() > 0.0);
    }
    CHECK_FALSE(stages[0].at("failed").get<bool>());
    CHECK(stages[1].at("failed").get<bool>());
    CHECK(j.at("failed").get<bool>());
    CHECK(stages[1].at("creep_strain").get<double>() > stages[0].at("creep_strain").get<double>());
    CHECK(stages[1].at("min_strain_rate_per_h").get<double>() >
          stages[0].at("min_strain_rate_per_h").get<double>());
    // The full stage ran in lab time before the last one (the time map, physics.md 1.6.8).
    const double stage_h = j.at("config").at("creep").at("stage_lab_h");
    CHECK(stages[0].at("duration_lab_h").get<double>() >= stage_h);
    CHECK(stages[1].at("duration_lab_h").get<double>() < stage_h);

    // Signatures with the checker (physics.md 7.2): no failure and no tertiary creep below
    // the last stage, creep failure in the last one (exit code 0 = all met).
    const fs::path verdict = out / "signatures.json";
    const int rc = run(std::string("\"") + CHECKER_EXE + "\" \"" + (out / "history.csv").string() +
                       "\" --time t_lab_h --strain axial_strain --stress stress_target_Pa"
                       " --cracks cracks_total --failure-column failed --quiet"
                       " --require no-failure:0 --require no-tertiary:0 --require failure:1 -o \"" +
                       verdict.string() + "\" > /dev/null");
    CHECK(rc == 0);
    REQUIRE(non_empty(verdict));
    const auto v = read_json(verdict);
    const auto& s0 = v.at("stages").at(0);
    const auto& s1 = v.at("stages").at(1);
    // The quantitative parts of 7.2 from the checker's numbers: primary creep
    // (rate(0.05 T) / rate(0.5 T) >= 3) below the last stage, and a tertiary rise of the
    // rate >= 10 x its minimum before failure in the last stage. The monotonicity parts
    // ("decreases monotonically", "d rate/dt > 0 throughout the last 10 %") are reported,
    // not required: on ~1,900 grains single bond breaks show in the rate (docs/ucmct.md).
    MESSAGE("primary stage 0: " << s0.at("primary").dump());
    MESSAGE("tertiary stage 1: " << s1.at("tertiary").dump());
    CHECK(s0.at("primary").at("ratio").get<double>() >= 3.0);
    CHECK(s1.at("tertiary").at("rise_ratio").get<double>() >= 10.0);
    CHECK(s1.at("failure").at("pass").get<bool>());
  }
}
