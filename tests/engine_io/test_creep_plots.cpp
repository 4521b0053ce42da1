// The creep-hold overlays (io/creep_plots.hpp): the creep-strain curve against its closed
// form, the decay exponent of the rate figure against the checker's (to the bit) and against
// power laws with known exponents (Andrade t^(1/3): p = 2/3; log creep: p = 1), the data
// files field by field, and the PNGs when gnuplot is installed.
#include "io/creep_plots.hpp"
#include "io/history.hpp"

#include "creep_signature/analysis.hpp"
#include "creep_signature/stats.hpp"

#include "test_support.hpp"

#include <cmath>
#include <functional>

using namespace rptdem::io;
namespace tools = rptdem::tools;
using io_test::scratch_dir;

namespace {

constexpr double T = 24.0;  // hold duration [h]

// A hold whose rows sit exactly on the checker's bin edges (1e-3 T to 0.5 T, 5 a decade,
// then on to T), with t_hold at the first row: every bin's rate is then the exact strain
// increment over its width, so a power law gives its own exponent to round-off.
tools::stage_rows on_bin_edges(const std::function<double(double)>& strain, long id = 0,
                               double t0 = 0.0) {
  tools::stage_rows s;
  s.id = id;
  s.time.push_back(t0);
  s.strain.push_back(0.0);
  for (double e : tools::log_edges(1e-3 * T, 0.5 * T, T, 5.0)) {
    s.time.push_back(t0 + e);
    s.strain.push_back(strain(e));
  }
  return s;
}

tools::analysis_options hold_at_first_row() {
  tools::analysis_options o;
  o.ramp_fraction = 0.0;
  return o;
}

hold_curve rate_curve_of(const tools::stage_rows& rows) {
  const auto s = tools::analyse_stage(rows, hold_at_first_row());
  REQUIRE(s.analysed);
  REQUIRE(s.t_hold == rows.time.front());
  hold_curve h;
  set_rate_curve(h, s);
  return h;
}

bool has_png_signature(const std::filesystem::path& p) {
  const std::string s = io_test::slurp(p);
  return s.size() > 8 && s.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

// Two holds: Andrade creep that held, log creep that failed.
std::vector<hold_curve> two_holds() {
  std::vector<hold_curve> hs(2);
  hs[0] = rate_curve_of(on_bin_edges([](double t) { return 1e-4 * std::cbrt(t); }));
  hs[0].stage = 0;
  hs[0].label = "0.7 σ_{peak}";
  hs[1] = rate_curve_of(on_bin_edges([](double t) { return 3e-4 * std::log(t / 1e-4); }, 1));
  hs[1].stage = 1;
  hs[1].label = "0.9 σ_{peak}, it's failed";  // a quote must not break the script
  hs[1].failed = true;
  std::vector<double> t{0.0, 1.0, 2.0, 4.0, 8.0}, e{0.0, 1e-4, 1.5e-4, 1.8e-4, 2e-4};
  set_creep_curve(hs[0], t, e, 0.0, 8.0);
  set_creep_curve(hs[1], t, e, 0.5, 6.0);
  return hs;
}

}  // namespace

TEST_CASE("creep curve: from the hold start, ends interpolated, the last point the creep strain") {
  // strain = 1e-3 + 2e-5 t: linear, so the interpolant is exact between the rows.
  std::vector<double> t, e;
  for (int i = 0; i <= 10; ++i) {
    t.push_back(i);
    e.push_back(1e-3 + 2e-5 * i);
  }
  hold_curve h;
  set_creep_curve(h, t, e, 2.5, 7.25);  // both ends between rows
  REQUIRE(h.t.size() == 2 + 5);         // the ends and the rows 3..7
  CHECK(h.t.front() == 0.0);
  CHECK(h.creep_strain.front() == 0.0);
  for (std::size_t k = 1; k + 1 < h.t.size(); ++k) {
    CHECK(h.t[k] == doctest::Approx(static_cast<double>(k) - 0.5).epsilon(1e-15));
    CHECK(h.creep_strain[k] == doctest::Approx(2e-5 * h.t[k]).epsilon(1e-9));
  }
  CHECK(h.t.back() == 7.25 - 2.5);
  CHECK(h.creep_strain.back() == doctest::Approx(2e-5 * 4.75).epsilon(1e-9));
  // Row times as ends: no duplicate point at either end.
  set_creep_curve(h, t, e, 2.0, 7.0);
  CHECK(h.t.size() == 6);
  CHECK(h.creep_strain.back() == doctest::Approx(1e-4).epsilon(1e-9));
  // Nothing to draw.
  set_creep_curve(h, t, e, 5.0, 5.0);
  CHECK(h.t.empty());
  set_creep_curve(h, {}, {}, 0.0, 1.0);
  CHECK(h.creep_strain.empty());
}

TEST_CASE("rate figure: Andrade creep t^(1/3) gives p = 2/3, its fitted line the bins' rates") {
  const hold_curve h = rate_curve_of(on_bin_edges([](double t) { return 1e-4 * std::cbrt(t); }));
  CHECK(h.fit_bins == 14);
  CHECK(h.exponent == doctest::Approx(2.0 / 3.0).epsilon(1e-12));
  REQUIRE(h.rate_t.size() == h.rate.size());
  REQUIRE(h.rate.size() > h.fit_bins);  // the bins after 0.5 T are drawn, not fitted
  for (std::size_t j = 0; j < h.fit_bins; ++j)
    CHECK(fitted_rate(h, h.rate_t[j]) == doctest::Approx(h.rate[j]).epsilon(1e-10));
  CHECK(std::isnan(fitted_rate(h, 0.0)));
}

TEST_CASE("rate figure: log creep a ln(t / tau) gives p = 1") {
  const hold_curve h = rate_curve_of(on_bin_edges([](double t) { return 2e-4 * std::log(t / 1e-3); }));
  CHECK(h.exponent == doctest::Approx(1.0).epsilon(1e-12));
  // Bin [lo, lo r]: rate a ln r / (lo (r - 1)); at the centre lo sqrt(r) the fit's line.
  const double r = std::pow(500.0, 1.0 / 14.0), lo = 1e-3 * T;
  CHECK(h.rate[0] == doctest::Approx(2e-4 * std::log(r) / (lo * (r - 1.0))).epsilon(1e-10));
  CHECK(h.rate_t[0] == doctest::Approx(lo * std::sqrt(r)).epsilon(1e-12));
}

TEST_CASE("rate figure: the exponent is the checker's, bit for bit, on a multistage history") {
  // Three holds of a history CSV as a case writes it, each creeping as a power law of the
  // time since its own start, read and analysed as rptdem_creep_signature does.
  scratch_dir d;
  const double m[] = {1.0 / 3.0, 0.2, 0.45};
  {
    history_writer w(d / "history.csv", {"t_lab_h", "stage", "axial_strain"});
    for (long k = 0; k < 3; ++k) {
      const auto rows = on_bin_edges([&](double t) { return 1e-4 * std::pow(t, m[k]); }, k, k * T);
      for (std::size_t i = 0; i < rows.time.size(); ++i)
        w.row({rows.time[i], static_cast<double>(k), rows.strain[i]});
    }
  }
  tools::column_names names;
  names.time = "t_lab_h";
  names.strain = "axial_strain";
  names.stage = "stage";
  const auto h = tools::make_history(tools::read_csv_file((d / "history.csv").string()), names);
  const auto verdict = tools::analyse(h, hold_at_first_row());
  REQUIRE(verdict.stages.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& s = verdict.stages[k];
    hold_curve c;
    set_rate_curve(c, s);
    INFO("stage " << k);
    CHECK(c.exponent == s.primary.exponent);  // the same double
    CHECK(c.exponent == doctest::Approx(1.0 - m[k]).epsilon(1e-11));
    // The drawn line is the checker's least-squares line over its primary bins.
    std::vector<double> x, y;
    for (std::size_t j = 0; j < s.primary.bins; ++j) {
      x.push_back(std::log(s.bins.t[j]));
      y.push_back(std::log(s.bins.rate[j]));
    }
    const auto f = tools::fit_line(x, y);
    CHECK(c.fit_bins == s.primary.bins);
    CHECK(-f.slope == c.exponent);
    CHECK(f.intercept == c.intercept);
  }
}

TEST_CASE("rate figure: a hold too short for the fit has its rates and no exponent") {
  tools::stage_result s;
  s.bins.t = {0.1, 0.2};
  s.bins.rate = {2e-6, 1e-6};
  hold_curve h;
  set_rate_curve(h, s);  // primary not evaluated: exponent NaN
  CHECK(h.rate == s.bins.rate);
  CHECK(h.fit_bins == 0);
  CHECK(std::isnan(h.exponent));
  CHECK(std::isnan(fitted_rate(h, 0.1)));
}

TEST_CASE("creep figure data: three CSVs, field by field") {
  scratch_dir d;
  const auto holds = two_holds();
  write_creep_figure_data(holds, {.dir = d.path, .time_unit = "h"});

  const auto strain = read_history(d / "creep_strain_holds.csv");
  CHECK(strain.columns == std::vector<std::string>{"stage", "t_since_hold_h", "creep_strain"});
  REQUIRE(strain.rows.size() == holds[0].t.size() + holds[1].t.size());
  std::size_t at = 0;
  for (const auto& h : holds)
    for (std::size_t i = 0; i < h.t.size(); ++i, ++at) {
      CHECK(strain.rows[at][0] == static_cast<double>(h.stage));
      CHECK(strain.rows[at][1] == h.t[i]);
      CHECK(strain.rows[at][2] == h.creep_strain[i]);
    }

  const auto rate = read_history(d / "creep_rate_holds.csv");
  CHECK(rate.columns == std::vector<std::string>{"stage", "t_since_hold_h", "strain_rate_per_h",
                                                 "fit_strain_rate_per_h"});
  REQUIRE(rate.rows.size() == holds[0].rate.size() + holds[1].rate.size());
  at = 0;
  for (const auto& h : holds)
    for (std::size_t j = 0; j < h.rate.size(); ++j, ++at) {
      CHECK(rate.rows[at][0] == static_cast<double>(h.stage));
      CHECK(rate.rows[at][1] == h.rate_t[j]);
      CHECK(rate.rows[at][2] == h.rate[j]);
      if (j < h.fit_bins) CHECK(rate.rows[at][3] == fitted_rate(h, h.rate_t[j]));
      else CHECK(std::isnan(rate.rows[at][3]));
    }

  const auto fits = read_history(d / "creep_rate_fits.csv");
  CHECK(fits.columns == std::vector<std::string>{"stage", "exponent", "intercept", "fit_t_from_h",
                                                 "fit_t_to_h", "fit_bins"});
  REQUIRE(fits.rows.size() == 2);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& h = holds[k];
    const auto& r = fits.rows[k];
    CHECK(r[0] == static_cast<double>(h.stage));
    CHECK(r[1] == h.exponent);
    CHECK(r[2] == h.intercept);
    CHECK(r[3] == h.rate_t.front());
    CHECK(r[4] == h.rate_t[h.fit_bins - 1]);
    CHECK(r[5] == static_cast<double>(h.fit_bins));
  }
}

