// rptdem_lammps_atoms.h: LAMMPS atoms as the library's balls, and force accumulation.
#pragma once

#include "rptdem/core/kinematics_builders.hpp"

#include "atom.h"

namespace rptdem_lammps {

inline rptdem::ball<3> ball_of(const LAMMPS_NS::Atom& a, int i) {
  rptdem::ball<3> b;
  b.position = Eigen::Vector3d(a.x[i][0], a.x[i][1], a.x[i][2]);
  b.velocity = Eigen::Vector3d(a.v[i][0], a.v[i][1], a.v[i][2]);
  b.spin = Eigen::Vector3d(a.omega[i][0], a.omega[i][1], a.omega[i][2]);
  b.radius = a.radius[i];
  b.mass = a.rmass[i];
  return b;
}

inline void add(double* to, const Eigen::Vector3d& v, double sign) {
  to[0] += sign * v[0];
  to[1] += sign * v[1];
  to[2] += sign * v[2];
}

/// Piece 1 = atom i, piece 2 = atom j: the law's force acts on j, i gets the opposite.
/// Forces and torques on j are added only where this rank owns j or newton_pair is on.
template <class Result>
inline void apply(LAMMPS_NS::Atom& a, int i, int j, bool to_j, const Result& r) {
  add(a.f[i], r.force, -1.0);
  add(a.torque[i], r.moment1, 1.0);
  if (to_j) {
    add(a.f[j], r.force, 1.0);
    add(a.torque[j], r.moment2, 1.0);
  }
}

}  // namespace rptdem_lammps
