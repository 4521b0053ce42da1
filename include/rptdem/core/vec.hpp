// rptdem/core/vec.hpp: vector types used at the kernel level.
// Eigen fixed-size vectors for arithmetic; std::array for state a host stores (Eigen's
// types are not trivially copyable, so a host could not memcpy them into raw history).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <type_traits>

namespace rptdem {

/// A position, force or displacement in Dim dimensions [SI units of the quantity].
template <int Dim>
using vec = Eigen::Matrix<double, Dim, 1>;

/// Angular quantities (spin, moment, rotation): a scalar about z in 2D, a vector in 3D.
template <int Dim>
using angular = std::conditional_t<Dim == 2, double, Eigen::Vector3d>;

/// Trivially copyable storage for a vector kept in a law's state.
template <int Dim>
using packed = std::array<double, Dim>;

template <int Dim>
inline vec<Dim> unpack(const packed<Dim>& a) {
  vec<Dim> v;
  for (int i = 0; i < Dim; ++i) v[i] = a[static_cast<std::size_t>(i)];
  return v;
}

template <int Dim>
inline packed<Dim> pack(const vec<Dim>& v) {
  packed<Dim> a{};
  for (int i = 0; i < Dim; ++i) a[static_cast<std::size_t>(i)] = v[i];
  return a;
}

/// z-component of the 2D cross product r x f (the moment of f about the origin).
inline double cross2(const vec<2>& r, const vec<2>& f) { return r.x() * f.y() - r.y() * f.x(); }

/// Moment of a force f applied at lever arm r: scalar in 2D, vector in 3D.
template <int Dim>
inline angular<Dim> moment_of(const vec<Dim>& r, const vec<Dim>& f) {
  if constexpr (Dim == 2) {
    return cross2(r, f);
  } else {
    return r.cross(f);
  }
}

/// omega x r for a spin omega (2D: scalar about z).
template <int Dim>
inline vec<Dim> spin_cross(const angular<Dim>& w, const vec<Dim>& r) {
  if constexpr (Dim == 2) {
    return vec<2>(-w * r.y(), w * r.x());
  } else {
    return w.cross(r);
  }
}

/// In-plane tangent of a 2D contact, t = z x n.
inline vec<2> tangent2(const vec<2>& n) { return vec<2>(-n.y(), n.x()); }

template <int Dim>
inline angular<Dim> zero_spin() {
  if constexpr (Dim == 2) {
    return 0.0;
  } else {
    return Eigen::Vector3d::Zero();
  }
}

}  // namespace rptdem
