// rptdem/core/shear_frame.hpp: carry a vector that lives in the contact plane (a shear force,
// a flat-joint frame axis) from the old plane to the new one (theory §2.4, 3D only):
// exact tilt (Rodrigues rotation taking n_old to n_new) then twirl about n_new. Both are
// rotations, so magnitudes are preserved; without this step stresses are not objective.
#pragma once

#include "rptdem/core/vec.hpp"

#include <cmath>

namespace rptdem {

/// Rotate v by the smallest rotation that maps unit n_old onto unit n_new.
inline Eigen::Vector3d tilt(const Eigen::Vector3d& v, const Eigen::Vector3d& n_old,
                            const Eigen::Vector3d& n_new) {
  const Eigen::Vector3d a = n_old.cross(n_new);
  const double s = a.norm();        // sin(theta)
  const double c = n_old.dot(n_new);  // cos(theta)
  if (s < 1e-300) {
    if (c >= 0.0) return v;
    // Exact reversal (the pieces swapped sides): any rotation by pi about an axis in the
    // plane is valid; reflect through n so in-plane vectors are kept.
    return v - 2.0 * v.dot(n_old) * n_old;
  }
  const Eigen::Vector3d k = a / s;
  // Rodrigues: v cos + (k x v) sin + k (k.v)(1 - cos)
  return v * c + k.cross(v) * s + k * (k.dot(v) * (1.0 - c));
}

/// Rotate an in-plane vector v about unit n by angle theta (right-handed).
inline Eigen::Vector3d twirl(const Eigen::Vector3d& v, const Eigen::Vector3d& n, double theta) {
  if (theta == 0.0) return v;
  double s, c1;  // sin(theta) and 1 - cos(theta)
  if (std::fabs(theta) < 1e-3) {
    // Per-step twirl angles are tiny: Taylor series, exact to double precision here
    // (next terms theta^7/5040 and theta^6/720), and far cheaper than sin/cos.
    const double t2 = theta * theta;
    s = theta * (1.0 - t2 / 6.0 * (1.0 - t2 / 20.0));
    c1 = 0.5 * t2 * (1.0 - t2 / 12.0);
  } else {
    s = std::sin(theta);
    c1 = 1.0 - std::cos(theta);
  }
  return v * (1.0 - c1) + n.cross(v) * s + n * (n.dot(v) * c1);
}

/// Full update of an in-plane vector for one step: tilt, twirl by 0.5 (w1 + w2).n dt, then
/// remove the round-off drift out of the plane while keeping the magnitude.
inline Eigen::Vector3d carry_in_plane(const Eigen::Vector3d& v, const Eigen::Vector3d& n_old,
                                      const Eigen::Vector3d& n_new, const Eigen::Vector3d& w1,
                                      const Eigen::Vector3d& w2, double dt) {
  const double mag = v.norm();
  if (mag == 0.0) return v;
  Eigen::Vector3d r = tilt(v, n_old, n_new);
  r = twirl(r, n_new, 0.5 * (w1 + w2).dot(n_new) * dt);
  r -= r.dot(n_new) * n_new;
  const double m2 = r.norm();
  return m2 > 0.0 ? Eigen::Vector3d(r * (mag / m2)) : r;
}

}  // namespace rptdem
