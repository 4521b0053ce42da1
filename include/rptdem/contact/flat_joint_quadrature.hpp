// rptdem/contact/flat_joint_quadrature.hpp: pressure resultants of one flat-joint element
// for a linear gap field (theory §3.4).
//
// An element carries the pressure p = -k_n g (bonded: tension allowed) or
// p = k_n max(-g, 0) (unbonded: no tension), g linear over the interface. Resultants:
//   F = int p dA,   P = int x p dA (about the interface centre),   E = int p^2/(2 k_n) dA.
// 2D: exact on the compressed sub-interval [c, d] (3.4). The closed forms of 3.4,
//     F = t k_n [theta (d^2 - c^2)/2 - g_s (d - c)], are evaluated in the equivalent
//     trapezoid form t (d - c)(p_c + p_d)/2, whose terms are all >= 0 (no cancellation
//     when the compressed zone is a sliver).
// 3D: bonded, or unbonded and closed everywhere: the area-moment closed forms. Unbonded and
//     partially open: n-point Gauss-Legendre quadrature in theta on each piece between the
//     angles where the opening line crosses the element's arcs (a rule across that kink
//     would converge only like n^-2). Along each ray the pressure is linear in r, so the
//     radial integral over the compressed range is done exactly (the n-point rule in r would
//     give the same for any n >= 2); its terms at the opening line r* = -g_s/c have 1/c^2,
//     1/c^3 factors whose poles sit just outside a piece, so they are integrated in closed
//     form and only the regular terms (at the fixed radii r1, r2) go to the Gauss rule.
//     n = 0 selects the closed form for the regular terms too (they are trigonometric
//     polynomials of degree <= 2): exact, and several times cheaper than n = 8.
#pragma once

#include "rptdem/contact/flat_joint_geometry.hpp"
#include "rptdem/contact/flat_joint_params.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace rptdem::fj {

/// An n-point Gauss-Legendre rule on [-1, 1].
struct gl_rule {
  std::array<double, fj_max_quad_points> x{};
  std::array<double, fj_max_quad_points> w{};
  int n = 0;
};