TEST_CASE("creep figures: three PNGs with gnuplot; without it warnings, the data, no throw") {
  scratch_dir d;
  const auto holds = two_holds();
  const creep_figure_spec spec{.dir = d.path, .title = "a test, run 1"};
  const auto none = write_creep_figures(holds, spec, {.gnuplot = "/nonexistent/gnuplot", .warn = false});
  REQUIRE(none.size() == 3);
  for (const auto& r : none) CHECK_FALSE(r.ok);
  CHECK(std::filesystem::exists(d / "creep_rate_fits.csv"));
  if (!gnuplot_available()) {
    MESSAGE("gnuplot not installed: skipping the PNG check");
    return;
  }
  const auto made = write_creep_figures(holds, spec);
  REQUIRE(made.size() == 3);
  for (const char* png : {"creep_strain_holds.png", "creep_strain_holds_log.png", "creep_rate_holds.png"}) {
    INFO(png);
    CHECK(has_png_signature(d / png));
  }
  for (const auto& r : made) {
    INFO(r.message);
    CHECK(r.ok);
  }
  // The legend carries the exponent (3 significant digits), the script is kept.
  const std::string gp = io_test::slurp(d / "creep_rate_holds.gp");
  CHECK(gp.find("p = 0.667") != std::string::npos);
  CHECK(gp.find("p = 1'") != std::string::npos);
  // No hold at all still makes (empty) figures.
  scratch_dir e;
  for (const auto& r : write_creep_figures({}, {.dir = e.path})) CHECK(r.ok);
}
