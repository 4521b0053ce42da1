// tests/tools/helpers.hpp: stages built from the analytic curves of synthetic.hpp, and the
// criteria of theory §7.2 applied to the curves' exact rates (no smoothing), which give
// the expected values the checker's smoothed estimates are compared with.
#pragma once

#include "creep_signature/analysis.hpp"
#include "creep_signature/synthetic.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rptdem::tools::test {

inline stage_rows make_stage(const synthetic::curve& c, const std::vector<double>& t,
                             double sigma = 0.0, unsigned seed = 1, long id = 0) {
  stage_rows s;
  s.id = id;
  s.time = t;
  s.strain = synthetic::sample(c, t, sigma, seed);
  return s;
}

/// Longest interval of [0, t_end] on which the exact rate stays within +-band of its mean
/// over the interval (mean = strain increment / length, exact), as a fraction of t_end;
/// brute force on n points.
inline double exact_secondary_fraction(const synthetic::curve& c, double t_end, double band,
                                       std::size_t n = 1000) {
  std::vector<double> t(n + 1), r(n + 1);
  for (std::size_t i = 0; i <= n; ++i) {
    t[i] = t_end * static_cast<double>(i) / static_cast<double>(n);
    r[i] = c.rate(t[i]);
  }
  double best = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double lo = r[i], hi = r[i];
    for (std::size_t j = i + 1; j <= n; ++j) {
      lo = std::min(lo, r[j]);
      hi = std::max(hi, r[j]);
      const double mean = (c.strain(t[j]) - c.strain(t[i])) / (t[j] - t[i]);
      if (mean > 0.0 && hi <= (1 + band) * mean && lo >= (1 - band) * mean)
        best = std::max(best, t[j] - t[i]);
    }
  }
  return best / t_end;
}

/// The checker's rate definition applied to the exact curve: S = box mean over [t-h, t+h],
/// rate = (S(t+h) - S(t-h)) / 2h = (G(t+2h) - 2 G(t) + G(t-2h)) / 4h^2, G an antiderivative
/// of the strain (closed forms below). Valid where the windows do not touch the stage ends.
inline double antiderivative(const synthetic::curve& c, double x) {
  using k = synthetic::curve::kind;
  switch (c.k) {
    case k::log_primary: return c.a * ((c.tau + x) * std::log1p(x / c.tau) - x);
    case k::burgers: return c.a * (x + c.tau * std::exp(-x / c.tau)) + 0.5 * c.b * x * x;
    case k::linear: return 0.5 * c.b * x * x;
    case k::power: return c.a * std::pow(x, c.m + 1.0) / (c.m + 1.0);
    case k::three_stage:
      return c.a * ((c.tau + x) * std::log1p(x / c.tau) - x) + 0.5 * c.b * x * x +
             c.c * (std::pow(c.t_f - x, 1.0 - c.p) / (c.p - 1.0) - x * std::pow(c.t_f, -c.p));
  }
  return 0.0;
}
inline double smoothed_rate(const synthetic::curve& c, double t, double h) {
  return (antiderivative(c, t + 2 * h) - 2 * antiderivative(c, t) +
          antiderivative(c, t - 2 * h)) /
         (4 * h * h);
}

/// Minimum of the exact rate on [0, t_end] (fine scan) and where it is.
inline std::pair<double, double> exact_min_rate(const synthetic::curve& c, double t_end,
                                                std::size_t n = 100000) {
  double best = c.rate(0.0), at = 0.0;
  for (std::size_t i = 1; i <= n; ++i) {
    const double t = t_end * static_cast<double>(i) / static_cast<double>(n);
    if (c.rate(t) < best) {
      best = c.rate(t);
      at = t;
    }
  }
  return {best, at};
}

}  // namespace rptdem::tools::test
