// The UCMCT case (theory §6(a)): the per-stage numbers against closed forms, the `quick`
// preset end to end (short-term test, two creep stages, failure) with the creep-signature
// checker (theory §7.2), and checkpoint/restart of the creep phase against an
// uninterrupted run. Expected values come from physics and from the output contract,
// never from a previous run of the code.
#include "stage_stats.hpp"

#include "creep_signature/history.hpp"

#include "engine/rate_watch.hpp"
#include "engine/servo_watch.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

/// A minimal in-memory archive with the put/get of io/checkpoint.hpp (no file, no checksum).
struct mem_archive {
  std::vector<unsigned char> bytes;
  std::size_t pos = 0;
  template <class T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  template <class T>
  void put(const std::vector<T>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    for (const auto& e : v) put(e);
  }
  template <class T>
  void get(T& v) {
    std::memcpy(&v, bytes.data() + pos, sizeof(T));
    pos += sizeof(T);
  }
  template <class T>
  void get(std::vector<T>& v) {
    std::uint64_t n = 0;
    get(n);
    v.resize(n);
    for (auto& e : v) get(e);
  }
};

bool same_bits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

/// The first lab time [h] at which a rate watch (window w, factor 100, strain floor) trips on
/// strain(t) sampled every 1e-3 h over 24 h; -1 if it never does.
template <class F>
double first_trip(double w, double floor, F strain) {
  rptdem::engine::rate_watch rw(w, 100.0, floor);
  for (int k = 0; k <= 24000; ++k)
    if (rw.add(1e-3 * k, strain(1e-3 * k))) return 1e-3 * k;
  return -1.0;
}

}  // namespace

