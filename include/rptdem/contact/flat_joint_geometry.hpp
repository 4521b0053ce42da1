// rptdem/contact/flat_joint_geometry.hpp: the element layout of a flat-joint interface and
// its area moments (theory §3.2, 3.4).
//
// 2D: a segment xi in [-R, R] along t = z x n, thickness t = 1 m, N_r equal elements
//     [a_e, b_e]:  A_e = (b - a) t,  S_e = t (b^2 - a^2)/2,  I_e = t (b^3 - a^3)/3
//     (moments about the interface centre); interface A = 2 R t, I = (2/3) t R^3.
// 3D: a disc of radius R in the in-plane frame (s, t), N_r rings x N_alpha sectors; element
//     e = (i - 1) N_alpha + (j - 1) covers r in [r_{i-1}, r_i], r_i = i R/N_r, and
//     theta in [(j-1) dtheta, j dtheta], dtheta = 2 pi/N_alpha:
//     A_e = (dtheta/2)(r2^2 - r1^2),  S_e = ((r2^3 - r1^3)/3) (sin th2 - sin th1, cos th1 - cos th2)
//     I_ss, I_tt, I_st: the annular-sector closed forms of 3.4 with Q = (r2^4 - r1^4)/4;
//     interface A = pi R^2, I = pi R^4/4 about any in-plane axis, J = pi R^4/2.
// Everything is tabulated once for R = 1 and scaled by powers of R.
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

namespace rptdem::fj {

inline constexpr double pi = 3.14159265358979323846;

/// |(a, b)| without std::hypot's cost; the law's magnitudes are far from overflow.
inline double norm2(double a, double b) { return std::sqrt(a * a + b * b); }

/// One 2D element at unit radius (t = 1): bounds, area, first and second moments, centroid.
struct segment {
  double a = 0.0, b = 0.0;  ///< bounds along t [R]
  double area = 0.0;        ///< b - a [R t]
  double s = 0.0;           ///< (b^2 - a^2)/2 [R^2 t]
  double i = 0.0;           ///< (b^3 - a^3)/3 [R^3 t]
  double xc = 0.0;          ///< centroid (a + b)/2 [R]
};

/// One 3D element (annular sector) at unit radius.
struct sector {
  double r1 = 0.0, r2 = 0.0;    ///< radial bounds [R]
  double th1 = 0.0, th2 = 0.0;  ///< angular bounds in the (s, t) frame [rad]
  double area = 0.0;            ///< [R^2]
  double s_s = 0.0, s_t = 0.0;  ///< first moment S_e [R^3]
  double i_ss = 0.0, i_tt = 0.0, i_st = 0.0;  ///< second moments about the centre [R^4]
  double x_s = 0.0, x_t = 0.0;  ///< centroid x_e = S_e / A_e [R]
  double c1 = 1.0, s1 = 0.0, c2 = 1.0, s2 = 0.0;  ///< cos, sin of th1 and th2 (cached) [-]
};

inline segment make_segment(double a, double b) {
  segment e;
  e.a = a;
  e.b = b;
  e.area = b - a;
  e.s = 0.5 * (b * b - a * a);
  e.i = (b * b * b - a * a * a) / 3.0;
  e.xc = 0.5 * (a + b);
  return e;
}

inline sector make_sector(double r1, double r2, double th1, double th2) {
  sector e;
  e.r1 = r1;
  e.r2 = r2;
  e.th1 = th1;
  e.th2 = th2;
  e.area = 0.5 * (th2 - th1) * (r2 * r2 - r1 * r1);
  const double c3 = (r2 * r2 * r2 - r1 * r1 * r1) / 3.0;
  e.s_s = c3 * (std::sin(th2) - std::sin(th1));
  e.s_t = c3 * (std::cos(th1) - std::cos(th2));
  const double q = 0.25 * (r2 * r2 * r2 * r2 - r1 * r1 * r1 * r1);
  const double ds2 = 0.25 * (std::sin(2.0 * th2) - std::sin(2.0 * th1));
  e.i_ss = q * (0.5 * (th2 - th1) + ds2);
  e.i_tt = q * (0.5 * (th2 - th1) - ds2);
  const double s2 = std::sin(th2), s1 = std::sin(th1);
  e.i_st = 0.5 * q * (s2 * s2 - s1 * s1);
  // A full ring has S = 0 exactly; sin(2 pi) is not 0 in floating point.
  if (th2 - th1 >= 2.0 * pi * (1.0 - 1e-15)) e.s_s = e.s_t = e.i_st = 0.0;
  e.c1 = std::cos(th1);
  e.s1 = std::sin(th1);
  e.c2 = std::cos(th2);
  e.s2 = std::sin(th2);
  e.x_s = e.area > 0.0 ? e.s_s / e.area : 0.0;
  e.x_t = e.area > 0.0 ? e.s_t / e.area : 0.0;
  return e;
}

/// The unit-radius layout of an interface with Nr x Nalpha elements.
template <int Dim, int Nr, int Nalpha>
struct layout {
  static_assert(Dim == 2 || Dim == 3, "flat joint: Dim must be 2 or 3");
  static_assert(Nr >= 1 && Nalpha >= 1, "flat joint: at least one element");
  static_assert(Dim == 3 || Nalpha == 1, "flat joint: 2D interfaces have Nalpha = 1");
  static constexpr int count = Nr * Nalpha;
  using element = std::conditional_t<Dim == 2, segment, sector>;
  std::array<element, count> e{};

  layout() {
    if constexpr (Dim == 2) {
      const double le = 2.0 / Nr;
      for (int i = 0; i < Nr; ++i) e[i] = make_segment(-1.0 + i * le, -1.0 + (i + 1) * le);
    } else {
      const double dth = 2.0 * pi / Nalpha;
      for (int i = 0; i < Nr; ++i)
        for (int j = 0; j < Nalpha; ++j)
          e[i * Nalpha + j] = make_sector(double(i) / Nr, double(i + 1) / Nr, j * dth,
                                          j == Nalpha - 1 ? 2.0 * pi : (j + 1) * dth);
    }
  }

  /// The one shared instance (built on first use; thread-safe static initialisation).
  static const layout& get() {
    static const layout l;
    return l;
  }

  /// Index of the element that occupies the mirror image of element idx under the in-plane
  /// reflection of the i/j swap (2D: xi -> -xi; 3D: theta -> -theta).
  static constexpr int mirror(int idx) {
    if constexpr (Dim == 2) {
      return Nr - 1 - idx;
    } else {
      const int i = idx / Nalpha, j = idx % Nalpha;
      return i * Nalpha + (Nalpha - 1 - j);
    }
  }
};

/// Whole-interface area moments [m^2, m^4] (theory §3.2).
template <int Dim>
struct interface_moments {
  double area;  ///< A
  double i;     ///< I, bending about an in-plane axis
  double j;     ///< J, polar (twist; 0 in 2D)
};

template <int Dim>
inline interface_moments<Dim> interface_of(double radius, double thickness = 1.0) {
  const double r = radius;
  if constexpr (Dim == 2) {
    return {2.0 * r * thickness, (2.0 / 3.0) * thickness * r * r * r, 0.0};
  } else {
    const double r4 = r * r * r * r;
    return {pi * r * r, 0.25 * pi * r4, 0.5 * pi * r4};
  }
}

}  // namespace rptdem::fj
