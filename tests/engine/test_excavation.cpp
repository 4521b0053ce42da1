// Tunnel-style excavation through the engine's public hooks (theory §6(c)): grains inside
// a radius are removed and replaced by the forces they exerted, which keeps every remaining
// grain's force balance unchanged; a staged release then lets the opening converge.
#include <doctest/doctest.h>

#include "engine/genesis.hpp"
#include "engine/measure.hpp"
#include "rptdem/contact/linear.hpp"

#include <cmath>

using namespace rptdem;
using sim2 = engine::simulation<2, linear_model<2, no_rpt>>;

TEST_CASE("excavation: removed grains replaced by their forces leave the balance unchanged") {
  sim2 s;
  auto& p = std::get<0>(s.params);
  p.emod = 1e9;
  p.kratio = 2.0;
  p.mu = 0.5;
  s.wall_params = p;
  s.settings.density = 2500.0;
  engine::genesis_spec<2> g;
  g.size = vec<2>(4e-3, 4e-3);
  g.r_min = 1e-4;
  g.r_max = 1.5e-4;
  g.seed = 9;
  g.grow_steps = 3000;
  g.sigma0 = 2e5;
  g.settle_max = 60000;
  engine::box<2> b;
  REQUIRE(engine::radius_expansion(s, g, b).static_reached);
  // At rest, so that re-evaluating the contacts adds no shear increment (v dt = 0).
  for (std::size_t i = 0; i < s.P.size(); ++i) {
    s.P.v[i].setZero();
    s.P.w[i] = 0.0;
  }
  s.compute_forces();
  const std::vector<vec<2>> f_before = s.P.f;
  const vec<2> c(2e-3, 2e-3);
  const double a = 6e-4;
  std::vector<std::uint8_t> remove(s.P.size(), 0);
  std::size_t n_removed = 0;
  std::vector<std::int64_t> new_index(s.P.size(), -1);
  for (std::size_t i = 0, k = 0; i < s.P.size(); ++i) {
    remove[i] = (s.P.x[i] - c).norm() < a ? 1 : 0;
    n_removed += remove[i];
    if (!remove[i]) new_index[i] = static_cast<std::int64_t>(k++);
  }
  REQUIRE(n_removed > 5);
  const std::size_t n0 = s.P.size();
  auto carried = s.remove_particles(remove);
  REQUIRE(s.P.size() == n0 - n_removed);
  // The ring of grains around the hole carries the former contact forces as f_ext.
  std::size_t ring = 0;
  for (std::size_t i = 0; i < s.P.size(); ++i) {
    s.P.f_ext[i] = carried[i];
    ring += carried[i].norm() > 0.0 ? 1 : 0;
  }
  CHECK(ring > 5);
  s.compute_forces();
  double worst = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < n0; ++i) {
    if (new_index[i] < 0) continue;
    const auto k = static_cast<std::size_t>(new_index[i]);
    worst = std::max(worst, (s.P.f[k] - f_before[i]).norm());
    scale = std::max(scale, s.P.f_ext[k].norm());
  }
  CHECK(worst <= 1e-9 * scale);  // the same forces, summed in another order

  // Staged release: 5 stages reduce the boundary forces to zero; walls keep sigma0.
  const std::vector<vec<2>> f0(s.P.f_ext);
  engine::protocol<sim2> pr;
  for (int k = 1; k <= 5; ++k) {
    engine::stage<sim2> st;
    st.name = "release " + std::to_string(k);
    st.steps = 1500;
    st.axes = b.servo_all(g.sigma0);
    st.on_start = [&f0, k](sim2& sim) {
      for (std::size_t i = 0; i < sim.P.size(); ++i) sim.P.f_ext[i] = f0[i] * (1.0 - 0.2 * k);
    };
    pr.stages.push_back(st);
  }
  // Then hold until the servos have caught up with the converged opening.
  engine::stage<sim2> hold;
  hold.name = "hold";
  hold.axes = b.servo_all(g.sigma0);
  hold.min_steps = 2000;
  hold.max_steps = 60000;
  hold.until = [&](sim2& sim) {
    for (int f = 0; f < 4; ++f)
      if (std::fabs(b.stress(sim, f) / g.sigma0 - 1.0) > 0.005) return false;
    return sim.unbalanced_ratio() < 1e-3;
  };
  pr.stages.push_back(hold);
  while (!pr.done()) pr.advance(s);
  for (const auto& f : s.P.f_ext) CHECK(f.norm() == 0.0);
  // The servos keep the far field at sigma0 while the opening converges (mean of the faces
  // within 5 %; single faces lag while grains still move into the hole).
  double mean = 0.0;
  for (int f = 0; f < 4; ++f) mean += 0.25 * b.stress(s, f);
  CHECK(mean == doctest::Approx(g.sigma0).epsilon(0.05));
}
