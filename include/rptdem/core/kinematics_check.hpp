// rptdem/core/kinematics_check.hpp: check_kinematics(), the kinematics bounds of
// core/bounds.hpp as a check a host may run on kinematics it builds from input it does not
// control.
#pragma once

#include "rptdem/core/bounds.hpp"
#include "rptdem/core/kinematics.hpp"
#include "rptdem/core/parameter_error.hpp"

#include <cmath>

namespace rptdem {

/// Throws parameter_error naming the first field of k outside the bounds of
/// rptdem::bounds (names "kinematics.gap", "kinematics.radius", ...). A host may call it
/// where it builds kinematics from input it does not control; the laws do not (they take
/// the bounds as a precondition, at no cost in the hot loop).
template <int Dim>
inline void check_kinematics(const contact_kinematics<Dim>& k) {
  using namespace bounds;
  const auto vector = [](const char* name, const auto& v, const char* unit, double max) {
    for (int d = 0; d < v.size(); ++d) check::finite(name, v[d], unit);
    check::in_range(name, v.norm(), unit, 0.0, max);
  };
  vector("kinematics.normal", k.normal, "-", 1.0 + normal_tolerance);
  if (!(std::fabs(k.normal.norm() - 1.0) <= normal_tolerance))
    throw parameter_error("kinematics.normal", k.normal.norm(), "-", "must be a unit vector");
  check::in_range("kinematics.gap", k.gap, "m", -length_max, length_max);
  vector("kinematics.point", k.point, "m", position_max);
  vector("kinematics.branch1", k.branch1, "m", length_max);
  vector("kinematics.branch2", k.branch2, "m", length_max);
  check::in_range("kinematics.radius", k.radius, "m", length_min, length_max);
  check::in_range("kinematics.length", k.length, "m", length_min, length_max);
  check::in_range("kinematics.mass", k.mass, "kg", 0.0, mass_max);
  check::in_range("kinematics.dt", k.dt, "s", 0.0, dt_max);
  check::in_range("kinematics.kappa", k.kappa, "-", 0.0, kappa_max);
  check::finite("kinematics.time", k.time, "s");
  vector("kinematics.velocity", k.velocity, "m/s", speed_max);
  check::in_range("kinematics.velocity", k.velocity.norm() * k.dt, "m (|v| dt)", 0.0, length_max);
  if constexpr (Dim == 2) {
    for (const double w : {k.spin1, k.spin2}) {
      check::in_range("kinematics.spin", w, "rad/s", -spin_max, spin_max);
      check::in_range("kinematics.spin", std::fabs(w) * k.dt, "rad (|omega| dt)", 0.0, rotation_max);
    }
  } else {
    for (const auto* w : {&k.spin1, &k.spin2}) {
      vector("kinematics.spin", *w, "rad/s", spin_max);
      check::in_range("kinematics.spin", w->norm() * k.dt, "rad (|omega| dt)", 0.0, rotation_max);
    }
  }
}

}  // namespace rptdem
