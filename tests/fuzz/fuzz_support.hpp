// Random parameters and kinematics for the law fuzz test: every value inside the ranges of
// rptdem/core/bounds.hpp, often near their ends (log-uniform magnitudes, endpoints on
// purpose), so that what validate() and check_kinematics() accept is what is exercised.
#pragma once

#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/contact/linear.hpp"
#include "rptdem/core/bounds.hpp"
#include "rptdem/core/kinematics_check.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>

namespace rptdem::fuzz {

/// The scale of the run: RPTDEM_FUZZ_SCALE (default 1) multiplies the contacts per law.
inline int scale() {
  const char* s = std::getenv("RPTDEM_FUZZ_SCALE");
  const long v = s ? std::strtol(s, nullptr, 10) : 1;
  return v >= 1 && v <= 1000000 ? static_cast<int>(v) : 1;
}

/// The seed: RPTDEM_FUZZ_SEED (default 1), so that a failure can be replayed.
inline std::uint64_t seed() {
  const char* s = std::getenv("RPTDEM_FUZZ_SEED");
  return s ? std::strtoull(s, nullptr, 10) : 1;
}

struct source {
  std::mt19937_64 gen;
  explicit source(std::uint64_t s) : gen(s) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen); }
  /// Log-uniform in [lo, hi] (both > 0), the ends themselves 1 time in 20 each.
  double magnitude(double lo, double hi) {
    const double u = uniform(0.0, 1.0);
    if (u < 0.05) return lo;
    if (u > 0.95) return hi;
    return std::exp(uniform(std::log(lo), std::log(hi)));
  }
  /// 0 sometimes, else magnitude(lo, hi).
  double maybe_zero(double lo, double hi, double p_zero = 0.2) {
    return chance(p_zero) ? 0.0 : magnitude(lo, hi);
  }
  double sign() { return chance(0.5) ? 1.0 : -1.0; }
  template <int Dim>
  vec<Dim> direction() {
    vec<Dim> v;
    do {
      for (int d = 0; d < Dim; ++d) v[d] = uniform(-1.0, 1.0);
    } while (!(v.norm() > 0.1));
    return v.normalized();
  }
};

/// RPT parameters over their whole range (both rate laws read the same fields).
inline rpt_params random_rpt(source& r) {
  rpt_params p;
  p.alpha = r.magnitude(1e-30, bounds::rate_max);
  p.beta = r.magnitude(1e-6, 1e6);
  if (r.chance(0.05)) p.beta = bounds::sensitivity_max;
  p.variant = static_cast<coupling>(r.integer(0, coupling_count - 1));
  p.fn_min = r.maybe_zero(1e-30, 1e3, 0.7);
  p.m_cut = r.chance(0.5) ? -1.0 : r.uniform(0.0, 10.0);
  p.mu_floor = r.chance(0.5) ? 0.0 : r.uniform(0.0, 1.0);
  return p;
}

template <class Law>
void set_rpt(typename Law::params& p, source& r) {
  if constexpr (Law::kinetics::enabled) p.rpt = random_rpt(r);
}

/// A friction coefficient: mostly rock-like, sometimes 0 or the bound.
inline double random_mu(source& r) {
  const double u = r.uniform(0.0, 1.0);
  if (u < 0.1) return 0.0;
  if (u < 0.15) return bounds::coefficient_max;
  return r.uniform(0.0, 1.5);
}

/// The two ways a law's stiffness is set: emod and kratio, or kn and ks in [lo, hi].
template <class P>
void random_stiffness(P& p, source& r, double lo, double hi) {
  if (r.chance(0.5)) {
    p.emod = r.magnitude(bounds::modulus_min, bounds::modulus_max);
    p.kratio = r.magnitude(bounds::ratio_min, bounds::ratio_max);
  } else {
    p.kn = r.magnitude(lo, hi);
    p.ks = r.magnitude(lo, hi);
  }
}

template <int Dim, class K>
typename linear_model<Dim, K>::params random_params(source& r, const linear_model<Dim, K>*) {
  typename linear_model<Dim, K>::params p;
  using namespace bounds;
  random_stiffness(p, r, stiffness_min, stiffness_max);
  p.mu = random_mu(r);
  p.gr = r.chance(0.7) ? 0.0 : r.sign() * r.magnitude(1e-12, length_max);
  p.mode = static_cast<lin_mode>(r.integer(0, 1));
  p.beta_n = r.maybe_zero(1e-3, coefficient_max, 0.5);
  p.beta_s = r.maybe_zero(1e-3, coefficient_max, 0.5);
  p.dp_mode = static_cast<dashpot_mode>(r.integer(0, 3));
  set_rpt<linear_model<Dim, K>>(p, r);
  return p;
}

