// The specimen figure's rows from a simulation (engine/specimen_view.hpp): one per grain with
// its displacement from a reference state, one per crack event with counts that add up to
// the broken bonds, each segment across its contact at the current geometry.
#include <doctest/doctest.h>

#include "bonded_sample.hpp"
#include "engine/specimen_view.hpp"

#if defined(RPTDEM_ENGINE_HAVE_IO)
#include "io/history.hpp"
#endif

#include <cmath>
#include <filesystem>
#include <set>
#include <unistd.h>

using namespace rptdem;
using test::bonded_sample;
using test::hyb2;

namespace {

// The bonded sample compressed until bonds break.
const hyb2& loaded(const hyb2& base, const engine::box<2>& b, std::vector<io::specimen_grain>& start) {
  static std::optional<hyb2> s;
  static std::vector<io::specimen_grain> ref;
  if (!s) {
    s.emplace(base);
    ref = engine::specimen_grains(*s);
    auto pr = test::loading(b, 3000);
    while (!pr.done()) pr.advance(*s);
  }
  start = ref;
  return *s;
}

}  // namespace

TEST_CASE("specimen view: every grain by id, displaced from its reference position") {
  engine::box<2> b;
  const hyb2& base = bonded_sample(b);
  std::vector<io::specimen_grain> start;
  const hyb2& s = loaded(base, b, start);
  REQUIRE(start.size() == s.P.size());
  for (const auto& g : start) {
    CHECK(g.ux == 0.0);
    CHECK(g.uy == 0.0);
  }
  const auto g = engine::specimen_grains(s, start);
  REQUIRE(g.size() == s.P.size());
  std::set<std::uint64_t> ids;
  double top = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    ids.insert(g[k].id);
    if (k) CHECK(g[k - 1].id < g[k].id);
    CHECK(g[k].x - start[k].x == g[k].ux);  // both sorted by id
    CHECK(g[k].y - start[k].y == g[k].uy);
    top = std::max(top, -g[k].uy);
  }
  CHECK(ids.size() == s.P.size());
  CHECK(top > 0.0);  // the platen pushed the grains down
  // A grain the reference lacks has no displacement.
  start.pop_back();
  CHECK(std::isnan(engine::specimen_grains(s, start).back().ux));
}

TEST_CASE("specimen view: one row per crack event, counts summing to the broken bonds") {
  engine::box<2> b;
  const hyb2& base = bonded_sample(b);
  std::vector<io::specimen_grain> start;
  const hyb2& s = loaded(base, b, start);
  REQUIRE(s.broken_bonds() > 0);
  const auto c = engine::specimen_cracks(s);
  REQUIRE(c.size() == s.cracks().size());
  std::uint64_t bonds = 0, tension = 0;
  const auto at = engine::index_by_id(s);
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto& e = s.cracks()[k];
    bonds += c[k].count;
    tension += c[k].mode == 1 ? c[k].count : 0;
    CHECK(c[k].id1 == e.id1);
    CHECK(c[k].id2 == e.id2);
    CHECK(c[k].t_rpt == e.t_rpt);
    // Centred between the two grains, across their branch, the smaller diameter long.
    const auto& xi = s.P.x[at.at(e.id1)];
    const auto& xj = s.P.x[at.at(e.id2)];
    const vec<2> d = xj - xi, m(c[k].x, c[k].y), half(c[k].half_dx, c[k].half_dy);
    const double ri = s.P.r[at.at(e.id1)], rj = s.P.r[at.at(e.id2)];
    CHECK(std::fabs((m - xi).dot(d) / d.norm() - (ri + 0.5 * (d.norm() - ri - rj))) < 1e-12);
    CHECK(std::fabs(half.dot(d)) < 1e-12 * d.norm() * half.norm());
    CHECK(half.norm() == doctest::Approx(std::min(ri, rj)).epsilon(1e-12));
  }
  CHECK(bonds == s.broken_bonds());
  CHECK(tension == s.cracks_tension());
  MESSAGE(c.size() << " crack events, " << bonds << " broken bonds");
}

#if defined(RPTDEM_ENGINE_HAVE_IO)
TEST_CASE("specimen view: its files hold a row per grain and a row per crack event") {
  engine::box<2> b;
  const hyb2& base = bonded_sample(b);
  std::vector<io::specimen_grain> start;
  const hyb2& s = loaded(base, b, start);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("rptdem_specimen_view_" + std::to_string(::getpid()));
  const io::specimen_files f(dir, "specimen");
  io::write_specimen_grains(f.grains, engine::specimen_grains(s, start));
  io::write_specimen_cracks(f.cracks, engine::specimen_cracks(s));
  const auto g = io::read_history(f.grains), c = io::read_history(f.cracks);
  CHECK(g.rows.size() == s.P.size());
  CHECK(c.rows.size() == s.cracks().size());
  double counted = 0.0;
  for (const auto& r : c.rows) counted += r[c.column_index("count")];
  CHECK(counted == static_cast<double>(s.broken_bonds()));
  std::filesystem::remove_all(dir);
}
#endif
