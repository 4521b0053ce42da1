// engine/particles.hpp: the grains as a structure of arrays (docs/engine.md). Discs of unit
// thickness in 2D, spheres in 3D. Index order is the deterministic order of every loop.
#pragma once

#include "rptdem/core/kinematics.hpp"
#include "rptdem/core/vec.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rptdem::engine {

inline constexpr double pi = 3.14159265358979323846;

/// Flags per particle.
enum particle_flag : std::uint8_t {
  pf_none = 0,
  pf_fixed = 1u << 0,  ///< never moved by the integrator
  pf_gauge = 1u << 1,  ///< a gauge particle (positions recorded)
};

/// Mass [kg] and moment of inertia [kg m^2] of a grain of radius r [m] and density rho
/// [kg/m^3]: a disc of thickness 1 m in 2D, a sphere in 3D.
template <int Dim>
inline double grain_mass(double r, double rho) {
  if constexpr (Dim == 2) return rho * pi * r * r * thickness_2d;
  else return rho * 4.0 / 3.0 * pi * r * r * r;
}
template <int Dim>
inline double grain_inertia(double r, double mass) {
  return (Dim == 2 ? 0.5 : 0.4) * mass * r * r;
}

template <int Dim>
struct particles {
  using vec_t = vec<Dim>;
  using ang_t = angular<Dim>;

  std::vector<vec_t> x;        ///< centre [m]
  std::vector<vec_t> v;        ///< velocity [m/s]
  std::vector<ang_t> w;        ///< spin [rad/s]
  std::vector<vec_t> f;        ///< unbalanced force of the last step (no damping) [N]
  std::vector<ang_t> m;        ///< unbalanced moment of the last step [N m]
  std::vector<vec_t> acc;      ///< damped acceleration used by both half kicks [m/s^2]
  std::vector<ang_t> wacc;     ///< damped angular acceleration [rad/s^2]
  std::vector<vec_t> f_ext;    ///< external force set by the host (e.g. excavation) [N]
  std::vector<double> r;       ///< radius [m]
  std::vector<double> mass;    ///< mass, density scaling included [kg]
  std::vector<double> inertia; ///< moment of inertia, density scaling included [kg m^2]
  std::vector<std::uint64_t> id;  ///< stable identity (survives removals), for hashing
  std::vector<std::uint8_t> flags;
  std::vector<double> damage;  ///< fraction of broken bonded elements around the grain [-]

  std::size_t size() const { return x.size(); }

  void add(const vec_t& pos, double radius, double rho, std::uint64_t ident) {
    x.push_back(pos);
    v.push_back(vec_t::Zero());
    w.push_back(zero_spin<Dim>());
    f.push_back(vec_t::Zero());
    m.push_back(zero_spin<Dim>());
    acc.push_back(vec_t::Zero());
    wacc.push_back(zero_spin<Dim>());
    f_ext.push_back(vec_t::Zero());
    r.push_back(radius);
    const double ms = grain_mass<Dim>(radius, rho);
    mass.push_back(ms);
    inertia.push_back(grain_inertia<Dim>(radius, ms));
    id.push_back(ident);
    flags.push_back(pf_none);
    damage.push_back(0.0);
  }

  /// Set a new radius (genesis by radius expansion), recomputing mass and inertia.
  void set_radius(std::size_t i, double radius, double rho) {
    r[i] = radius;
    mass[i] = grain_mass<Dim>(radius, rho);
    inertia[i] = grain_inertia<Dim>(radius, mass[i]);
  }

  /// Keep the particles with keep[i] != 0, preserving order; returns old -> new index
  /// (or -1 for removed ones). The order is preserved so sorted contact keys stay sorted.
  std::vector<std::int64_t> compact(const std::vector<std::uint8_t>& keep) {
    std::vector<std::int64_t> map(size(), -1);
    std::size_t k = 0;
    for (std::size_t i = 0; i < size(); ++i) {
      if (!keep[i]) continue;
      map[i] = static_cast<std::int64_t>(k);
      if (k != i) {
        x[k] = x[i]; v[k] = v[i]; w[k] = w[i]; f[k] = f[i]; m[k] = m[i];
        acc[k] = acc[i]; wacc[k] = wacc[i]; f_ext[k] = f_ext[i]; r[k] = r[i];
        mass[k] = mass[i]; inertia[k] = inertia[i]; id[k] = id[i]; flags[k] = flags[i];
        damage[k] = damage[i];
      }
      ++k;
    }
    x.resize(k); v.resize(k); w.resize(k); f.resize(k); m.resize(k); acc.resize(k);
    wacc.resize(k); f_ext.resize(k); r.resize(k); mass.resize(k); inertia.resize(k);
    id.resize(k); flags.resize(k); damage.resize(k);
    return map;
  }

  /// The checkpoint fields (engine/checkpoint.hpp), S = particles or const particles.
  template <class S, class A>
  static void fields(S& p, A& a) {
    a.vecs(p.x); a.vecs(p.v); a.vecs(p.w); a.vecs(p.f); a.vecs(p.m);
    a.vecs(p.acc); a.vecs(p.wacc); a.vecs(p.f_ext);
    a(p.r); a(p.mass); a(p.inertia); a(p.id); a(p.flags); a(p.damage);
  }
};

}  // namespace rptdem::engine