template <int Dim, int Nr, int Na, class K>
typename flat_joint_model<Dim, Nr, Na, K>::params random_params(
    source& r, const flat_joint_model<Dim, Nr, Na, K>*) {
  typename flat_joint_model<Dim, Nr, Na, K>::params p;
  using namespace bounds;
  random_stiffness(p, r, area_stiffness_min, area_stiffness_max);
  if (r.chance(0.3)) {
    p.radius = r.magnitude(length_min, length_max);
  } else {
    p.rmul = r.chance(0.5) ? 1.0 : r.magnitude(ratio_min, ratio_max);
  }
  p.sigma_c = r.maybe_zero(1e-3, stress_max);
  p.coh = r.maybe_zero(1e-3, stress_max);
  p.phi_deg = r.chance(0.1) ? 89.999 : r.uniform(0.0, 60.0);
  p.mu = random_mu(r);
  p.coh_res = r.maybe_zero(1e-3, stress_max, 0.5);
  p.res_mode = static_cast<fj_residual>(r.integer(0, fj_residual_count - 1));
  p.g_open = r.maybe_zero(1e-12, length_max);
  p.g_install = r.maybe_zero(1e-12, length_max);
  p.quad_points = r.chance(0.3) ? 8 : r.integer(0, fj_max_quad_points);
  p.scope = static_cast<rpt_scope>(r.integer(0, rpt_scope_count - 1));
  set_rpt<flat_joint_model<Dim, Nr, Na, K>>(p, r);
  return p;
}

/// The kinematics of one contact over its steps: a length scale, a time step and motion
/// magnitudes drawn once, the motion itself drawn every step, all within the bounds.
template <int Dim>
struct motion {
  double radius, length, dt, gap_scale, v_max, w_max, mass, kappa;
  vec<Dim> normal, point;

  explicit motion(source& r) {
    using namespace bounds;
    radius = r.magnitude(length_min, length_max);
    length = std::min(length_max, radius * r.uniform(1.0, 2.0));
    dt = r.magnitude(1e-15, dt_max);
    gap_scale = radius * r.magnitude(1e-12, 1.0);
    v_max = std::min(speed_max, length_max / dt) * r.magnitude(1e-12, 1.0);
    w_max = std::min(spin_max, rotation_max / dt) * r.magnitude(1e-12, 1.0);
    mass = r.maybe_zero(1e-30, mass_max);
    kappa = r.chance(0.2) ? 0.0 : r.magnitude(1e-6, kappa_max);
    normal = r.direction<Dim>();
    point = r.direction<Dim>() * r.uniform(0.0, position_max);
  }

  contact_kinematics<Dim> step(source& r, double time) {
    using namespace bounds;
    contact_kinematics<Dim> k;
    if (r.chance(0.1)) {  // the normal turns a little now and then (3D: the frames rotate)
      vec<Dim> d = r.direction<Dim>() * r.uniform(0.0, 0.1);
      normal = (normal + d).normalized();
    }
    k.normal = normal;
    k.gap = r.uniform(-1.0, 0.3) * gap_scale;
    if (r.chance(0.02)) k.gap = r.sign() * length_max;
    k.point = point;
    const double half = std::min(length_max, radius + 0.5 * k.gap);
    k.branch1 = half * normal;
    k.branch2 = -half * normal;
    if (!(k.branch1.norm() <= length_max)) k.branch1 = k.branch2 = vec<Dim>::Zero();
    k.velocity = r.direction<Dim>() * (v_max * r.uniform(0.0, 1.0));
    if constexpr (Dim == 2) {
      k.spin1 = r.uniform(-1.0, 1.0) * w_max;
      k.spin2 = r.uniform(-1.0, 1.0) * w_max;
    } else {
      k.spin1 = r.direction<3>() * (w_max * r.uniform(0.0, 1.0));
      k.spin2 = r.direction<3>() * (w_max * r.uniform(0.0, 1.0));
    }
    k.radius = radius;
    k.length = length;
    k.mass = mass;
    k.dt = dt;
    k.kappa = kappa;
    k.time = time;
    return k;
  }
};

}  // namespace rptdem::fuzz
