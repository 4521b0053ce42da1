// rptdem/core/kinematics.hpp: what a host tells a contact law about one contact for one step.
// Conventions (theory §0): n points from piece 1 to piece 2; gap < 0 is overlap; forces a
// law returns act on piece 2 (piece 1 receives the opposite).
#pragma once

#include "rptdem/core/vec.hpp"

namespace rptdem {

template <int Dim>
struct contact_kinematics {
  static_assert(Dim == 2 || Dim == 3, "rptdem supports 2D (discs) and 3D (spheres)");
  static constexpr int dim = Dim;

  vec<Dim> normal = vec<Dim>::UnitX();  ///< unit normal n, piece 1 -> piece 2 [-]
  double gap = 0.0;                     ///< contact gap g_c = D - R1 - R2 [m]; < 0 overlap
  vec<Dim> point = vec<Dim>::Zero();    ///< contact point x_c [m]
  vec<Dim> branch1 = vec<Dim>::Zero();  ///< x_c - x1 [m]
  vec<Dim> branch2 = vec<Dim>::Zero();  ///< x_c - x2 [m]
  vec<Dim> velocity = vec<Dim>::Zero(); ///< v_c: velocity of piece 2 relative to 1 at x_c [m/s]
  angular<Dim> spin1 = zero_spin<Dim>();   ///< angular velocity of piece 1 [rad/s]
  angular<Dim> spin2 = zero_spin<Dim>();   ///< angular velocity of piece 2 [rad/s]
  double radius = 0.0;                  ///< r-bar: min(R1, R2) ball-ball, R1 ball-wall [m]
  double length = 0.0;                  ///< L for the deformability method: R1+R2 or R1 [m]
  double mass = 0.0;                    ///< effective mass m1 m2/(m1+m2), or m1 at a wall [kg]
  double dt = 0.0;                      ///< mechanical time step [s]
  double kappa = 1.0; ///< RPT time scale dt_RPT / dt for this step [-]; 0: no RPT this step
  double time = 0.0;                    ///< host clock, copied into events [s]

  /// RPT time of this step, kappa dt [s] (theory §1.6.5). The host owns the RPT clock: it
  /// sets kappa >= 0 every step (laws take that as a precondition). Sub-cycling RPT every
  /// N-th step is kappa N on those steps and 0 on the others.
  double dt_rpt() const { return kappa * dt; }
};

/// The same contact seen with pieces 1 and 2 exchanged (the i/j swap rule).
template <int Dim>
inline contact_kinematics<Dim> swapped(const contact_kinematics<Dim>& k) {
  contact_kinematics<Dim> s = k;
  s.normal = -k.normal;
  s.velocity = -k.velocity;
  s.branch1 = k.branch2;
  s.branch2 = k.branch1;
  s.spin1 = k.spin2;
  s.spin2 = k.spin1;
  return s;
}

/// Thickness of a 2D model (discs are cylinders of unit length) [m].
inline constexpr double thickness_2d = 1.0;

/// Contact area for the deformability method (theory §2.2): 2 r t in 2D, pi r^2 in 3D [m^2].
template <int Dim>
inline double contact_area(double radius) {
  if constexpr (Dim == 2) {
    return 2.0 * radius * thickness_2d;
  } else {
    return 3.14159265358979323846 * radius * radius;
  }
}

}  // namespace rptdem
