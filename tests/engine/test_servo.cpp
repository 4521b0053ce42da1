// Stress servo (theory §5.4): a confined packing held at a target stress stays within
// 0.5 % of it; genesis by radius expansion reaches the target porosity and sigma0.
#include <doctest/doctest.h>

#include "engine/genesis.hpp"
#include "engine/measure.hpp"
#include "rptdem/contact/linear.hpp"

#include <cmath>

using namespace rptdem;
using lm2 = linear_model<2, no_rpt>;
using sim2 = engine::simulation<2, lm2>;

namespace {
void material(sim2& s) {
  auto& p = std::get<0>(s.params);
  p.emod = 1e9;
  p.kratio = 2.0;
  p.mu = 0.5;
  s.wall_params = p;
  s.wall_params.mu = 0.0;
  s.settings.density = 2500.0;
}
engine::genesis_spec<2> small_box() {
  engine::genesis_spec<2> g;
  g.size = vec<2>(4e-3, 4e-3);
  g.r_min = 1e-4;
  g.r_max = 1.5e-4;
  g.porosity = 0.18;
  g.seed = 7;
  g.grow_steps = 3000;
  g.sigma0 = 1e5;
  g.settle_max = 60000;
  return g;
}
// One genesis shared by the tests of this file (it is the expensive part under sanitizers).
struct genesis_once {
  sim2 s;
  engine::box<2> b;
  engine::genesis_report rep;
  genesis_once() {
    material(s);
    rep = engine::radius_expansion(s, small_box(), b);
  }
};
const genesis_once& sample() {
  static const genesis_once g;
  return g;
}
}  // namespace

TEST_CASE("genesis by radius expansion fills the box and equilibrates at sigma0") {
  const sim2& s = sample().s;
  const auto g = small_box();
  const auto& rep = sample().rep;
  // N = (1 - n) A / (pi E[R^2]), E[R^2] = (a^2 + ab + b^2) / 3.
  const double er2 = (1e-8 + 1.5e-8 + 2.25e-8) / 3.0;
  CHECK(rep.grains == static_cast<std::size_t>(std::llround(0.82 * 16e-6 / (engine::pi * er2))));
  CHECK(rep.static_reached);
  CHECK(rep.stress_error < 5e-3);
  // Frictionless polydisperse discs jam near an area fraction of 0.82-0.84 (2D random close
  // packing), so the settled porosity lies near the 0.18 target, not at a loose 0.25.
  CHECK(rep.porosity < 0.20);
  CHECK(rep.porosity > 0.14);
  MESSAGE("porosity " << rep.porosity << " after " << rep.steps << " steps");
  // A measurement circle in the middle sees the isotropic boundary stress (Love-Weber
  // average; sampling noise of ~90 grains: 15 %) and the box porosity (+- 0.05).
  const auto m = engine::measure_region(s, vec<2>(2e-3, 2e-3), 1.2e-3);
  CHECK(m.grains > 60);
  CHECK(0.5 * m.stress.trace() == doctest::Approx(g.sigma0).epsilon(0.15));
  CHECK(std::fabs(m.stress(0, 1)) < 0.15 * g.sigma0);
  CHECK(std::fabs(m.porosity - rep.porosity) < 0.05);
  CHECK(m.coordination > 3.0);  // a jammed frictional 2D packing: z between 3 and 4
  CHECK(m.coordination < 4.5);
  MESSAGE("region: p = " << 0.5 * m.stress.trace() << " Pa, n = " << m.porosity << ", z = " << m.coordination);
  // Friction is restored after genesis, in the params and in every contact's state.
  for (const auto& st : s.states<0>()) CHECK(st.mu_c == 0.5);
}

TEST_CASE("a confined packing under servo holds its target stress within 0.5%") {
  sim2 s = sample().s;
  const engine::box<2> b = sample().b;
  REQUIRE(sample().rep.static_reached);
  const double target = 4e5;
  engine::protocol<sim2> pr;
  engine::stage<sim2> ramp;
  ramp.name = "ramp";
  ramp.steps = 8000;
  ramp.axes = b.servo_all(target, 0.5);
  ramp.on_step = [&](sim2& sim, double) { b.update_areas(sim); };
  pr.stages.push_back(ramp);
  engine::stage<sim2> hold;
  hold.name = "hold";
  hold.steps = 6000;
  hold.axes = b.servo_all(target);
  hold.on_step = ramp.on_step;
  pr.stages.push_back(hold);
  pr.run_stage(s);
  double worst = 0.0;
  while (!pr.done()) {
    pr.advance(s);
    for (int f = 0; f < 4; ++f) worst = std::max(worst, std::fabs(b.stress(s, f) / target - 1.0));
  }
  CHECK(worst < 5e-3);
  MESSAGE("worst face-stress deviation during the hold: " << worst);
}

TEST_CASE("region strain recovers an imposed homogeneous strain and ignores rigid motion") {
  sim2 s = sample().s;
  const std::vector<vec<2>> x0 = s.P.x;
  const vec<2> c(2e-3, 2e-3);
  // Affine field u = -eps (x - c) + t, eps symmetric, compression positive (theory §5.5).
  Eigen::Matrix2d eps;
  eps << 1.2e-3, -3.0e-4, -3.0e-4, -4.5e-4;
  const vec<2> t(5e-6, -2e-6);
  for (std::size_t i = 0; i < s.P.size(); ++i) s.P.x[i] = x0[i] - eps * (x0[i] - c) + t;
  const Eigen::Matrix2d got = engine::region_strain(s, x0, c, 1.5e-3);
  CHECK((got - eps).cwiseAbs().maxCoeff() < 1e-15);
  // A rigid rotation (1 mrad, about any point) and a translation: symmetric part of
  // R - I = (cos a - 1) I, i.e. 5e-7, not the rotation angle.
  const double a = 1e-3;
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  for (std::size_t i = 0; i < s.P.size(); ++i) s.P.x[i] = R * (x0[i] - c) + c + t;
  const Eigen::Matrix2d rig = engine::region_strain(s, x0, c, 1.5e-3);
  CHECK(std::fabs(rig(0, 1)) < 1e-15);
  CHECK(rig(0, 0) == doctest::Approx(1.0 - std::cos(a)).epsilon(1e-6));
  // Too few grains inside: NaN, not a singular solve.
  CHECK(std::isnan(engine::region_strain(s, x0, c, 1e-9)(0, 0)));
}
