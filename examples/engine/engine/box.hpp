// engine/box.hpp: a rectangular box of 2 Dim walls, each its own wall group, so every face
// can be a platen, a lateral servo or fixed (theory §5.4, 5.5). Face order: x-, x+, y-,
// y+ (, z-, z+); normals point into the box; the loading sign of a face is +1 on the low
// face and -1 on the high face (moving inward compresses).
#pragma once

#include "engine/protocol.hpp"
#include "engine/simulation.hpp"

#include <array>
#include <string>

namespace rptdem::engine {

template <int Dim>
struct box {
  std::array<std::uint32_t, 2 * Dim> group{};  ///< wall group of each face
  std::array<std::uint32_t, 2 * Dim> wall{};   ///< wall index of each face
  vec<Dim> size0 = vec<Dim>::Zero();           ///< edge lengths at creation [m]

  static constexpr const char* face_name(int f) {
    constexpr const char* n[6] = {"x-", "x+", "y-", "y+", "z-", "z+"};
    return n[f];
  }

  /// Current edge lengths from the face positions [m].
  template <class Sim>
  vec<Dim> size(const Sim& s) const {
    vec<Dim> l;
    for (int a = 0; a < Dim; ++a)
      l[a] = s.walls()[wall[2 * a + 1]].origin[a] - s.walls()[wall[2 * a]].origin[a];
    return l;
  }
  /// Centre of the box from the face positions [m].
  template <class Sim>
  vec<Dim> centre(const Sim& s) const {
    vec<Dim> c;
    for (int a = 0; a < Dim; ++a)
      c[a] = 0.5 * (s.walls()[wall[2 * a + 1]].origin[a] + s.walls()[wall[2 * a]].origin[a]);
    return c;
  }
  /// Area of the faces normal to axis a (2D: length x 1 m) [m^2].
  template <class Sim>
  double area(const Sim& s, int a) const {
    const vec<Dim> l = size(s);
    double A = 1.0;
    for (int b = 0; b < Dim; ++b)
      if (b != a) A *= l[b];
    return A;
  }
  /// Volume (2D: area x 1 m) [m^3].
  template <class Sim>
  double volume(const Sim& s) const {
    const vec<Dim> l = size(s);
    double v = 1.0;
    for (int a = 0; a < Dim; ++a) v *= l[a];
    return v;
  }
  /// Compressive stress on face f [Pa], from the force of the grains on it.
  template <class Sim>
  double stress(const Sim& s, int f) const {
    const int a = f / 2;
    const double sign = f % 2 == 0 ? 1.0 : -1.0;
    return -sign * s.groups()[group[f]].force[a] / area(s, a);
  }
  /// Mean compressive stress of the two faces normal to axis a [Pa].
  template <class Sim>
  double axis_stress(const Sim& s, int a) const {
    return 0.5 * (stress(s, 2 * a) + stress(s, 2 * a + 1));
  }
  /// Strain along axis a, compression positive: (L0 - L) / L0 (theory §5.5).
  template <class Sim>
  double strain(const Sim& s, int a) const {
    return (size0[a] - size(s)[a]) / size0[a];
  }
  /// Refresh every face's servo area from the current box (call each step or stage).
  template <class Sim>
  void update_areas(Sim& s) const {
    for (int f = 0; f < 2 * Dim; ++f)
      s.groups()[group[f]].axis[static_cast<std::size_t>(f / 2)].area = area(s, f / 2);
  }
  /// Stage axis settings putting every face under a servo at `target` [Pa].
  std::vector<axis_setting> servo_all(double target, double ramp = 0.0) const {
    std::vector<axis_setting> v;
    for (int f = 0; f < 2 * Dim; ++f) {
      axis_setting a;
      a.group = group[f];
      a.axis = f / 2;
      a.mode = drive::servo;
      a.target = target;
      a.ramp_fraction = ramp;
      v.push_back(a);
    }
    return v;
  }
};

/// Adds the six (four) walls of the box [lo, hi] to s, one group per face.
template <class Sim>
box<Sim::dim> make_box(Sim& s, const vec<Sim::dim>& lo, const vec<Sim::dim>& hi) {
  constexpr int Dim = Sim::dim;
  box<Dim> b;
  b.size0 = hi - lo;
  for (int f = 0; f < 2 * Dim; ++f) {
    const int a = f / 2;
    vec<Dim> o = f % 2 == 0 ? lo : hi;
    vec<Dim> n = vec<Dim>::Zero();
    n[a] = f % 2 == 0 ? 1.0 : -1.0;
    b.group[f] = s.add_group(box<Dim>::face_name(f));
    auto& ax = s.groups()[b.group[f]].axis[static_cast<std::size_t>(a)];
    ax.sign = f % 2 == 0 ? 1.0 : -1.0;
    b.wall[f] = s.add_wall(make_wall<Dim>(o, n, box<Dim>::face_name(f), b.group[f]));
  }
  b.update_areas(s);
  return b;
}

}  // namespace rptdem::engine