TEST_SUITE("ucmct_stats") {
  TEST_CASE("rate_watch: a watch loaded from a checkpoint trips exactly where the original does") {
    // Primary creep, then an accelerating (tertiary) strain: the rate criterion trips late.
    auto strain = [](double t) {
      return 1e-4 * std::log1p(t / 0.05) + (t > 1.0 ? 1e-5 * std::expm1(6.0 * (t - 1.0)) : 0.0);
    };
    rptdem::engine::rate_watch a(0.1, 10.0), fresh(0.1, 10.0);
    const int saved_at = 110, n = 300;
    int trip_a = -1;
    for (int k = 0; k <= saved_at; ++k) a.add(0.01 * k, strain(0.01 * k));
    mem_archive ar;
    a.save(ar);
    rptdem::engine::rate_watch b(1.0, 0.0);  // window and factor come from the archive too
    b.load(ar);
    CHECK(ar.pos == ar.bytes.size());
    int trip_b = -1, trip_fresh = -1;
    for (int k = saved_at + 1; k <= n; ++k) {
      const double t = 0.01 * k, e = strain(t);
      const bool ta = a.add(t, e), tb = b.add(t, e), tf = fresh.add(t, e);
      CHECK(ta == tb);
      CHECK(same_bits(a.rate(), b.rate()));
      CHECK(same_bits(a.min_rate(), b.min_rate()));
      if (ta && trip_a < 0) trip_a = k;
      if (tb && trip_b < 0) trip_b = k;
      if (tf && trip_fresh < 0) trip_fresh = k;
    }
    MESSAGE("trips at sample " << trip_a << " (loaded " << trip_b << ", restarted empty " << trip_fresh << ")");
    CHECK(trip_a > saved_at);
    CHECK(trip_b == trip_a);
    CHECK(trip_fresh != trip_a);  // the state matters: an empty watch would trip elsewhere
  }


  TEST_CASE("rate_watch: a tertiary acceleration trips it, a burst of bond breaks does not") {
    // Log-time primary creep a ln(1 + t / tau), rate a / (tau + t) [1/h], over 24 h.
    const double a = 1e-4, tau = 0.05, w = 0.48;  // window: 2 % of 24 h
    auto primary = [&](double t) { return a * std::log1p(t / tau); };
    // Primary alone never trips.
    CHECK(first_trip(w, 0.0, primary) < 0.0);
    // A burst: a strain step of 1e-3 at 12 h (the secant jumps far above 100 x the minimum
    // rate a / 24 ~ 4e-6 per hour for one window, then falls): no trip.
    auto burst = [&](double t) { return primary(t) + (t > 12.0 ? 1e-3 : 0.0); };
    CHECK(first_trip(w, 0.0, burst) < 0.0);
    // A tertiary from 12 h: b (exp(c (t - 12)) - 1), rate b c exp(c (t - 12)). The secant over
    // [t - w, t] exceeds 100 x the minimum once b (exp(c (t - 12)) - exp(c (t - 12 - w))) / w
    // does; the watch trips one window later (the criterion must hold for a full window).
    const double b = 1e-6, c = 2.0;
    auto tertiary = [&](double t) { return primary(t) + (t > 12.0 ? b * std::expm1(c * (t - 12.0)) : 0.0); };
    const double t_trip = first_trip(w, 0.0, tertiary);
    REQUIRE(t_trip > 12.0);
    // Where the secant first crosses 100 x the minimum (the minimum is about the primary rate
    // just before the tertiary takes over, found by the watch itself: bracket it).
    rptdem::engine::rate_watch probe(w, 0.0);
    double t_cross = -1.0, min_seen = 1e9;
    for (int k = 0; k <= 24000 && t_cross < 0.0; ++k) {
      const double t = 1e-3 * k;
      probe.add(t, tertiary(t));
      if (probe.rate() > 0.0) min_seen = std::min(min_seen, probe.rate());
      if (probe.rate() > 100.0 * min_seen) t_cross = t;
    }
    REQUIRE(t_cross > 12.0);
    CHECK(t_trip == doctest::Approx(t_cross + w).epsilon(2e-3 / t_cross));
  }

  TEST_CASE("rate_watch: noise on a steady creep is not a tertiary once a strain floor is set") {
    // Secondary creep at 1e-8 per hour with a slow +-2e-8 wobble (period 3 h; the level of
    // the platen servo's noise): the windowed rate 1e-8 + 4.2e-8 cos(...) passes through
    // zero, so its smallest positive value is almost zero and for hours it is far above 100 x
    // that, rising. Without a floor the watch trips; with a floor of 1e-5 (far above the
    // wobble's 2.5e-8 per window, far below a tertiary's increase) it does not, and a
    // tertiary on top of the wobble still trips it.
    const double w = 0.48;
    const double two_pi = 2.0 * std::acos(-1.0);
    auto noisy = [two_pi](double t) { return 1e-8 * t + 2e-8 * std::sin(two_pi * t / 3.0); };
    CHECK(first_trip(w, 0.0, noisy) > 0.0);
    CHECK(first_trip(w, 1e-5, noisy) < 0.0);
    auto tertiary = [&](double t) {
      return noisy(t) + (t > 12.0 ? 1e-6 * std::expm1(2.0 * (t - 12.0)) : 0.0);
    };
    const double t_trip = first_trip(w, 1e-5, tertiary);
    CHECK(t_trip > 12.0);
    CHECK(t_trip < 24.0);
  }

  TEST_CASE("servo_watch: lab time below the load counts, steps do not; before the load, nothing") {
    // ratio 0.9 of a 10 MPa target, limit 100 s of lab time. Times are binary fractions, so
    // the sums below are exact.
    rptdem::engine::servo_watch w(0.9, 100.0);
    // The ramp: below 0.9 x target before the load was ever reached does not count.
    for (int k = 0; k < 8; ++k) CHECK_FALSE(w.add(0.5 * k, 1e6 * k, 1e7));
    CHECK_FALSE(w.held());
    CHECK(w.time_below() == 0.0);
    CHECK_FALSE(w.add(4.0, 9.5e6, 1e7));  // reached
    CHECK(w.held());
    // A crack cascade at the kappa floor: 100,000 checks of 1/1024 s below the load. A step
    // count would call this lost load; in lab time it is 97.66 s, under the 100 s limit.
    double t = 4.0;
    for (int k = 0; k < 100000; ++k) {
      t += 1.0 / 1024.0;
      CHECK_FALSE(w.add(t, 8.9e6, 1e7));
    }
    CHECK(w.time_below() == 100000.0 / 1024.0);
    // Back above: an interval ending above does not count, however long.
    t += 5000.0;
    CHECK_FALSE(w.add(t, 9.2e6, 1e7));
    CHECK(w.time_below() == 100000.0 / 1024.0);
    // One long interval below at a large kappa: over the limit, failed.
    t += 4.0;
    CHECK(w.add(t, 8.0e6, 1e7));
    CHECK(w.time_below() == 100000.0 / 1024.0 + 4.0);
  }

  TEST_CASE("servo_watch: a watch loaded from a checkpoint goes on where the original is") {
    rptdem::engine::servo_watch a(0.9, 10.0);
    a.add(0.0, 1e7, 1e7);
    a.add(1.0, 8e6, 1e7);  // 1 s below
    mem_archive ar;
    a.save(ar);
    rptdem::engine::servo_watch b(0.5, 1e9);  // ratio and limit come from the archive too
    b.load(ar);
    CHECK(ar.pos == ar.bytes.size());
    CHECK(b.held());
    CHECK(b.time_below() == 1.0);
    for (double t : {3.0, 7.0, 12.0}) CHECK(a.add(t, 8e6, 1e7) == b.add(t, 8e6, 1e7));
    CHECK(b.time_below() == 12.0);  // 1 + 2 + 4 + 5 s: tripped at the last check (> 10 s)
    CHECK(b.add(13.0, 8e6, 1e7));
  }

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

  TEST_CASE("load_reached: a servo that lags its load step; creep strain from the load on") {
    // Load step ends at 0.5 h, the stress reaches 50 MPa only at 1 h (linear from 0); elastic
    // strain sigma / E, then 1e-5 / h of creep from 1 h to 24 h. Rows every 0.01 h.
    const double sig = 50e6, E = 40e9, tol = 0.005;
    std::vector<ucmct::sample_row> r;
    for (int k = 0; k <= 2400; ++k) {
      const double t = 0.01 * k, q = sig * std::min(1.0, t);
      r.push_back({t, q / E + (t > 1.0 ? 1e-5 * (t - 1.0) : 0.0), q});
    }
    const double t_hold = ucmct::load_reached(r, 0.0, 0.5, sig, tol);
    CHECK(t_hold == doctest::Approx(1.0).epsilon(1e-12));  // the 0.99 h row is 1 % short
    const auto n = ucmct::stage_summary(r, 0.0, t_hold, 24.0);
    CHECK(n.instantaneous_strain == doctest::Approx(sig / E).epsilon(1e-9));
    // Creep strain from the load on: 23 h of 1e-5 / h; from the load step's end it would
    // take in half the elastic strain.
    CHECK(n.creep_strain == doctest::Approx(23.0 * 1e-5).epsilon(1e-9));
    const auto by_step = ucmct::stage_summary(r, 0.0, 0.5, 24.0);
    CHECK(by_step.creep_strain == doctest::Approx(23.0 * 1e-5 + 0.5 * sig / E).epsilon(1e-9));
    // A load reached before the load step ends counts from then; never reached (or no
    // stress recorded): the load step's end.
    CHECK(ucmct::load_reached(r, 0.0, 2.0, sig, tol) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(ucmct::load_reached(r, 0.0, 0.5, 2.0 * sig, tol) == 0.5);
    std::vector<ucmct::sample_row> bare{{0.0, 0.0}, {1.0, 1e-3}, {2.0, 1.1e-3}};
    CHECK(ucmct::load_reached(bare, 0.0, 1.0, sig, tol) == 1.0);
    // Rows of the previous stage (t < t_start) are not this stage's load.
    CHECK(ucmct::load_reached(r, 1.5, 1.5, sig, tol) == doctest::Approx(1.5).epsilon(1e-9));
  }

  TEST_CASE("settled: the load step's cascade is instantaneous strain, creep from settling") {
    // Load on at 1 h; a bond-break cascade adds 7e-5 between 1 and 1.2 h while R_u is 1e-3,
    // then R_u is 1e-6 and the specimen creeps 1e-5 / h to 24 h. Rows every 0.01 h.
    const double sig = 50e6, E = 40e9, tol = 0.005, cascade = 7e-5;
    std::vector<ucmct::sample_row> r;
    for (int k = 0; k <= 2400; ++k) {
      const double t = 0.01 * k, q = sig * std::min(1.0, t);
      const double c = cascade * std::clamp((t - 1.0) / 0.2, 0.0, 1.0);
      r.push_back({t, q / E + c + (t > 1.2 ? 1e-5 * (t - 1.2) : 0.0), q,
                   t > 1.0 - 1e-9 && t < 1.2 - 1e-9 ? 1e-3 : 1e-6});
    }
    const double t_load = ucmct::load_reached(r, 0.0, 0.5, sig, tol);
    REQUIRE(t_load == doctest::Approx(1.0).epsilon(1e-12));
    // R_u is low during the ramp too: the search starts at the load on.
    const double t_hold = ucmct::settled(r, t_load, 24.0, 1e-5);
    CHECK(t_hold == doctest::Approx(1.2).epsilon(1e-12));
    const auto n = ucmct::stage_summary(r, 0.0, t_hold, 24.0);
    CHECK(n.instantaneous_strain == doctest::Approx(sig / E + cascade).epsilon(1e-9));
    CHECK(n.creep_strain == doctest::Approx(22.8 * 1e-5).epsilon(1e-9));
    // From the load on the cascade would count as creep.
    CHECK(ucmct::stage_summary(r, 0.0, t_load, 24.0).creep_strain ==
          doctest::Approx(22.8 * 1e-5 + cascade).epsilon(1e-9));
    // Off (0), never settled, or settled only after the stage: NaN (the caller keeps t_load).
    CHECK(std::isnan(ucmct::settled(r, t_load, 24.0, 0.0)));
    CHECK(std::isnan(ucmct::settled(r, t_load, 24.0, 1e-7)));
    CHECK(std::isnan(ucmct::settled(r, t_load, 1.1, 1e-5)));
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

/// Column `name` of a CSV the run wrote.
std::vector<double> csv_column(const fs::path& p, const std::string& name) {
  const auto t = rptdem::tools::read_csv_file(p.string());
  return t.columns[t.index_of(name, "test")];
}

/// The figures' data (ucmct_figures.hpp) against the summary and the checker: each hold's
/// creep curve ends at its creep strain, the rate legend's exponent is the checker's with the
/// arguments of scripts/verdict_args.sh, the specimen has a row per grain and its crack
/// events add up to the broken bonds.
void check_figure_data(const fs::path& out, const nlohmann::json& j) {
  const auto& stages = j.at("stages");
  const auto stage = csv_column(out / "plots/creep_strain_holds.csv", "stage");
  const auto t = csv_column(out / "plots/creep_strain_holds.csv", "t_since_hold_h");
  const auto e = csv_column(out / "plots/creep_strain_holds.csv", "creep_strain");
  for (std::size_t k = 0; k < stages.size(); ++k) {
    INFO("stage " << k);
    const auto last = std::find(stage.rbegin(), stage.rend(), static_cast<double>(k));
    REQUIRE(last != stage.rend());
    const auto at = static_cast<std::size_t>(stage.rend() - last) - 1;
    CHECK(t[at] == doctest::Approx(stages[k].at("quasi_static_lab_h").get<double>()).epsilon(1e-12));
    CHECK(e[at] == doctest::Approx(stages[k].at("creep_strain").get<double>()).epsilon(1e-12));
  }

  const fs::path verdict = out / "signatures_kappa.json";
  char floor[32];
  std::snprintf(floor, sizeof floor, "%.17g", j.at("config").at("kappa").at("hold_min").get<double>());
  REQUIRE(run(std::string("\"") + CHECKER_EXE + "\" \"" + (out / "history.csv").string() +
              "\" --time t_lab_h --strain axial_strain --stress axial_stress_Pa"
              " --stress-target stress_target_Pa --hold-tolerance 0.005"
              " --unbalanced unbalanced_ratio --static-ratio 1e-5 --kappa kappa --kappa-floor " +
              floor + " --cracks cracks_total --failure-column failed" +
              " --stress-per-mpa 1e6 --quiet -o \"" + verdict.string() + "\" > /dev/null") == 0);
  const auto v = read_json(verdict);
  const auto fit_stage = csv_column(out / "plots/creep_rate_fits.csv", "stage");
  const auto p = csv_column(out / "plots/creep_rate_fits.csv", "exponent");
  REQUIRE(fit_stage.size() == stages.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    INFO("stage " << k);
    CHECK(fit_stage[k] == static_cast<double>(k));
    const auto& q = v.at("stages").at(k).at("primary").at("exponent");
    if (q.is_null()) CHECK(std::isnan(p[k]));
    else CHECK(p[k] == q.get<double>());  // the same double
    MESSAGE("stage " << k << ": p = " << p[k]);
  }

  CHECK(csv_column(out / "plots/specimen_final_grains.csv", "id").size() ==
        j.at("grains").get<std::size_t>());
  double bonds = 0.0;
  for (double n : csv_column(out / "plots/specimen_final_cracks.csv", "count")) bonds += n;
  CHECK(bonds == j.at("cracks_tension").get<double>() + j.at("cracks_shear").get<double>());
}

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
                          "vtk/contacts.pvd", "plots/creep_strain_holds.png",
                          "plots/creep_strain_holds_log.png", "plots/creep_rate_holds.png",
                          "plots/specimen_final.png"})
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
    // Quasi-static peak: reached at the slow platen speed (the switch comes at 1 % of the
    // bonds broken, well before the peak), moduli fitted on the fast, elastic rows.
    const auto& cs = j.at("config").at("short");
    CHECK(st.at("platen_velocity_at_peak_m_s").get<double>() == cs.at("v_slow").get<double>());
    CHECK(st.at("platen_velocity_of_modulus_fit_m_s").get<double>() ==
          cs.at("platen_velocity").get<double>());
    CHECK(cs.at("v_slow").get<double>() < cs.at("platen_velocity").get<double>());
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
    // The failure stage strains more in time than the hold below it: its creep and, when it
    // fails in a collapse, the collapse strain kept apart from it.
    CHECK(stages[1].at("creep_strain").get<double>() +
              stages[1].at("collapse_strain").get<double>() >
          stages[0].at("creep_strain").get<double>());
    CHECK(stages[1].at("min_strain_rate_per_h").get<double>() >
          stages[0].at("min_strain_rate_per_h").get<double>());
    // The full stage ran in lab time before the last one (the time map, theory §1.6.8).
    const double stage_h = j.at("config").at("creep").at("stage_lab_h");
    CHECK(stages[0].at("duration_lab_h").get<double>() >= stage_h);
    CHECK(stages[1].at("duration_lab_h").get<double>() < stage_h);

    // Signatures with the checker (theory §7.2): no failure and no tertiary creep below
    // the last stage; in the last one tertiary creep (a rise >= 10 x the minimum rate,
    // accelerating through the last 10 % of the time to failure), a crack burst (dN/dt >= 10 x
    // its secondary value) and creep failure (exit code 0 = all met).
    const fs::path verdict = out / "signatures.json";
    const int rc = run(std::string("\"") + CHECKER_EXE + "\" \"" + (out / "history.csv").string() +
                       "\" --time t_lab_h --strain axial_strain --stress axial_stress_Pa"
                       " --stress-target stress_target_Pa --hold-tolerance 0.005"
                       " --unbalanced unbalanced_ratio --static-ratio 1e-5"
                       " --cracks cracks_total --failure-column failed --quiet"
                       " --require no-failure:0 --require no-tertiary:0 --require failure:1"
                       " --require crack-burst:1 -o \"" +
                       verdict.string() + "\" > /dev/null");
    CHECK(rc == 0);
    REQUIRE(non_empty(verdict));
    const auto v = read_json(verdict);
    const auto& s0 = v.at("stages").at(0);
    const auto& s1 = v.at("stages").at(1);
    // Primary creep below the last stage: rate(0.05 T) / rate(0.5 T) >= 3 (theory §7.2;
    // measured 15.5 with the lag cap of the holds, 1.75 without it, when kappa outran the
    // assembly's relaxation; docs/ucmct.md). "Decreases monotonically" is reported, not
    // required: on ~1,900 grains bursts of bond breaks show in the rate.
    MESSAGE("primary stage 0: " << s0.at("primary").dump());
    MESSAGE("tertiary stage 1: " << s1.at("tertiary").dump());
    CHECK(s0.at("primary").at("ratio").get<double>() >= 3.0);
    // Two implementations of one definition (creep from the first row within 0.5 % of the
    // stage stress with R_u <= 1e-5, unsmoothed): the program's summary and the checker agree.
    // The 0.7 stage settles under its load (the 0.9 stage may go from its load to failure).
    CHECK(stages[0].at("hold_settled").get<bool>());
    for (std::size_t k = 0; k < 2; ++k) {
      const auto& c = v.at("stages").at(k);
      const double t0 = stages[k].at("t_lab_start_h").get<double>();
      CHECK(c.at("hold_from_stress").get<bool>());
      CHECK(c.at("hold_settled").get<bool>() == stages[k].at("hold_settled").get<bool>());
      // Both split the strain after the hold start into creep and what ends a failed stage:
      // the checker at its last quasi-static row (theory §7.2.0), the summary at the
      // controller's collapse onset. Their sums are the same strain.
      const auto& collapse = c.at("quasi_static").at("collapse");
      const double after = collapse.at("present").get<bool>() ? collapse.at("strain").get<double>() : 0.0;
      CHECK(c.at("creep_strain").get<double>() + after ==
            doctest::Approx(stages[k].at("creep_strain").get<double>() +
                            stages[k].at("collapse_strain").get<double>())
                .epsilon(1e-9));
      CHECK(c.at("t_load").get<double>() ==
            doctest::Approx(t0 + stages[k].at("load_reached_lab_h").get<double>()).epsilon(1e-9));
      CHECK(c.at("t_hold").get<double>() ==
            doctest::Approx(t0 + stages[k].at("hold_start_lab_h").get<double>()).epsilon(1e-9));
    }
    // Tertiary creep within the quasi-static part (theory §7.2.1) is reported, not required:
    // on the quick sample the 0.9 stage fails in a crack avalanche, a collapse.
    MESSAGE("tertiary stage 1, quasi-static part: " << s1.at("tertiary").dump());
    CHECK(s1.at("failure").at("pass").get<bool>());
    check_figure_data(out, j);
  }
}

