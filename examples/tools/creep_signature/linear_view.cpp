// creep_signature/linear_view.cpp: see linear_view.hpp.
#include "creep_signature/linear_view.hpp"

#include <algorithm>
#include <cmath>

namespace rptdem::tools {
namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

// Check points t_a, t_a + h, ..., t_b (the last one exactly t_b): the smoothed rate has no
// information on scales finer than the window, so trends are judged at that resolution.
std::vector<double> check_points(double ta, double tb, double h) {
  std::vector<double> t;
  if (!(tb > ta)) return {ta};
  const auto n = static_cast<std::size_t>(std::ceil((tb - ta) / h - 1e-9));
  for (std::size_t j = 0; j < n; ++j) t.push_back(ta + static_cast<double>(j) * h);
  t.push_back(tb);
  return t;
}

// Decreasing (sign = -1) or increasing (sign = +1) within a tolerance band: every point must
// lie beyond the running extreme of the points before it, less tol * (largest |rate|), so
// noise below the band passes and cannot accumulate into a reversed trend.
bool monotone(const std::vector<double>& r, double sign, double tol) {
  if (r.size() < 2) return false;
  double scale = 0.0;
  for (double x : r) scale = std::max(scale, std::abs(x));
  if (!(scale > 0.0) || !std::isfinite(scale)) return false;
  double extreme = sign * r.front();
  for (std::size_t j = 1; j < r.size(); ++j) {
    const double x = sign * r[j];
    if (!(x > extreme - tol * scale)) return false;
    extreme = std::max(extreme, x);
  }
  return sign * (r.back() - r.front()) > 0.0;
}

// Rows with t <= t_cut (all if t_cut is NaN) and finite y.
series cut(const std::vector<double>& t, const std::vector<double>& y, double t_cut) {
  series s;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isnan(t_cut) && t[i] > t_cut) break;
    if (std::isfinite(y[i])) {
      s.t.push_back(t[i]);
      s.y.push_back(y[i]);
    }
  }
  return s;
}

rate_view make_view(const series& s, const analysis_options& opt) {
  rate_view v;
  v.t0 = s.t.front();
  v.t1 = s.t.back();
  v.span = v.t1 - v.t0;
  v.h = 0.5 * opt.window_fraction * v.span;
  v.strain.emplace(s.t, s.y, v.h);
  const std::size_t m = opt.grid_intervals;
  v.grid_t.resize(m + 1);
  v.grid_r.resize(m + 1);
  for (std::size_t g = 0; g <= m; ++g) {
    const double t = g == m ? v.t1 : v.t0 + v.span * static_cast<double>(g) /
                                                static_cast<double>(m);
    v.grid_t[g] = t;
    v.grid_r[g] = v.strain->rate(t);
  }
  const auto it = std::min_element(v.grid_r.begin(), v.grid_r.end());
  v.g_min = static_cast<std::size_t>(it - v.grid_r.begin());
  v.rate_min = *it;
  v.t_rate_min = v.grid_t[v.g_min];
  return v;
}

double divergence_time(const rate_view& v, const analysis_options& opt) {
  if (!(v.rate_min > 0.0)) return nan;
  for (std::size_t g = v.g_min; g < v.grid_t.size(); ++g) {
    const double t = v.grid_t[g];
    if (v.grid_r[g] >= opt.divergence_factor * v.rate_min &&
        v.grid_r[g] > v.strain->rate(t - v.h))
      return t;
  }
  return nan;
}

primary_result primary(const rate_view& v, const analysis_options& opt) {
  primary_result p;
  p.evaluated = true;
  const double te = v.t0 + opt.primary_early * v.span, tm = v.t0 + opt.primary_mid * v.span;
  p.rate_early = v.strain->rate(te);
  p.rate_mid = v.strain->rate(tm);
  if (p.rate_mid > 0.0) {
    p.ratio = p.rate_early / p.rate_mid;
  } else if (p.rate_early > 0.0) {
    p.ratio_infinite = true;
  }
  std::vector<double> r;
  for (double t : check_points(te, tm, v.h)) r.push_back(v.strain->rate(t));
  p.monotone = monotone(r, -1.0, opt.monotone_tolerance);
  p.pass = p.monotone && (p.ratio_infinite || p.ratio >= opt.primary_ratio_min);
  return p;
}

secondary_result secondary(const rate_view& v, const analysis_options& opt, double reference) {
  secondary_result s;
  s.evaluated = true;
  const auto& t = v.grid_t;
  const auto& r = v.grid_r;
  const double lo = 1.0 - opt.secondary_band, hi = 1.0 + opt.secondary_band;
  double best = 0.0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    if (!(r[i] > 0.0)) continue;
    double rmin = r[i], rmax = r[i], integral = 0.0;
    for (std::size_t j = i + 1; j < t.size(); ++j) {
      rmin = std::min(rmin, r[j]);
      rmax = std::max(rmax, r[j]);
      // max/min only grows with j: once outside hi/lo no longer interval can qualify.
      if (!(rmin > 0.0) || rmax * lo > rmin * hi) break;
      integral += 0.5 * (t[j] - t[j - 1]) * (r[j] + r[j - 1]);
      const double len = t[j] - t[i];
      const double mean = integral / len;
      if (len > best && rmax <= hi * mean && rmin >= lo * mean) {
        best = len;
        s.t_begin = t[i];
        s.t_end = t[j];
        s.mean_rate = mean;
      }
    }
  }
  s.length_fraction = best / (std::isnan(reference) ? v.span : reference);
  s.pass = s.length_fraction >= opt.secondary_length_min * (1.0 - 1e-9);
  return s;
}

tertiary_result tertiary(const rate_view& v, const analysis_options& opt, double rate_min) {
  tertiary_result r;
  r.evaluated = true;
  r.rate_end = v.grid_r.back();
  if (std::isnan(rate_min)) rate_min = v.rate_min;
  if (rate_min > 0.0) r.rise_ratio = r.rate_end / rate_min;
  std::vector<double> rates;
  for (double t : check_points(v.t1 - opt.tertiary_tail * v.span, v.t1, v.h))
    rates.push_back(v.strain->rate(t));
  r.accelerating = monotone(rates, +1.0, opt.monotone_tolerance);
  r.pass = r.accelerating && r.rise_ratio >= opt.tertiary_rise_min;
  return r;
}

}  // namespace rptdem::tools
