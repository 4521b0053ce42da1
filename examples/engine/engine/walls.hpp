// engine/walls.hpp: rigid walls (lines in 2D, planes in 3D, optionally bounded) grouped into
// rigid wall groups that move at a set velocity or by a stress servo (theory §5.4):
//   v = s G (sigma_target - sigma_meas),  G = alpha_s A / (k_e dt),  |v| <= v_max
// where sigma_meas is the force the grains exert against the direction of motion per area,
// s the sign of the axis direction that compresses the sample and k_e the stiffness of the
// group's contacts along that axis. One group can hold a normal servo on one axis and a
// shear servo (or a velocity) on another: the direct shear box's upper half is one group.
#pragma once

#include "rptdem/core/vec.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace rptdem::engine {

inline constexpr double unbounded = std::numeric_limits<double>::infinity();

/// A wall: the grains live on the side its normal points to. Bounded walls have an extent
/// along their in-plane axes t1 (and t2 in 3D), measured from the origin.
template <int Dim>
struct wall {
  vec<Dim> origin = vec<Dim>::Zero();  ///< a point of the wall [m]
  vec<Dim> normal = vec<Dim>::UnitY(); ///< unit normal into the grain side [-]
  vec<Dim> t1 = vec<Dim>::UnitX();     ///< first in-plane axis (set by make_wall) [-]
  vec<Dim> t2 = vec<Dim>::Zero();      ///< second in-plane axis (3D) [-]
  double lo1 = -unbounded, hi1 = unbounded;  ///< extent along t1 [m]
  double lo2 = -unbounded, hi2 = unbounded;  ///< extent along t2 (3D) [m]
  std::uint32_t group = 0;             ///< the rigid group that moves it
  std::string name;

  /// Signed distance of x from the wall plane (positive on the grain side) and whether the
  /// foot of the perpendicular lies inside the extent.
  bool project(const vec<Dim>& x, double& dist, vec<Dim>& foot) const {
    const vec<Dim> d = x - origin;
    dist = d.dot(normal);
    foot = x - dist * normal;
    const double s1 = d.dot(t1);
    if (s1 < lo1 || s1 > hi1) return false;
    if constexpr (Dim == 3) {
      const double s2 = d.dot(t2);
      if (s2 < lo2 || s2 > hi2) return false;
    }
    return true;
  }
};

/// A wall with its in-plane axes set from the normal.
template <int Dim>
inline wall<Dim> make_wall(const vec<Dim>& origin, const vec<Dim>& normal, std::string name = {},
                           std::uint32_t group = 0) {
  wall<Dim> w;
  w.origin = origin;
  w.normal = normal.normalized();
  if constexpr (Dim == 2) {
    w.t1 = vec<2>(-w.normal.y(), w.normal.x());
  } else {
    const vec<3> a = std::fabs(w.normal.x()) < 0.9 ? vec<3>::UnitX() : vec<3>::UnitY();
    w.t1 = w.normal.cross(a).normalized();
    w.t2 = w.normal.cross(w.t1);
  }
  w.name = std::move(name);
  w.group = group;
  return w;
}

/// How one axis of a wall group is driven.
enum class drive : std::uint8_t { fixed = 0, velocity = 1, servo = 2 };

struct axis_control {
  drive mode = drive::fixed;
  double velocity = 0.0;      ///< velocity mode [m/s]
  double target = 0.0;        ///< servo target stress now [Pa] (stages ramp it)
  double area = 1.0;          ///< area the servo force is divided by (2D: length x 1 m) [m^2]
  double sign = 1.0;          ///< +1 / -1: which direction of the axis loads the sample
  double gain_factor = 0.5;   ///< alpha_s in (0, 1) [-]
  double v_max = 0.02;        ///< servo speed limit [m/s]

  /// The checkpoint fields (engine/checkpoint.hpp), C = axis_control or const axis_control.
  template <class C, class A>
  static void fields(C& c, A& a) {
    a(c.mode); a(c.velocity); a(c.target); a(c.area); a(c.sign); a(c.gain_factor); a(c.v_max);
  }
};

template <int Dim>
struct wall_group {
  std::string name;
  std::array<axis_control, Dim> axis{};
  vec<Dim> velocity = vec<Dim>::Zero();      ///< current velocity [m/s]
  vec<Dim> displacement = vec<Dim>::Zero();  ///< total displacement since creation [m]
  vec<Dim> force = vec<Dim>::Zero();         ///< force of the grains on the group [N]
  vec<Dim> stiffness = vec<Dim>::Zero();     ///< sum of contact stiffness per axis [N/m]
  std::uint32_t contacts = 0;                ///< active contacts of the last step

  /// The stress the sample opposes to loading along axis a [Pa] (compression positive).
  double measured(int a) const {
    const auto& c = axis[static_cast<std::size_t>(a)];
    return -c.sign * force[a] / c.area;
  }

  /// Velocities for the coming step from the last step's forces (theory §5.4).
  void update_velocity(double dt) {
    for (int a = 0; a < Dim; ++a) {
      const auto& c = axis[static_cast<std::size_t>(a)];
      switch (c.mode) {
        case drive::fixed: velocity[a] = 0.0; break;
        case drive::velocity: velocity[a] = c.velocity; break;
        case drive::servo: {
          const double err = c.target - measured(a);
          double v;
          if (stiffness[a] > 0.0 && dt > 0.0) {
            v = c.sign * c.gain_factor * c.area / (stiffness[a] * dt) * err;
          } else {  // nothing touches the group yet: approach at full speed
            v = err > 0.0 ? c.sign * c.v_max : (err < 0.0 ? -c.sign * c.v_max : 0.0);
          }
          velocity[a] = std::clamp(v, -c.v_max, c.v_max);
          break;
        }
      }
    }
  }
};

}  // namespace rptdem::engine