namespace {

/// Exit code of a std::system() call (-1 if the command did not exit normally).
int exit_code(int rc) { return rc != -1 && WIFEXITED(rc) ? WEXITSTATUS(rc) : -1; }

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// summary.json without its wall times (the only numbers a restart may change).
nlohmann::json without_wall_times(nlohmann::json j) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();) {
      if (ends_with(it.key(), "wall_time_s")) it = j.erase(it);
      else {
        *it = without_wall_times(*it);
        ++it;
      }
    }
  }
  return j;
}

}  // namespace

TEST_SUITE("ucmct_restart") {
  TEST_CASE("creep stopped at checkpoints and restarted gives the outputs of an uninterrupted run") {
    // A reduced quick run: no short-term test (sigma_peak given: the restart is about the
    // creep phase, and the quasi-static short-term test is the slowest part of the run), one
    // 0.7 stage of 2 h lab time (its hold runs to the end), a checkpoint every 2,000 steps and
    // at each stage end; the creep starts at step 53,000 (the genesis steps), its load step
    // ends near 81,000.
    const fs::path root = fs::path(CASE_OUT_DIR) / "ucmct_restart";
    fs::remove_all(root);
    const fs::path full = root / "full", part = root / "part";
    const std::string base = std::string("\"") + UCMCT_EXE + "\" --config \"" + UCMCT_TOML +
                             "\" --preset quick --quiet --set short.run=false --set creep.peak_override=1e8"
                             " --set creep.ratios=[0.7]"
                             " --set creep.stage_lab_h=2 --set checkpoint.every=2000";
    REQUIRE(run(base + " --out \"" + full.string() + "\"") == 0);
    const auto full_rows = lines_of(full / "history.csv");
    REQUIRE(full_rows.size() > 10);

    const fs::path ckpt = part / "restart.ckpt";
    // Stops, counted per process: in the load step (7th checkpoint, step 66,000), at the load
    // step's end (the 8th after that: the restarted run starts the hold), mid-hold (82,000:
    // the rate watch, the servo criterion and the adaptive kappa go on from the checkpoint).
    const std::vector<int> stops{7, 8, 1};
    std::vector<std::string> hist;
    for (std::size_t k = 0; k <= stops.size(); ++k) {
      std::string cmd = base + " --out \"" + part.string() + "\"";
      if (k > 0) cmd += " --restart \"" + ckpt.string() + "\"";
      if (k < stops.size()) cmd += " --set checkpoint.stop_after=" + std::to_string(stops[k]);
      const int rc = exit_code(run(cmd));
      if (k == stops.size()) {
        REQUIRE(rc == 0);
        break;
      }
      REQUIRE(rc == 3);  // checkpoint.stop_after reached
      REQUIRE(non_empty(ckpt));
      // What was written up to the checkpoint is what the uninterrupted run wrote.
      hist = lines_of(part / "history.csv");
      REQUIRE(hist.size() + 1 < full_rows.size());
      CHECK(std::equal(hist.begin(), hist.end(), full_rows.begin()));
      MESSAGE("stopped at history row " << hist.size() - 1 << ": " << hist.back().substr(0, 40));
      // A killed run also leaves rows written after its last checkpoint, the last one torn:
      // the restart must drop them (history.csv is truncated to the checkpoint's row count).
      std::ofstream(part / "history.csv", std::ios::app)
          << full_rows[hist.size()] << "\n" << full_rows[hist.size() + 1].substr(0, 25);
    }
    // The last stop was inside the hold: kappa (the last column) adapts there above the
    // ramp's 100.
    {
      REQUIRE(ends_with(full_rows[0], ",kappa"));
      std::size_t first_hold = 0;
      for (std::size_t r = 1; r < full_rows.size() && !first_hold; ++r)
        if (std::stod(full_rows[r].substr(full_rows[r].rfind(',') + 1)) > 100.0) first_hold = r;
      REQUIRE(first_hold > 0);
      CHECK(hist.size() - 1 > first_hold);
    }

    // Byte-identical results (no short-term test here: sigma_peak is given).
    for (const char* f : {"history.csv", "stages.csv", "creep_rate.csv", "vtk/particles.pvd",
                          "vtk/contacts.pvd", "plots/creep_strain_holds.csv",
                          "plots/creep_rate_holds.csv", "plots/creep_rate_fits.csv",
                          "plots/specimen_final_grains.csv", "plots/specimen_final_cracks.csv"}) {
      INFO(f);
      REQUIRE(non_empty(full / f));
      CHECK(read_bytes(full / f) == read_bytes(part / f));
    }
    std::size_t vtp = 0;
    for (const auto& e : fs::directory_iterator(full / "vtk")) {
      if (e.path().extension() != ".vtp") continue;
      ++vtp;
      INFO(e.path().filename().string());
      CHECK(read_bytes(e.path()) == read_bytes(part / "vtk" / e.path().filename()));
    }
    CHECK(vtp >= 4);
    const auto js_full = read_json(full / "summary.json"), js_part = read_json(part / "summary.json");
    // Every number of the summary (stage table, failure verdict, time map) but the wall times.
    CHECK(js_full.at("stages").size() == 1);
    CHECK(without_wall_times(js_full) == without_wall_times(js_part));

    // A restart with another configuration is refused, naming the checkpoint and the key,
    // before it touches any output.
    const auto before = read_bytes(part / "history.csv"), toml = read_bytes(part / "config.toml");
    const fs::path err = root / "refused.txt";
    const int rc = exit_code(run(base + " --set creep.stage_lab_h=3 --out \"" + part.string() +
                                 "\" --restart \"" + ckpt.string() + "\" 2> \"" + err.string() + "\""));
    CHECK(rc == 1);
    const std::string msg = read_bytes(err);
    MESSAGE(msg);
    CHECK(msg.find(ckpt.string()) != std::string::npos);
    CHECK(msg.find("another configuration") != std::string::npos);
    CHECK(msg.find("creep.stage_lab_h") != std::string::npos);
    CHECK(read_bytes(part / "history.csv") == before);
    CHECK(read_bytes(part / "config.toml") == toml);
  }
}

TEST_SUITE("ucmct_keys") {
  TEST_CASE("a kappa key of an older configuration is an error naming its replacement") {
    const fs::path root = fs::path(CASE_OUT_DIR) / "ucmct_keys";
    fs::create_directories(root);
    const std::pair<const char*, const char*> renamed[] = {
        {"sample.kappa", "kappa.genesis"}, {"short.kappa", "kappa.short_term"},
        {"creep.ramp_kappa", "kappa.ramp"}, {"host.kappa", "kappa.hold_max"},
        {"creep.kappa_min", "kappa.hold_min"}};
    for (const auto& [old, now] : renamed) {
      const fs::path err = root / (std::string(old) + ".txt");
      const int rc = exit_code(run(std::string("\"") + UCMCT_EXE + "\" --config \"" + UCMCT_TOML +
                                   "\" --preset quick --quiet --set " + old + "=10 --out \"" +
                                   (root / "out").string() + "\" 2> \"" + err.string() + "\""));
      CHECK(rc == 1);
      const std::string msg = read_bytes(err);
      INFO(msg);
      CHECK(msg.find(std::string("'") + old + "'") != std::string::npos);
      CHECK(msg.find(std::string("replaced by '") + now + "'") != std::string::npos);
    }
  }
}
