// rptdem/kinetics/rate_laws.hpp: the RPT rate laws as policies (theory §1.2-1.6.4).
//   sinh_law: s_dot = alpha sinh(beta m)        (exact Eyring; default)
//   exp_law:  s_dot = (alpha/2) exp(beta m)     (paper Eq. 1), zero below m_cut
// Each provides the forward law, its inverse and the exact one-step relaxation of
//   dm/dt = -(k_s alpha / F_n) g(m)   with frozen F_n, for any step size:
// relax(m0, C) with C = beta k_s alpha dt_RPT / F_n, and drop(m0, C) = m0 - m1 computed
// without cancellation (a creep step is often far below one ulp of m0). All arithmetic in
// double (theory §1.7).
#pragma once

#include "rptdem/kinetics/rpt_params.hpp"

#include <cmath>

namespace rptdem {

/// One relaxation step: the new ratio and the drop m0 - m1, each to full precision.
struct relax_step {
  double m1 = 0.0;
  double drop = 0.0;
};

struct sinh_law {
  static constexpr const char* name = "sinh";

  /// Slip rate [m/s] at mobilised ratio m (odd in m). Overflows to inf for beta|m| > ~710.
  static double rate(const rpt_params& p, double m) { return p.alpha * std::sinh(p.beta * m); }

  /// Natural log of the rate for m > 0, finite wherever m is (log space, theory §1.7).
  static double log_rate(const rpt_params& p, double m) {
    const double x = p.beta * m;
    // ln sinh x = x - ln 2 + log1p(-exp(-2x))
    return std::log(p.alpha) + x - std::log(2.0) + std::log1p(-std::exp(-2.0 * x));
  }

  /// m(s_dot) = asinh(s_dot/alpha)/beta with the branches of theory §1.5.
  static double inverse(const rpt_params& p, double sdot) {
    const double y = std::fabs(sdot) / p.alpha;
    double a;
    if (y > 1e4) {
      a = std::log(2.0 * y) + 0.25 / (y * y);  // asinh for large y without y^2 overflow
    } else if (y < 1e-8) {
      a = y;
    } else {
      a = std::log(y + std::sqrt(y * y + 1.0));
    }
    return std::copysign(a / p.beta, sdot);
  }

  /// Exact relaxation, theory §1.6.4: tanh(beta m1/2) = tanh(beta m0/2) exp(-C), in the
  /// u = exp(-beta m) form that never saturates. 0 <= m1 <= m0 for m0 >= 0.
  static double relax(const rpt_params& p, double m0, double c) { return step(p, m0, c).m1; }

  /// m0 - m1 with full relative precision when the drop is tiny (m0 - m1 from relax() loses
  /// it to cancellation): m0 - m1 = ln(u1/u0)/beta, u1 - u0 = e1 (1 - u0^2) / den.
  /// Returns a non-finite value when u0 underflows; the caller then uses m0 - relax().
  static double drop(const rpt_params& p, double m0, double c) { return step(p, m0, c).drop; }

  /// relax() and drop() together, sharing the transcendental functions (the hot path).
  static relax_step step(const rpt_params& p, double m0, double c) {
    const double beta = p.beta;
    const double u0 = std::exp(-beta * m0);
    const double one_minus_u0 = -std::expm1(-beta * m0);
    const double e1 = -std::expm1(-c);
    const double q = c < 0.25 ? 1.0 - e1 : std::exp(-c);  // one exp saved where 1 - e1 is exact to an ulp
    const double den = (1.0 + q) + u0 * e1;
    const double u1 = (e1 + u0 * (1.0 + q)) / den;
    relax_step r;
    r.m1 = u1 < 0.5 ? -std::log(u1) / beta : -std::log1p(-2.0 * q * one_minus_u0 / den) / beta;
    if (r.m1 > 0.5 * m0) {
      r.drop = std::log1p(e1 * one_minus_u0 * (1.0 + u0) / (den * u0)) / beta;
      if (!(r.drop >= 0.0 && r.drop <= m0)) r.drop = m0 - r.m1;  // u0 underflowed
    } else {
      r.drop = m0 - r.m1;
    }
    return r;
  }
};

struct exp_law {
  static constexpr const char* name = "exp";

  static double rate(const rpt_params& p, double m) {
    return m < p.exp_cutoff() ? 0.0 : 0.5 * p.alpha * std::exp(p.beta * m);
  }
  static double log_rate(const rpt_params& p, double m) {
    return std::log(0.5 * p.alpha) + p.beta * m;
  }
  /// m(s_dot) = ln(2 s_dot/alpha)/beta, never below 0.
  static double inverse(const rpt_params& p, double sdot) {
    if (!(sdot > 0.0)) return 0.0;
    const double m = std::log(2.0 * sdot / p.alpha) / p.beta;
    return m > 0.0 ? m : 0.0;
  }
  /// Exact solution of the guarded exp law: d(exp(-beta m))/dt is constant, so
  /// u1 = u0 + C/2; the rate is zero below m_cut, so m stops there.
  static double relax(const rpt_params& p, double m0, double c) {
    const double cut = p.exp_cutoff();
    if (m0 <= cut) return m0;
    const double u1 = std::exp(-p.beta * m0) + 0.5 * c;
    const double m1 = -std::log(u1) / p.beta;  // u1 = inf gives -inf, caught below
    return m1 > cut ? m1 : cut;
  }

  /// m0 - m1 without cancellation: ln(u1/u0)/beta = log1p(C exp(beta m0) / 2)/beta, ignoring
  /// the cut (the caller only uses it for drops far smaller than m0 - m_cut).
  static double drop(const rpt_params& p, double m0, double c) {
    if (m0 <= p.exp_cutoff()) return 0.0;
    return std::log1p(0.5 * c * std::exp(p.beta * m0)) / p.beta;
  }

  static relax_step step(const rpt_params& p, double m0, double c) {
    relax_step r;
    r.m1 = relax(p, m0, c);
    r.drop = m0 - r.m1;
    if (r.m1 > 0.5 * m0) {
      const double d = drop(p, m0, c);
      if (d >= 0.0 && d <= m0) r.drop = d;
    }
    return r;
  }
};

}  // namespace rptdem
