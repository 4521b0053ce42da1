// engine/measure.hpp: measurements of theory §5.5-5.6 beyond the walls' own stresses:
// measurement regions (circle / sphere: stress tensor sigma_ij = (1/V) sum F_c,i L_c,j over
// contacts whose point lies inside, compression positive; porosity from exact grain-region
// intersection volumes; coordination number; homogeneous strain from grain displacements),
// gauge particles, crack counts.
#pragma once

#include "engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace rptdem::engine {

/// Area (2D, times 1 m) or volume (3D) of the intersection of a grain of radius r with a
/// region of radius R whose centres are d apart (lens formulas) [m^3].
template <int Dim>
inline double intersection_measure(double r, double R, double d) {
  if (d >= r + R) return 0.0;
  const double rs = std::min(r, R), rl = std::max(r, R);
  if (d <= rl - rs) {  // the smaller one lies inside the larger one
    return Dim == 2 ? pi * rs * rs * thickness_2d : 4.0 / 3.0 * pi * rs * rs * rs;
  }
  if constexpr (Dim == 2) {
    const double a = r * r * std::acos((d * d + r * r - R * R) / (2.0 * d * r));
    const double b = R * R * std::acos((d * d + R * R - r * r) / (2.0 * d * R));
    const double c = 0.5 * std::sqrt((-d + r + R) * (d + r - R) * (d - r + R) * (d + r + R));
    return (a + b - c) * thickness_2d;
  } else {
    const double s = r + R - d;
    return pi * s * s * (d * d + 2.0 * d * (r + R) - 3.0 * (r - R) * (r - R)) / (12.0 * d);
  }
}

template <int Dim>
struct region_result {
  Eigen::Matrix<double, Dim, Dim> stress = Eigen::Matrix<double, Dim, Dim>::Zero();  ///< [Pa]
  double porosity = 0.0;      ///< 1 - solid / region measure [-]
  double coordination = 0.0;  ///< mean active contacts per grain centred inside [-]
  std::size_t grains = 0;
};

/// A measurement circle (2D) or sphere (3D).
template <class Sim>
region_result<Sim::dim> measure_region(const Sim& s, const vec<Sim::dim>& centre, double radius) {
  constexpr int Dim = Sim::dim;
  region_result<Dim> out;
  const double vol = Dim == 2 ? pi * radius * radius * thickness_2d
                              : 4.0 / 3.0 * pi * radius * radius * radius;
  std::vector<std::uint32_t> z(s.P.size(), 0);
  const auto contacts = s.contacts();
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    if (!contacts[c].active) continue;
    ++z[contacts[c].i];
    ++z[contacts[c].j];
    if ((s.contact_point(c) - centre).norm() > radius) continue;
    out.stress += s.contact_force(c) * s.branch(c).transpose();
  }
  for (const auto& k : s.wall_contacts())
    if (k.active) ++z[k.ball];
  // F_c on piece 2 points along L_c = x2 - x1 in compression: the sum is compression positive.
  out.stress /= vol;
  double solid = 0.0;
  std::size_t zsum = 0;
  for (std::size_t i = 0; i < s.P.size(); ++i) {
    const double d = (s.P.x[i] - centre).norm();
    solid += intersection_measure<Dim>(s.P.r[i], radius, d);
    if (d <= radius) {
      ++out.grains;
      zsum += z[i];
    }
  }
  out.porosity = 1.0 - solid / vol;
  out.coordination = out.grains ? static_cast<double>(zsum) / static_cast<double>(out.grains) : 0.0;
  return out;
}

