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
  /// it to cancellation): m0 - m1 = ln(u1/u0)/beta, u1 - u0 = e1 (1 - u0^2) / den, with
  /// u = exp(-beta m), e1 = 1 - exp(-C), den = 1 + exp(-C) + u0 e1. Whichever of m1 and the
  /// drop is the smaller is computed directly, the other by difference.
  static double drop(const rpt_params& p, double m0, double c) { return step(p, m0, c).drop; }

  /// relax() and drop() together (the hot path): one transcendental call for a small step,
  /// three otherwise, each result to a few ulps.
  static relax_step step(const rpt_params& p, double m0, double c) {
    if (!(c > 0.0)) return {m0, 0.0};
    const double beta = p.beta;
    const rate_terms x = exp_terms(beta * m0);  // u0 = exp(-beta m0), w0 = 1 - u0
    const rate_terms y = c <= series_limit ? series_terms(c) : exp_terms(c);  // q, e1 = 1 - q
    const double den = (1.0 + y.u) + x.u * y.w;
    // u1/u0 - 1 = e1 (1 - u0^2) / (den u0); inf when u0 underflows.
    const double g = y.w * x.w * (1.0 + x.u) / (den * x.u);
    relax_step r;
    if (g <= series_limit && c <= series_limit) {  // then beta drop ~ g << beta m0
      r.drop = log1p_series(g) / beta;
      r.m1 = m0 - r.drop;
      return r;
    }
    const double u1 = (y.w + x.u * (1.0 + y.u)) / den;
    if (u1 * u1 < x.u) {  // m1 > m0/2: the drop is the accurate quantity
      r.drop = std::log1p(g) / beta;
      r.m1 = m0 - r.drop;
    } else {  // m1 <= m0/2: m1 is; 1 - u1 = 2 q w0 / den without cancellation
      r.m1 = u1 < 0.5 ? -std::log(u1) / beta : -std::log1p(-2.0 * y.u * x.w / den) / beta;
      r.drop = m0 - r.m1;
    }
    return r;
  }

 private:
  /// Below this, the series of 1 - exp(-c) and of log1p(g) below, truncated after the sixth
  /// power, are exact to 2e-19 relative (the first omitted term, z^6/7 at most).
  static constexpr double series_limit = 1e-3;

  struct rate_terms {
    double u = 1.0;  ///< exp(-z)
    double w = 0.0;  ///< 1 - exp(-z), to full relative precision
  };

  /// One call: expm1 where exp(-z) > 1/2 (its complement would cancel), exp elsewhere
  /// (where 1 - exp(-z) >= 1/2 is exact to an ulp).
  static rate_terms exp_terms(double z) {
    if (z < 0.6931471805599453) {
      const double em1 = std::expm1(-z);
      return {1.0 + em1, -em1};
    }
    const double u = std::exp(-z);
    return {u, 1.0 - u};
  }

  /// 1 - exp(-c) = c - c^2/2! + c^3/3! - ... - c^6/6!, for 0 <= c <= series_limit.
  static rate_terms series_terms(double c) {
    const double w =
        c * (1.0 - c * (1.0 / 2 - c * (1.0 / 6 - c * (1.0 / 24 - c * (1.0 / 120 - c * (1.0 / 720))))));
    return {1.0 - w, w};
  }

  /// log1p(g) = g - g^2/2 + g^3/3 - ... - g^6/6, for 0 <= g <= series_limit.
  static double log1p_series(double g) {
    return g * (1.0 - g * (1.0 / 2 - g * (1.0 / 3 - g * (1.0 / 4 - g * (1.0 / 5 - g * (1.0 / 6))))));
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
