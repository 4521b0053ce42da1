// Direct shear creep test split box (theory §5.4, 6(b)) built from the engine's public
// pieces only: bounded walls, rigid wall groups and per-axis servos. The lower half is one
// fixed group, the upper half one rigid group moved by a shear-stress servo on x, the top
// platen its own group holding sigma_n = 1.4 MPa on y (constant normal load).
#include <doctest/doctest.h>

#include "engine/genesis.hpp"
#include "rptdem/contact/linear.hpp"
#include "rptdem/kinetics/presets.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace rptdem;
using lm2 = linear_model<2>;
using sim2 = engine::simulation<2, lm2>;

namespace {

// Bounds a 2D wall to the heights [y_lo, y_hi] of the lab frame; its extent is measured
// along t1 from the origin, and t1 points up or down depending on the normal.
void bound_in_y(engine::wall<2>& w, double y_lo, double y_hi) {
  const double a = (y_lo - w.origin.y()) * w.t1.y();
  const double b = (y_hi - w.origin.y()) * w.t1.y();
  w.lo1 = std::min(a, b);  // infinite bounds stay infinite (t1.y = +-1 for side walls)
  w.hi1 = std::max(a, b);
}

struct split_box {
  std::uint32_t lower = 0, upper = 0, platen = 0;  // wall groups
  std::vector<std::uint32_t> lower_walls, upper_walls;
  std::uint32_t platen_wall = 0;
  double length = 0.0;  // L: shear plane length (2D area L x 1 m) [m]
  double y_plane = 0.0; // height of the shear plane [m]
};

// Turns the genesis box into a split box: the side walls are cut at mid-height; their lower
// parts and the bottom form the fixed lower half, two new bounded walls above the shear plane
// form the upper half, the top face stays the platen.
split_box make_split(sim2& s, const engine::box<2>& b) {
  split_box sb;
  sb.length = b.size(s)[0];
  const double y_plane = 0.5 * (s.walls()[b.wall[2]].origin.y() + s.walls()[b.wall[3]].origin.y());
  sb.y_plane = y_plane;
  const double inf = engine::unbounded;
  for (auto& g : s.groups())
    for (auto& a : g.axis) a.mode = engine::drive::fixed;  // the genesis servos end here
  sb.lower = b.group[2];
  sb.platen = b.group[3];
  sb.upper = s.add_group("upper half");
  sb.platen_wall = b.wall[3];
  for (int f : {0, 1}) {
    auto& w = s.walls()[b.wall[f]];
    w.group = sb.lower;
    bound_in_y(w, -inf, y_plane);
    sb.lower_walls.push_back(b.wall[f]);
    auto u = engine::make_wall<2>(w.origin, w.normal, f == 0 ? "upper x-" : "upper x+", sb.upper);
    bound_in_y(u, y_plane, inf);
    sb.upper_walls.push_back(s.add_wall(u));
  }
  s.walls()[b.wall[2]].group = sb.lower;
  sb.lower_walls.push_back(b.wall[2]);
  s.invalidate();
  return sb;
}

}  // namespace

