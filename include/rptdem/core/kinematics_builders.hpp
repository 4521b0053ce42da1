// rptdem/core/kinematics_builders.hpp: contact kinematics from two balls, or a ball and a
// wall (theory §2.1). A host may fill contact_kinematics itself; these are the reference.
#pragma once

#include "rptdem/core/kinematics.hpp"

#include <cmath>
#include <limits>

namespace rptdem {

/// The rigid-body state of one ball (disc in 2D) as the host holds it.
template <int Dim>
struct ball {
  vec<Dim> position = vec<Dim>::Zero();  ///< centre [m]
  vec<Dim> velocity = vec<Dim>::Zero();  ///< [m/s]
  angular<Dim> spin = zero_spin<Dim>();     ///< angular velocity [rad/s]
  double radius = 0.0;                   ///< [m]
  double mass = 0.0;                     ///< [kg]
};

namespace detail {
/// The frame and relative motion of ball b (piece 1) against piece 2, whose surface lies r2
/// from its point x2 (a ball centre, or a wall point with r2 = 0), moving with velocity v2 and
/// spin w2: normal, gap, contact point, branch vectors, velocity and spins of k.
template <int Dim>
inline void set_pair_motion(contact_kinematics<Dim>& k, const ball<Dim>& b, const vec<Dim>& x2,
                            double r2, const vec<Dim>& v2, const angular<Dim>& w2) {
  const vec<Dim> d = x2 - b.position;
  const double dist = d.norm();
  k.normal = dist > 0.0 ? vec<Dim>(d / dist) : vec<Dim>(vec<Dim>::UnitX());
  k.gap = dist - b.radius - r2;  // a wall's r2 = 0 leaves dist - b.radius exact
  k.point = b.position + (b.radius + 0.5 * k.gap) * k.normal;
  k.branch1 = k.point - b.position;
  k.branch2 = k.point - x2;
  k.velocity = (v2 + spin_cross<Dim>(w2, k.branch2)) -
               (b.velocity + spin_cross<Dim>(b.spin, k.branch1));
  k.spin1 = b.spin;
  k.spin2 = w2;
}
}  // namespace detail

/// Ball-ball kinematics. The contact point is mid-overlap; coincident centres give an
/// arbitrary but finite normal (x), never a NaN.
template <int Dim>
inline contact_kinematics<Dim> ball_ball(const ball<Dim>& b1, const ball<Dim>& b2, double dt,
                                         double time = 0.0) {
  contact_kinematics<Dim> k;
  detail::set_pair_motion(k, b1, b2.position, b2.radius, b2.velocity, b2.spin);
  k.radius = std::fmin(b1.radius, b2.radius);
  k.length = b1.radius + b2.radius;
  const double msum = b1.mass + b2.mass;
  k.mass = msum > 0.0 ? b1.mass * b2.mass / msum : 0.0;
  k.dt = dt;
  k.time = time;
  return k;
}

/// A wall as seen by one ball: the wall point closest to the ball centre and the wall's
/// velocity there (the host computes both for its wall geometry: plane, segment, facet).
template <int Dim>
struct wall_point {
  vec<Dim> closest = vec<Dim>::Zero();   ///< closest wall point to the ball centre [m]
  vec<Dim> velocity = vec<Dim>::Zero();  ///< wall velocity at that point [m/s]
  angular<Dim> spin = zero_spin<Dim>();     ///< wall angular velocity [rad/s]
};

/// Ball-wall kinematics: piece 1 = ball, piece 2 = wall; n from the ball centre to the
/// closest wall point; branch2 is measured from the closest point (walls have no centre).
template <int Dim>
inline contact_kinematics<Dim> ball_wall(const ball<Dim>& b, const wall_point<Dim>& w,
                                         double dt, double time = 0.0) {
  contact_kinematics<Dim> k;
  detail::set_pair_motion(k, b, w.closest, 0.0, w.velocity, w.spin);
  k.radius = b.radius;
  k.length = b.radius;
  k.mass = b.mass;
  k.dt = dt;
  k.time = time;
  return k;
}

/// Closest point of an infinite plane (3D) or line (2D) through `origin` with unit normal
/// `n` to the point x.
template <int Dim>
inline vec<Dim> closest_on_plane(const vec<Dim>& origin, const vec<Dim>& n, const vec<Dim>& x) {
  return x - (x - origin).dot(n) * n;
}

/// Closest point of the segment [a, b] to x (2D walls of finite length).
template <int Dim>
inline vec<Dim> closest_on_segment(const vec<Dim>& a, const vec<Dim>& b, const vec<Dim>& x) {
  const vec<Dim> ab = b - a;
  const double l2 = ab.squaredNorm();
  if (!(l2 > 0.0)) return a;
  double s = (x - a).dot(ab) / l2;
  s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
  return a + s * ab;
}

}  // namespace rptdem