/// P_n(x) and its derivative P_n'(x), by the three-term recurrence.
struct legendre_value {
  double p = 0.0;
  double dp = 0.0;
};
inline legendre_value legendre(int n, double x) {
  double p0 = 1.0, p1 = x;
  for (int k = 2; k <= n; ++k) {
    const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  return {p1, n * (x * p1 - p0) / (x * x - 1.0)};
}

/// Nodes by Newton iteration on the Legendre polynomial P_n (converges to round-off).
inline gl_rule make_gl_rule(int n) {
  gl_rule r;
  r.n = n;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    for (int it = 0; it < 100; ++it) {
      const legendre_value l = legendre(n, x);
      const double dx = l.p / l.dp;
      x -= dx;
      if (std::fabs(dx) < 1e-16) break;
    }
    const double dp = legendre(n, x).dp;  // at the converged node, for the weight
    r.x[static_cast<std::size_t>(i)] = x;
    r.w[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
  return r;
}

/// The tabulated rule with n points, 1 <= n <= fj_max_quad_points (built once); n is
/// clamped into that range.
inline const gl_rule& gauss_legendre(int n) {
  static const auto table = [] {
    std::array<gl_rule, fj_max_quad_points + 1> t{};
    for (int k = 1; k <= fj_max_quad_points; ++k) t[static_cast<std::size_t>(k)] = make_gl_rule(k);
    return t;
  }();
  n = std::clamp(n, 1, fj_max_quad_points);
  return table[static_cast<std::size_t>(n)];
}

/// Resultants of a 2D element, per unit thickness times t: F [N], P = int xi p dA [N m],
/// E [J].
struct resultant2 {
  double fn = 0.0;
  double px = 0.0;
  double energy = 0.0;
};

/// Resultants of a 3D element: F [N], P = (P_s, P_t) [N m], E [J].
struct resultant3 {
  double fn = 0.0;
  double ps = 0.0;
  double pt = 0.0;
  double energy = 0.0;
};

/// Linear pressure p_c at c, p_d at d over [c, d] (thickness t): exact integrals.
inline resultant2 linear_segment(double c, double d, double pc, double pd, double kn, double t) {
  const double h = (d - c) * t;
  resultant2 r;
  r.fn = 0.5 * h * (pc + pd);
  r.px = h * (2.0 * c * pc + c * pd + d * pc + 2.0 * d * pd) / 6.0;
  r.energy = h * (pc * pc + pc * pd + pd * pd) / (6.0 * kn);
  return r;
}

/// 2D element [a, b] with gap g(xi) = g_s - theta xi; bonded: p = -k_n g over [a, b].
inline resultant2 bonded_segment(double a, double b, double gs, double theta, double kn,
                                 double t) {
  return linear_segment(a, b, kn * (theta * a - gs), kn * (theta * b - gs), kn, t);
}

/// 2D unbonded element: p = k_n max(-g, 0), exact partial opening (theory §3.4).
inline resultant2 unbonded_segment(double a, double b, double gs, double theta, double kn,
                                   double t) {
  double c = a, d = b;
  if (theta > 0.0) {
    c = std::max(a, gs / theta);
  } else if (theta < 0.0) {
    d = std::min(b, gs / theta);
  } else if (!(gs < 0.0)) {
    return {};
  }
  if (!(c < d)) return {};
  const double pc = std::max(kn * (theta * c - gs), 0.0);
  const double pd = std::max(kn * (theta * d - gs), 0.0);
  return linear_segment(c, d, pc, pd, kn, t);
}

/// 3D element with gap g(x) = g_s + w_s x_s + w_t x_t, bonded (p = -k_n g everywhere):
/// the closed forms of 3.4 from the element's area moments, for radius R.
inline resultant3 bonded_sector(const sector& e, double radius, double gs, double ws, double wt,
                                double kn) {
  const double r2 = radius * radius, r3 = r2 * radius, r4 = r2 * r2;
  const double a = e.area * r2, ss = e.s_s * r3, st = e.s_t * r3;
  const double iss = e.i_ss * r4, itt = e.i_tt * r4, ist = e.i_st * r4;
  resultant3 r;
  r.fn = -kn * (gs * a + ws * ss + wt * st);
  r.ps = -kn * (gs * ss + iss * ws + ist * wt);
  r.pt = -kn * (gs * st + ist * ws + itt * wt);
  r.energy = 0.5 * kn *
             (gs * gs * a + 2.0 * gs * (ws * ss + wt * st) + ws * ws * iss + 2.0 * ws * wt * ist +
              wt * wt * itt);
  return r;
}

/// theta mapped into [th1, th1 + 2 pi).
inline double angle_from(double theta, double th1) {
  const double two_pi = 2.0 * pi;
  double u = std::fmod(theta - th1, two_pi);
  if (u < 0.0) u += two_pi;
  return th1 + u;
}

/// Range [lo, hi] of w.x over the element's annular sector at radius scale r1, r2;
/// wm = |w| and thw = atan2(w_t, w_s) are passed in when the caller has them.
inline void linear_range(const sector& e, double r1, double r2, double ws, double wt, double wm,
                         double thw, double& lo, double& hi) {
  const double c1 = ws * e.c1 + wt * e.s1;
  const double c2 = ws * e.c2 + wt * e.s2;
  lo = std::min({r1 * c1, r1 * c2, r2 * c1, r2 * c2});
  hi = std::max({r1 * c1, r1 * c2, r2 * c1, r2 * c2});
  if (wm == 0.0) return;
  if (angle_from(thw, e.th1) <= e.th2) hi = std::max(hi, r2 * wm);       // arc maximum
  if (angle_from(thw + pi, e.th1) <= e.th2) lo = std::min(lo, -r2 * wm);  // arc minimum
}
inline void linear_range(const sector& e, double r1, double r2, double ws, double wt, double& lo,
                         double& hi) {
  linear_range(e, r1, r2, ws, wt, norm2(ws, wt), std::atan2(wt, ws), lo, hi);
}

/// 3D unbonded element, p = k_n max(-g, 0) (theory §3.4): closed forms when closed
/// everywhere, zero when open everywhere, otherwise the split quadrature described above.
inline resultant3 unbonded_sector(const sector& e, double radius, double gs, double ws,
                                  double wt, double kn, int n) {
  const double r1 = e.r1 * radius, r2 = e.r2 * radius;
  const double wm = norm2(ws, wt);
  const double thw = wm > 0.0 ? std::atan2(wt, ws) : 0.0;
  double lo, hi;
  linear_range(e, r1, r2, ws, wt, wm, thw, lo, hi);
  if (gs + hi <= 0.0) return bonded_sector(e, radius, gs, ws, wt, kn);
  if (gs + lo >= 0.0) return {};

  // Sub-interval ends: the element's edges and the angles where g = 0 on an arc.
  std::array<double, 6> cut{};
  int nc = 0;
  cut[static_cast<std::size_t>(nc++)] = e.th1;
  for (double r : {r1, r2}) {
    if (!(r > 0.0)) continue;
    const double v = -gs / (r * wm);  // cos(theta - theta_w) on the arc where g = 0
    if (!(std::fabs(v) < 1.0)) continue;
    const double d = std::acos(v);
    for (double cand : {thw + d, thw - d}) {
      const double u = angle_from(cand, e.th1);
      if (u > e.th1 && u < e.th2) cut[static_cast<std::size_t>(nc++)] = u;
    }
  }
  for (int i = 2; i < nc; ++i)  // insertion sort of at most 4 angles
    for (int j = i; j > 1 && cut[static_cast<std::size_t>(j)] < cut[static_cast<std::size_t>(j - 1)]; --j)
      std::swap(cut[static_cast<std::size_t>(j)], cut[static_cast<std::size_t>(j - 1)]);
  cut[static_cast<std::size_t>(nc++)] = e.th2;

  // Radial antiderivatives at radius x of the integrands p r, p r^2 and p^2 r/(2 k_n),
  // p = -k_n (g_s + r c), c = dg/dr along the ray.
  const auto gf = [&](double x, double c) { return -kn * x * x * (gs / 2.0 + c * x / 3.0); };
  const auto gp = [&](double x, double c) { return -kn * x * x * x * (gs / 3.0 + c * x / 4.0); };
  const auto ge = [&](double x, double c) {
    return 0.5 * kn * x * x * (gs * gs / 2.0 + 2.0 * gs * c * x / 3.0 + c * c * x * x / 4.0);
  };
  const double cw = ws / wm, sw = wt / wm;  // cos, sin of theta_w
  // n = 0: the regular part in closed form, from the area moments of the sub-sectors
  // [0, rho] x [u0, u1]: int G(rho) dtheta is exactly their resultant.
  std::array<double, 6> cc{}, ss{};
  if (n == 0) {
    for (int k = 0; k < nc; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      cc[uk] = std::cos(cut[uk]);
      ss[uk] = std::sin(cut[uk]);
    }
  }
  const auto fan = [&](double rho, int k, double sgn, resultant3& acc) {
    const auto a0 = static_cast<std::size_t>(k), a1 = static_cast<std::size_t>(k + 1);
    const double du = cut[a1] - cut[a0];
    const double r2p = rho * rho, r3p = r2p * rho, q = 0.25 * r2p * r2p;
    const double a = 0.5 * du * r2p;
    const double s_s = r3p / 3.0 * (ss[a1] - ss[a0]), s_t = r3p / 3.0 * (cc[a0] - cc[a1]);
    const double d2 = 0.5 * (ss[a1] * cc[a1] - ss[a0] * cc[a0]);
    const double iss = q * (0.5 * du + d2), itt = q * (0.5 * du - d2);
    const double ist = 0.5 * q * (ss[a1] * ss[a1] - ss[a0] * ss[a0]);
    acc.fn += sgn * -kn * (gs * a + ws * s_s + wt * s_t);
    acc.ps += sgn * -kn * (gs * s_s + iss * ws + ist * wt);
    acc.pt += sgn * -kn * (gs * s_t + ist * ws + itt * wt);
    acc.energy += sgn * 0.5 * kn *
                  (gs * gs * a + 2.0 * gs * (ws * s_s + wt * s_t) + ws * ws * iss +
                   2.0 * ws * wt * ist + wt * wt * itt);
  };
  const gl_rule& rule = gauss_legendre(n);
  resultant3 r;
  for (int k = 0; k + 1 < nc; ++k) {
    const double u0 = cut[static_cast<std::size_t>(k)], u1 = cut[static_cast<std::size_t>(k + 1)];
    if (!(u1 > u0)) continue;
    const double mid = 0.5 * (u0 + u1);
    // The piece's kind is fixed between cuts: full, empty, inner [r1, r*] or outer [r*, r2].
    const double cm = ws * std::cos(mid) + wt * std::sin(mid);
    const bool in1 = gs + r1 * cm < 0.0, in2 = gs + r2 * cm < 0.0;
    if (!in1 && !in2) continue;
    // Regular part: the antiderivatives at the fixed radii, trigonometric polynomials of
    // degree <= 2 in theta; closed form (n = 0) or Gauss-Legendre, with pieces longer than
    // pi/2 (rings with N_alpha < 4) split so that n = 8 stays at round-off.
    const double lo_sign = in1 ? -1.0 : 0.0, hi_sign = in2 ? 1.0 : 0.0;
    if (n == 0) {
      if (in2) fan(r2, k, hi_sign, r);
      if (in1 && r1 > 0.0) fan(r1, k, lo_sign, r);
    }
    const int nsub = n == 0 ? 0 : 1 + static_cast<int>((u1 - u0) / (0.5 * pi));
    const double hsub = nsub > 0 ? (u1 - u0) / nsub : 0.0;
    for (int sub = 0; sub < nsub; ++sub) {
      const double smid = u0 + (sub + 0.5) * hsub, shalf = 0.5 * hsub;
      for (int q = 0; q < rule.n; ++q) {
        const double th = smid + shalf * rule.x[static_cast<std::size_t>(q)];
        const double cs = std::cos(th), sn = std::sin(th);
        const double c = ws * cs + wt * sn;
        const double f = hi_sign * gf(r2, c) + lo_sign * gf(r1, c);
        const double m = hi_sign * gp(r2, c) + lo_sign * gp(r1, c);
        const double en = hi_sign * ge(r2, c) + lo_sign * ge(r1, c);
        const double wq = shalf * rule.w[static_cast<std::size_t>(q)];
        r.fn += wq * f;
        r.ps += wq * m * cs;
        r.pt += wq * m * sn;
        r.energy += wq * en;
      }
    }
    if (in1 == in2) continue;
    // Opening-line part, exact: at r* = -g_s/c the antiderivatives are g_s^3/c^2 and
    // g_s^4/c^3 terms; with c = |w| cos(phi), phi = theta - theta_w, they integrate in
    // closed form in T = tan(phi) (d phi / cos^2 phi = dT). A Gauss rule would see the
    // 1/cos poles just outside the piece and converge slowly.
    const double sign = in1 ? 1.0 : -1.0;  // + G(r*) for inner, - G(r*) for outer
    const double t0 = std::tan(u0 - thw), t1 = std::tan(u1 - thw);
    const double dt1 = t1 - t0, dt2 = 0.5 * (t1 * t1 - t0 * t0);
    const double g3 = gs * gs * gs, g4 = g3 * gs, w2 = wm * wm, w3 = w2 * wm;
    r.fn += sign * (-kn * g3 / (6.0 * w2)) * dt1;
    r.ps += sign * (kn * g4 / (12.0 * w3)) * (cw * dt1 - sw * dt2);
    r.pt += sign * (kn * g4 / (12.0 * w3)) * (cw * dt2 + sw * dt1);
    r.energy += sign * (0.5 * kn * g4 / (12.0 * w2)) * dt1;
  }
  // The pressure is >= 0, so is its integral; a sum <= 0 is the round-off of the regular
  // and opening-line parts cancelling over a sliver: the element is open (no tension).
  if (!(r.fn > 0.0)) return {};
  return r;
}

}  // namespace rptdem::fj
