// Plots: a real PNG when gnuplot exists; a warning and no PNG (never a crash) otherwise.
#include "io/history.hpp"
#include "io/plots.hpp"

#include "test_support.hpp"

#include <cmath>

using namespace rptdem::io;
using io_test::scratch_dir;

namespace {

bool has_png_signature(const std::filesystem::path& p) {
  const std::string s = io_test::slurp(p);
  return s.size() > 8 && s.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

plot_spec creep_plot(const scratch_dir& d) {
  {
    history_writer h(d / "history.csv", {"t_dem_s", "axial_strain", "strain_rate_1_per_s"});
    for (int i = 1; i <= 200; ++i) {
      const double t = 0.06 * i;
      h.row({t, 1e-3 * std::log1p(t) + 2e-5 * t, 1e-3 / (1 + t)});
    }
  }
  plot_spec s;
  s.csv = d / "history.csv";
  s.png = d / "plots" / "strain.png";
  s.title = "creep: it's a test";  // a quote in a label must not break the script
  s.x_column = "t_dem_s";
  s.x_label = "t_DEM [s]";
  s.y = {{"axial_strain", "axial strain"}, {"strain_rate_1_per_s", ""}};
  s.y_scale = 100;
  s.y_label = "[%]";
  s.log_y = true;
  s.vlines = {2.4, 4.8};
  s.vline_labels = {"stage 2", "stage 3"};
  return s;
}

}  // namespace

TEST_CASE("plots: gnuplot makes a PNG with log-y, several curves and stage marks") {
  if (!gnuplot_available()) {
    MESSAGE("gnuplot not installed: skipping the PNG check");
    return;
  }
  scratch_dir d;
  const plot_spec s = creep_plot(d);
  const plot_result r = plot_png(s);
  INFO(r.message);
  CHECK(r.ok);
  CHECK(has_png_signature(s.png));
  CHECK(std::filesystem::exists(d / "plots" / "strain.gp"));  // script kept for re-plotting
  CHECK_FALSE(std::filesystem::exists(d / "plots" / "strain.png.log"));
  // Lines only, linear axes, no marks.
  plot_spec lin = s;
  lin.png = d / "plots" / "linear.png";
  lin.log_y = false;
  lin.vlines.clear();
  lin.y.resize(1);
  CHECK(plot_png(lin).ok);
  CHECK(has_png_signature(lin.png));
}

TEST_CASE("plots: a missing gnuplot gives a warning and no PNG, never an exception") {
  scratch_dir d;
  const plot_spec s = creep_plot(d);
  plot_result r;
  CHECK_NOTHROW(r = plot_png(s, {.gnuplot = "/nonexistent/bin/gnuplot", .warn = false}));
  CHECK_FALSE(r.ok);
  CHECK(r.message.find("/nonexistent/bin/gnuplot") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(s.png));
  CHECK_FALSE(gnuplot_available("/nonexistent/bin/gnuplot"));
  // Not in PATH either.
  CHECK_FALSE(plot_png(s, {.gnuplot = "rptdem-no-such-gnuplot", .warn = false}).ok);
}

TEST_CASE("plots: a failing gnuplot, missing columns or CSV give ok = false") {
  scratch_dir d;
  plot_spec s = creep_plot(d);
  if (std::filesystem::exists("/bin/false")) {
    const auto r = plot_png(s, {.gnuplot = "/bin/false", .warn = false});
    CHECK_FALSE(r.ok);
    CHECK(r.message.find("status") != std::string::npos);
  }
  plot_spec m = s;
  m.y = {{"no_such_column", ""}};
  const auto r2 = plot_png(m, {.warn = false});
  CHECK_FALSE(r2.ok);
  CHECK(r2.message.find("no_such_column") != std::string::npos);
  plot_spec c = s;
  c.csv = d / "missing.csv";
  CHECK_FALSE(plot_png(c, {.warn = false}).ok);
  plot_spec e = s;
  e.y.clear();
  CHECK_FALSE(plot_png(e, {.warn = false}).ok);
}
