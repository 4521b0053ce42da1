// The specimen view (io/specimen_plot.hpp): its two CSVs field by field, the grains read back
// bit for bit (a restart's reference), a foreign file refused, the PNG when gnuplot exists.
#include "io/errors.hpp"
#include "io/history.hpp"
#include "io/specimen_plot.hpp"

#include "test_support.hpp"

#include <cmath>
#include <cstring>

using namespace rptdem::io;
using io_test::scratch_dir;

namespace {

// A 4 x 8 mm specimen of 32 grains in a square array, displaced by a simple shear.
std::vector<specimen_grain> grains() {
  std::vector<specimen_grain> g;
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 4; ++i) {
      const double x = 5e-4 + 1e-3 * i, y = 5e-4 + 1e-3 * j;
      g.push_back({static_cast<std::uint64_t>(100 + 4 * j + i), x, y, 4.5e-4, 1e-6 * y / 8e-3 * 30.0,
                   -0.1 / 3.0 * 1e-6});
    }
  return g;
}

std::vector<specimen_crack> cracks() {
  return {{1e-3, 2e-3, 0.0, 4.5e-4, 1, 2, 100, 101, 12.5},
          {2e-3, 5e-3, 4.5e-4, 0.0, 2, 1, 120, 124, 0.1 / 7.0}};
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("specimen files: names beside the PNG") {
  const specimen_files f("out/plots", "specimen_final");
  CHECK(f.grains == std::filesystem::path("out/plots/specimen_final_grains.csv"));
  CHECK(f.cracks == std::filesystem::path("out/plots/specimen_final_cracks.csv"));
  CHECK(f.png == std::filesystem::path("out/plots/specimen_final.png"));
}

TEST_CASE("specimen grains: one row per grain, every field, read back bit for bit") {
  scratch_dir d;
  const auto g = grains();
  write_specimen_grains(d / "g.csv", g);
  const auto t = read_history(d / "g.csv");
  CHECK(t.columns == std::vector<std::string>{"id", "x_m", "y_m", "radius_m", "ux_m", "uy_m",
                                              "displacement_m"});
  REQUIRE(t.rows.size() == g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    CHECK(t.rows[i][0] == static_cast<double>(g[i].id));
    CHECK(same_bits(t.rows[i][1], g[i].x));
    CHECK(same_bits(t.rows[i][2], g[i].y));
    CHECK(same_bits(t.rows[i][3], g[i].r));
    CHECK(same_bits(t.rows[i][4], g[i].ux));
    CHECK(same_bits(t.rows[i][5], g[i].uy));
    CHECK(t.rows[i][6] == std::hypot(g[i].ux, g[i].uy));
  }
  const auto back = read_specimen_grains(d / "g.csv");
  REQUIRE(back.size() == g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    CHECK(back[i].id == g[i].id);
    CHECK(same_bits(back[i].x, g[i].x));
    CHECK(same_bits(back[i].y, g[i].y));
    CHECK(same_bits(back[i].r, g[i].r));
    CHECK(same_bits(back[i].ux, g[i].ux));
    CHECK(same_bits(back[i].uy, g[i].uy));
  }
}

TEST_CASE("specimen cracks: one row per crack event, every field") {
  scratch_dir d;
  const auto c = cracks();
  write_specimen_cracks(d / "c.csv", c);
  const auto t = read_history(d / "c.csv");
  CHECK(t.columns == std::vector<std::string>{"x_m", "y_m", "half_dx_m", "half_dy_m", "mode",
                                              "count", "id1", "id2", "t_rpt_s"});
  REQUIRE(t.rows.size() == c.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto& r = t.rows[k];
    CHECK(r[0] == c[k].x);
    CHECK(r[1] == c[k].y);
    CHECK(r[2] == c[k].half_dx);
    CHECK(r[3] == c[k].half_dy);
    CHECK(r[4] == c[k].mode);
    CHECK(r[5] == c[k].count);
    CHECK(r[6] == static_cast<double>(c[k].id1));
    CHECK(r[7] == static_cast<double>(c[k].id2));
    CHECK(same_bits(r[8], c[k].t_rpt));
  }
  write_specimen_cracks(d / "none.csv", {});  // no crack yet: a header only
  CHECK(read_history(d / "none.csv").rows.empty());
}

TEST_CASE("specimen grains: another CSV is refused, naming it") {
  scratch_dir d;
  write_specimen_cracks(d / "c.csv", cracks());
  try {
    (void)read_specimen_grains(d / "c.csv");
    FAIL("no error");
  } catch (const io_error& e) {
    CHECK(std::string(e.what()).find("c.csv") != std::string::npos);
  }
  CHECK_THROWS_AS((void)read_specimen_grains(d / "missing.csv"), io_error);
}

TEST_CASE("specimen figure: a PNG with gnuplot; without it a warning and no throw") {
  scratch_dir d;
  const specimen_files f(d.path, "specimen");
  write_specimen_grains(f.grains, grains());
  write_specimen_cracks(f.cracks, cracks());
  const specimen_figure fig{.title = "test specimen\nat failure, it's t_{lab} = 1 h"};
  CHECK_FALSE(plot_specimen(f, fig, {.gnuplot = "/nonexistent/gnuplot", .warn = false}).ok);
  if (!gnuplot_available()) {
    MESSAGE("gnuplot not installed: skipping the PNG check");
    return;
  }
  const auto r = plot_specimen(f, fig);
  INFO(r.message);
  CHECK(r.ok);
  const std::string png = io_test::slurp(f.png);
  CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  const std::string gp = io_test::slurp(d / "specimen.gp");
  CHECK(gp.find("set size ratio -1") != std::string::npos);
  CHECK(gp.find("with circles") != std::string::npos);
  CHECK(gp.find("with vectors nohead") != std::string::npos);
}
