// Shared helpers of the flat-joint tests: a single contact along x with prescribed kinematics.
#pragma once

#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/contact/material.hpp"
#include "rptdem/kinetics/presets.hpp"

#include <algorithm>
#include <cmath>

namespace fjt {

using namespace rptdem;

inline constexpr double pi = 3.14159265358979323846;

inline double rel(double a, double b) {
  return std::fabs(a - b) / std::max(std::fabs(b), 1e-300);
}

/// Interface area and bending moment of inertia from theory §3.2 (t = 1 in 2D).
template <int D>
double area_of(double r) {
  return D == 2 ? 2.0 * r : pi * r * r;
}
template <int D>
double inertia_of(double r) {
  return D == 2 ? (2.0 / 3.0) * r * r * r : 0.25 * pi * r * r * r * r;
}

/// A unit in-plane direction for a contact with normal x.
template <int D>
vec<D> in_plane() {
  vec<D> v = vec<D>::Zero();
  if constexpr (D == 2) {
    v[1] = 1.0;
  } else {
    v[1] = 0.6;
    v[2] = 0.8;
  }
  return v;
}

/// Spin vector (3D) or scalar (2D) of magnitude w about the in-plane axis a (3D) or z (2D).
template <int D>
angular<D> bend_spin(double w) {
  if constexpr (D == 2) {
    return w;
  } else {
    return Eigen::Vector3d(0.0, -0.8, 0.6) * w;  // unit, normal to x and to in_plane()
  }
}

/// Contact of two pieces of radius r along x, touching, at rest.
template <int D>
contact_kinematics<D> kin(double r = 1e-3, double dt = 1e-6) {
  contact_kinematics<D> k;
  k.normal = vec<D>::UnitX();
  k.gap = 0.0;
  k.point = vec<D>::Zero();
  k.branch1 = -r * k.normal;
  k.branch2 = r * k.normal;
  k.radius = r;
  k.length = 2.0 * r;
  k.dt = dt;
  return k;
}

/// Typical rock-like FJ parameters (stiffness per area, strengths in Pa).
template <class Law>
typename Law::params params() {
  typename Law::params p;
  set_material(p, {.sigma_c = 10e6, .coh = 20e6, .phi_deg = 30.0, .mu = 0.5});
  p.kn = 1e13;
  p.ks = 5e12;
  if constexpr (Law::kinetics::enabled) p.rpt = presets::slate();
  return p;
}

template <class R>
bool all_finite(const R& r) {
  bool ok = r.force.allFinite() && std::isfinite(r.fn) && std::isfinite(r.energy.strain) &&
            std::isfinite(r.energy.slip) && std::isfinite(r.energy.creep);
  if constexpr (std::is_same_v<decltype(r.moment1), double>) {
    ok = ok && std::isfinite(r.moment1) && std::isfinite(r.moment2) && std::isfinite(r.moment_c);
  } else {
    ok = ok && r.moment1.allFinite() && r.moment2.allFinite() && r.moment_c.allFinite();
  }
  for (const auto& e : r.next.elem) {
    ok = ok && std::isfinite(e.fn) && std::isfinite(e.mu_c);
    if constexpr (std::is_same_v<decltype(e.fs), double>) {
      ok = ok && std::isfinite(e.fs);
    } else {
      ok = ok && std::isfinite(e.fs[0]) && std::isfinite(e.fs[1]);
    }
  }
  return ok;
}

}  // namespace fjt
