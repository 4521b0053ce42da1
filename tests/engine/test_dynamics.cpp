// Engine dynamics against mechanics: energy conservation of an undamped collision
// (velocity Verlet, theory §5.1), the critical time step (5.3), local damping (5.2).
#include <doctest/doctest.h>

#include "engine/simulation.hpp"
#include "rptdem/contact/linear.hpp"

#include <cmath>

using namespace rptdem;
using lm2 = linear_model<2, no_rpt>;
using lm3 = linear_model<3, no_rpt>;

namespace {
template <int Dim, class Law>
void setup_elastic(engine::simulation<Dim, Law>& s, double kn) {
  auto& p = std::get<0>(s.params);
  p.kn = kn;
  p.ks = kn / 2.0;
  p.mu = 0.5;
  s.wall_params = p;
  s.settings.local_damping = 0.0;
  s.settings.density = 2500.0;
}
}  // namespace

TEST_CASE("two discs colliding without damping conserve energy to 1e-6 relative") {
  engine::simulation<2, lm2> s;
  const double kn = 1e8, r = 1e-3;
  setup_elastic(s, kn);
  s.add_particle(vec<2>(0.0, 0.0), r);
  s.add_particle(vec<2>(2.2 * r, 0.0), r);
  s.P.v[0] = vec<2>(1.0, 0.0);
  s.P.v[1] = vec<2>(-1.0, 0.0);
  const double m = s.P.mass[0];
  const double omega = std::sqrt(kn / (0.5 * m));  // effective mass m/2
  s.settings.dt_fixed = 1e-3 / omega;
  s.prepare();
  const double e0 = s.kinetic_energy();
  CHECK(e0 == doctest::Approx(m).epsilon(1e-12));  // 2 x m v^2 / 2 with v = 1
  double worst = 0.0;
  bool touched = false;
  for (int k = 0; k < 20000; ++k) {
    s.step();
    const double e = s.kinetic_energy() + s.energy().strain;
    worst = std::max(worst, std::fabs(e - e0) / e0);
    if (s.energy().strain > 0.0) touched = true;
  }
  CHECK(touched);
  CHECK(worst < 1e-6);
  // Equal masses, head-on, elastic: velocities exchanged.
  CHECK(s.P.v[0].x() == doctest::Approx(-1.0).epsilon(1e-6));
  CHECK(s.P.v[1].x() == doctest::Approx(1.0).epsilon(1e-6));
  CHECK(std::fabs(s.P.v[0].y()) < 1e-12);
  CHECK(s.energy().strain == 0.0);
}

TEST_CASE("two spheres colliding obliquely without damping conserve energy (3D)") {
  engine::simulation<3, lm3> s;
  const double kn = 1e8, r = 1e-3;
  setup_elastic(s, kn);
  std::get<0>(s.params).mu = 0.0;  // frictionless: no slip dissipation
  s.add_particle(vec<3>(0.0, 0.0, 0.0), r);
  // Centre offset (dx, 0.5 r, 0.2 r) with |d| = 2.005 r: a gap of 0.005 r, closed in ~1e4 steps.
  const double dx = std::sqrt(2.005 * 2.005 - 0.25 - 0.04) * r;
  s.add_particle(vec<3>(dx, 0.5 * r, 0.2 * r), r);
  s.P.v[0] = vec<3>(1.0, 0.0, 0.0);
  s.P.v[1] = vec<3>(-1.0, 0.0, 0.0);
  const double m = s.P.mass[0];
  s.settings.dt_fixed = 1e-3 / std::sqrt(kn / (0.5 * m));
  s.prepare();
  const double e0 = s.kinetic_energy();
  double worst = 0.0;
  bool touched = false;
  for (int k = 0; k < 30000; ++k) {
    s.step();
    worst = std::max(worst, std::fabs(s.kinetic_energy() + s.energy().strain - e0) / e0);
    if (s.energy().strain > 0.0) touched = true;
  }
  CHECK(touched);
  CHECK(s.energy().strain == 0.0);  // separated again
  CHECK(worst < 1e-6);
  // Momentum is conserved exactly up to round-off (forces are equal and opposite).
  const vec<3> p = s.P.mass[0] * s.P.v[0] + s.P.mass[1] * s.P.v[1];
  CHECK(p.norm() < 1e-12 * m);
}

TEST_CASE("critical time step of a disc pair follows sqrt(m / (kn + ks)) times the safety factor") {
  engine::simulation<2, lm2> s;
  const double kn = 4e9, r = 5e-4;
  setup_elastic(s, kn);
  s.add_particle(vec<2>(0.0, 0.0), r);
  s.add_particle(vec<2>(2.0 * r - 1e-7, 0.0), r);
  s.settings.dt_safety = 0.8;
  s.prepare();
  s.rebuild();
  const double m = s.P.mass[0], inertia = s.P.inertia[0];
  const double ks = kn / 2.0;
  const double tran = std::sqrt(m / (kn + ks));
  const double rot = std::sqrt(inertia / (ks * r * r));  // branch ~ r
  CHECK(s.dt() == doctest::Approx(0.8 * std::min(tran, rot)).epsilon(1e-6));
}

TEST_CASE("local damping removes the fraction 0.7 of the unbalanced force per DOF") {
  // A disc pushed by a constant external force F from rest: with v > 0 the damped
  // acceleration is (1 - 0.7) F / m.
  engine::simulation<2, lm2> s;
  setup_elastic(s, 1e8);
  s.settings.local_damping = 0.7;
  s.add_particle(vec<2>(0.0, 0.0), 1e-3);
  s.P.f_ext[0] = vec<2>(2.0, 0.0);
  s.P.v[0] = vec<2>(1e-3, 0.0);
  s.settings.dt_fixed = 1e-6;
  s.prepare();
  s.step();  // first step: acc from the previous force (0), then the damped acc
  const double m = s.P.mass[0];
  const double v1 = s.P.v[0].x();
  s.step();
  const double a = (s.P.v[0].x() - v1) / 1e-6;
  CHECK(a == doctest::Approx(0.3 * 2.0 / m).epsilon(1e-9));
}