TEST_CASE("split box: normal and shear servos hold sigma_n and tau, the upper half moves rigidly") {
  sim2 s;
  auto& p = std::get<0>(s.params);
  p.emod = 1e9;
  p.kratio = 2.0;
  p.mu = 0.6;
  p.rpt = presets::slate();  // RPT on: the hold is a creep stage
  s.wall_params = p;
  s.wall_params.mu = 0.0;  // frictionless box walls (6(b))
  s.settings.density = 2500.0;

  const double sigma_n = 1.4e6;  // constant normal load of the DSCT (6(b)) [Pa]
  engine::genesis_spec<2> g;
  g.size = vec<2>(5e-3, 4e-3);
  g.r_min = 1e-4;
  g.r_max = 1.5e-4;
  g.porosity = 0.18;
  g.seed = 5;
  g.grow_steps = 3000;
  g.sigma0 = sigma_n;
  g.settle_max = 60000;
  engine::box<2> b;
  const auto rep = engine::radius_expansion(s, g, b);
  REQUIRE(rep.static_reached);
  MESSAGE("grains " << rep.grains << ", porosity " << rep.porosity << ", genesis steps " << rep.steps);

  const split_box sb = make_split(s, b);
  const double L = sb.length;
  MESSAGE("split box L = " << L << " m, shear plane at y = " << sb.y_plane << " m");
  // Shear target well below the strength of a mu = 0.6 disc packing (tau/sigma_n ~ 0.4-0.5),
  // so the hold is a creep stage, not a failure.
  const double tau = 0.25 * sigma_n;

  std::vector<vec<2>> origin0;
  for (const auto& w : s.walls()) origin0.push_back(w.origin);
  const vec<2> upper_disp0 = s.groups()[sb.upper].displacement;
  const vec<2> lower_disp0 = s.groups()[sb.lower].displacement;  // genesis moved this face
  const std::vector<vec<2>> x0 = s.P.x;  // no grains are removed: indices stay valid

  auto normal_servo = [&](double ramp) {
    engine::axis_setting a;
    a.group = sb.platen;
    a.axis = 1;
    a.target = sigma_n;
    a.area = L * thickness_2d;
    a.sign = -1.0;  // moving down compresses
    a.ramp_fraction = ramp;
    return a;
  };
  auto shear_servo = [&](double ramp) {
    engine::axis_setting a;
    a.group = sb.upper;
    a.axis = 0;
    a.target = tau;
    a.area = L * thickness_2d;  // shear plane L x t
    a.sign = 1.0;  // the upper half is pushed along +x
    a.ramp_fraction = ramp;
    return a;
  };
  // Stress the sample opposes: platen pushed up (-F_y), upper half pushed back (-F_x).
  auto sigma_meas = [&](const sim2& sim) { return sim.groups()[sb.platen].force.y() / (L * thickness_2d); };
  auto tau_meas = [&](const sim2& sim) { return -sim.groups()[sb.upper].force.x() / (L * thickness_2d); };

  engine::protocol<sim2> pr;
  engine::stage<sim2> ramp;
  ramp.name = "shear ramp";
  ramp.steps = 8000;
  ramp.axes = {normal_servo(0.0), shear_servo(0.5)};
  pr.stages.push_back(ramp);
  engine::stage<sim2> hold;
  hold.name = "creep hold";
  hold.steps = 8000;
  hold.axes = {normal_servo(0.0), shear_servo(0.0)};
  pr.stages.push_back(hold);

  pr.run_stage(s);
  REQUIRE(!pr.done());
  const double dh_start = s.groups()[sb.upper].displacement.x() - upper_disp0.x();
  double worst_n = 0.0, worst_t = 0.0, dh_min = 1e300;
  while (!pr.done()) {
    pr.advance(s);
    worst_n = std::max(worst_n, std::fabs(sigma_meas(s) / sigma_n - 1.0));
    worst_t = std::max(worst_t, std::fabs(tau_meas(s) / tau - 1.0));
    dh_min = std::min(dh_min, s.groups()[sb.upper].displacement.x() - upper_disp0.x());
  }
  const double dh_end = s.groups()[sb.upper].displacement.x() - upper_disp0.x();

  // (a), (b): both servos hold their targets within 1 % over the whole hold.
  CHECK(worst_n < 1e-2);
  CHECK(worst_t < 1e-2);
  // (c) rigid upper half: its walls moved by the group's displacement, all the same;
  // the lower half did not move at all.
  const vec<2> du = s.groups()[sb.upper].displacement - upper_disp0;
  for (auto w : sb.upper_walls) {
    const vec<2> d = s.walls()[w].origin - origin0[w];
    CHECK(std::fabs(d.x() - du.x()) <= 1e-9 * std::fabs(du.x()) + 1e-18);
    CHECK(d.y() == 0.0);
  }
  for (auto w : sb.lower_walls) CHECK((s.walls()[w].origin - origin0[w]).norm() == 0.0);
  CHECK((s.groups()[sb.lower].displacement - lower_disp0).norm() == 0.0);
  // Quasi-static equilibrium of the whole sample (frictionless walls): the lower half carries
  // the same shear force back, the platen takes no shear, the bottom carries the normal load.
  const vec<2> f_lo = s.groups()[sb.lower].force, f_up = s.groups()[sb.upper].force;
  const vec<2> f_pl = s.groups()[sb.platen].force;
  CHECK(f_lo.x() == doctest::Approx(-f_up.x()).epsilon(1e-2));
  CHECK(f_pl.x() == 0.0);
  CHECK(-f_lo.y() == doctest::Approx(f_pl.y()).epsilon(1e-2));
  CHECK(f_up.y() == 0.0);
  // The box really is split: side-wall contacts of each half lie on its side of the shear
  // plane, and the grains above the plane follow the upper half more than those below.
  std::size_t up_contacts = 0, wrong_side = 0;
  for (const auto& k : s.wall_contacts()) {
    if (!k.active) continue;
    const bool up = std::find(sb.upper_walls.begin(), sb.upper_walls.end(), k.wall) != sb.upper_walls.end();
    const bool side_lo = k.wall == sb.lower_walls[0] || k.wall == sb.lower_walls[1];
    if (up && s.P.x[k.ball].y() < sb.y_plane) ++wrong_side;
    if (side_lo && s.P.x[k.ball].y() > sb.y_plane) ++wrong_side;
    up_contacts += up ? 1 : 0;
  }
  CHECK(up_contacts > 0);
  CHECK(wrong_side == 0);
  double ux_up = 0.0, ux_lo = 0.0;
  std::size_t n_up = 0, n_lo = 0;
  for (std::size_t i = 0; i < x0.size(); ++i) {
    const double ux = s.P.x[i].x() - x0[i].x();
    if (x0[i].y() > sb.y_plane) { ux_up += ux; ++n_up; }
    else { ux_lo += ux; ++n_lo; }
  }
  ux_up /= static_cast<double>(n_up);
  ux_lo /= static_cast<double>(n_lo);
  CHECK(ux_up > ux_lo);
  MESSAGE("mean grain u_x above the plane " << ux_up << " m, below " << ux_lo << " m; F_up "
          << f_up.transpose() << " N, F_lo " << f_lo.transpose() << " N, F_platen "
          << f_pl.transpose() << " N; dt " << s.dt() << " s, t_rpt " << s.t_rpt() << " s");
  // (d) shear displacement along the applied shear: positive after loading, never negative
  // during the hold, and creep under constant stress does not reverse it.
  CHECK(dh_start > 0.0);
  CHECK(dh_min >= 0.0);
  CHECK(dh_end >= dh_start);
  MESSAGE("sigma_n dev " << worst_n << ", tau dev " << worst_t << ", delta_h start " << dh_start
                         << " m, end " << dh_end << " m, gamma = " << dh_end / L
                         << ", platen dy " << (s.walls()[sb.platen_wall].origin - origin0[sb.platen_wall]).y());
}