/// Homogeneous strain of a region from grain motion (theory §5.5: least-squares
/// displacement gradient of the grains inside, here on displacements since a reference
/// state rather than integrated velocities): fits u_i = G (x0_i - mean x0) + mean u over the
/// grains whose reference centre lies within `radius` of `centre`, and returns
/// eps = -(G + G^T) / 2, compression positive. x0[i] is grain i's reference position (same
/// indexing: valid while no grain is removed). Unlike wall positions, this is blind to
/// platen seating and to lightly servo-held side walls lagging the sample.
template <class Sim>
Eigen::Matrix<double, Sim::dim, Sim::dim> region_strain(const Sim& s, const std::vector<vec<Sim::dim>>& x0,
                                                       const vec<Sim::dim>& centre, double radius) {
  constexpr int Dim = Sim::dim;
  using mat = Eigen::Matrix<double, Dim, Dim>;
  vec<Dim> mx = vec<Dim>::Zero(), mu = vec<Dim>::Zero();
  std::size_t n = 0;
  const std::size_t count = std::min(x0.size(), s.P.size());
  for (std::size_t i = 0; i < count; ++i)
    if ((x0[i] - centre).norm() <= radius) {
      mx += x0[i];
      mu += s.P.x[i] - x0[i];
      ++n;
    }
  if (n < static_cast<std::size_t>(Dim) + 1) return mat::Constant(std::nan(""));
  mx /= static_cast<double>(n);
  mu /= static_cast<double>(n);
  mat sxx = mat::Zero(), sux = mat::Zero();
  for (std::size_t i = 0; i < count; ++i)
    if ((x0[i] - centre).norm() <= radius) {
      const vec<Dim> dx = x0[i] - mx, du = s.P.x[i] - x0[i] - mu;
      sxx += dx * dx.transpose();
      sux += du * dx.transpose();
    }
  const mat g = sux * sxx.inverse();
  return -0.5 * (g + g.transpose());
}

/// Gauge particles: tagged grains whose reference positions are kept (theory §5.5).
template <int Dim>
struct gauges {
  std::vector<std::uint64_t> ids;   ///< stable particle ids
  std::vector<vec<Dim>> x0;         ///< reference positions [m]

  /// Tags the grain nearest to x (by stable id) and stores its position.
  template <class Sim>
  std::size_t add_nearest(Sim& s, const vec<Dim>& x) {
    std::size_t best = 0;
    double bd = 1e300;
    for (std::size_t i = 0; i < s.P.size(); ++i) {
      const double d = (s.P.x[i] - x).squaredNorm();
      if (d < bd) { bd = d; best = i; }
    }
    s.P.flags[best] |= pf_gauge;
    ids.push_back(s.P.id[best]);
    x0.push_back(s.P.x[best]);
    return ids.size() - 1;
  }
  /// Current position of gauge g (grains may have been removed, so look up by id).
  template <class Sim>
  vec<Dim> position(const Sim& s, std::size_t g) const {
    for (std::size_t i = 0; i < s.P.size(); ++i)
      if (s.P.id[i] == ids[g]) return s.P.x[i];
    return x0[g];
  }
  /// Strain between gauges a and b, compression positive: (d0 - d) / d0.
  template <class Sim>
  double strain(const Sim& s, std::size_t a, std::size_t b) const {
    const double d0 = (x0[b] - x0[a]).norm();
    return (d0 - (position(s, b) - position(s, a)).norm()) / d0;
  }
  /// Radial displacement of gauge g about a centre (outward positive) [m].
  template <class Sim>
  double radial_displacement(const Sim& s, std::size_t g, const vec<Dim>& centre) const {
    return (position(s, g) - centre).norm() - (x0[g] - centre).norm();
  }
};

/// Damage per grain: share of the bonded elements of its installed bonds that broke.
template <class Sim>
void update_damage(Sim& s) {
  std::vector<int> now(s.P.size(), 0), init(s.P.size(), 0);
  const auto contacts = s.contacts();
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const auto& k = contacts[c];
    const bond_counts b = s.bonds(c);
    now[k.i] += b.now; now[k.j] += b.now;
    init[k.i] += b.installed; init[k.j] += b.installed;
  }
  for (std::size_t i = 0; i < s.P.size(); ++i)
    s.P.damage[i] = init[i] > 0 ? 1.0 - static_cast<double>(now[i]) / init[i] : 0.0;
}

}  // namespace rptdem::engine
