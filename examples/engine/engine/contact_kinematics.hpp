// engine/contact_kinematics.hpp: the kinematics the engine hands its laws, one definition
// each: grain-grain (the contact loop, new contacts, installation and the time step) and
// grain-wall; and the periodic images they see grains at.
#pragma once

#include "engine/cell_grid.hpp"
#include "engine/particles.hpp"
#include "engine/run_clock.hpp"
#include "engine/walls.hpp"

#include "rptdem/core/kinematics_builders.hpp"

#include <cstdint>
#include <vector>

namespace rptdem::engine {

/// The shift of each periodic image code of a domain, refreshed at every rebuild (the
/// contact loop reads one for every periodic pair).
template <int Dim>
struct image_shifts {
  std::vector<vec<Dim>> table;

  void refresh(const domain<Dim>& dom) {
    table.resize(Dim == 2 ? 9 : 27);
    for (std::size_t c = 0; c < table.size(); ++c) table[c] = dom.shift(static_cast<std::uint8_t>(c));
  }
  vec<Dim> of(std::uint8_t image, const domain<Dim>& dom) const {
    if (image == domain<Dim>::no_shift) return vec<Dim>::Zero();
    return table.size() > image ? table[image] : dom.shift(image);
  }
};

/// The image code under which grain j is nearest to grain i (minimum image convention).
template <int Dim>
std::uint8_t nearest_image(const domain<Dim>& dom, const vec<Dim>& xi, const vec<Dim>& xj) {
  if (!dom.any_periodic()) return domain<Dim>::no_shift;
  int code = 0, stride = 1;
  for (int a = 0; a < Dim; ++a) {
    int o = 0;
    if (dom.periodic[static_cast<std::size_t>(a)]) {
      const double l = dom.hi[a] - dom.lo[a];
      const double d = xj[a] - xi[a];
      if (d > 0.5 * l) o = -1;
      else if (d < -0.5 * l) o = 1;
    }
    code += (o + 1) * stride;
    stride *= 3;
  }
  return static_cast<std::uint8_t>(code);
}

/// Kinematics of grains i (piece 1) and j (piece 2) with j seen at xj (its image).
template <int Dim>
contact_kinematics<Dim> grain_pair(const particles<Dim>& P, std::uint32_t i, std::uint32_t j,
                                   const vec<Dim>& xj, const run_clock& clock) {
  ball<Dim> b1{P.x[i], P.v[i], P.w[i], P.r[i], P.mass[i]};
  ball<Dim> b2{xj, P.v[j], P.w[j], P.r[j], P.mass[j]};
  contact_kinematics<Dim> kin = ball_ball<Dim>(b1, b2, clock.dt(), clock.t_mech());
  kin.kappa = clock.kappa();
  return kin;
}

/// Mid-gap point between grains i and j (j seen at xj) [m].
template <int Dim>
vec<Dim> pair_point(const particles<Dim>& P, std::uint32_t i, std::uint32_t j, const vec<Dim>& xj) {
  const vec<Dim> d = xj - P.x[i];
  const double dist = d.norm();
  const vec<Dim> nn = dist > 0.0 ? vec<Dim>(d / dist) : vec<Dim>(vec<Dim>::UnitX());
  const double gap = dist - P.r[i] - P.r[j];
  return P.x[i] + (P.r[i] + 0.5 * gap) * nn;
}

/// Kinematics of grain i (piece 1) against wall w (piece 2) moving at wall_velocity.
template <int Dim>
contact_kinematics<Dim> grain_wall(const particles<Dim>& P, std::uint32_t i, const wall<Dim>& w,
                                   const vec<Dim>& wall_velocity, const run_clock& clock) {
  double s;
  vec<Dim> foot;
  w.project(P.x[i], s, foot);
  contact_kinematics<Dim> kin;
  kin.normal = -w.normal;  // from the ball to the wall
  kin.gap = s - P.r[i];
  kin.point = P.x[i] + (P.r[i] + 0.5 * kin.gap) * kin.normal;
  kin.branch1 = kin.point - P.x[i];
  kin.branch2 = kin.point - foot;
  kin.velocity = wall_velocity - (P.v[i] + spin_cross<Dim>(P.w[i], kin.branch1));
  kin.spin1 = P.w[i];
  kin.spin2 = zero_spin<Dim>();
  kin.radius = P.r[i];
  kin.length = P.r[i];
  kin.mass = P.mass[i];
  kin.dt = clock.dt();
  kin.kappa = clock.kappa();
  kin.time = clock.t_mech();
  return kin;
}

}  // namespace rptdem::engine
