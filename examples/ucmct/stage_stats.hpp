// stage_stats.hpp: the per-stage numbers of a creep stage from its recorded (t, strain,
// stress, R_u) rows (theory §7 conventions): instantaneous strain (until the platen
// stress first comes within a tolerance of the stage stress and the specimen has settled
// under it), creep strain (from then on), and the
// minimum of the smoothed strain rate, by central differences over a window of a few per
// cent of the hold, on a uniform resampling (rows are unevenly spaced).
#pragma once

#include "creep_signature/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace ucmct {

struct sample_row {
  double t = 0.0;       ///< lab time [h]
  double strain = 0.0;  ///< axial strain [-]
  double stress = std::numeric_limits<double>::quiet_NaN();  ///< platen stress [Pa]
  double ru = std::numeric_limits<double>::quiet_NaN();      ///< unbalanced-force ratio [-]
};

struct stage_numbers {
  double instantaneous_strain = 0.0;  ///< strain gained until the load is reached [-]
  double creep_strain = 0.0;          ///< strain gained under the load [-]
  double min_rate_per_h = std::numeric_limits<double>::quiet_NaN();  ///< [1/h]
  double t_min_rate_h = std::numeric_limits<double>::quiet_NaN();    ///< from stage start [h]
};

/// Linear interpolation of the rows (sorted by t) at time t.
inline double interpolate(const std::vector<sample_row>& r, double t) {
  if (r.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (t <= r.front().t) return r.front().strain;
  if (t >= r.back().t) return r.back().strain;
  const auto it = std::lower_bound(r.begin(), r.end(), t,
                                   [](const sample_row& a, double v) { return a.t < v; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  return b.t > a.t ? a.strain + (b.strain - a.strain) * (t - a.t) / (b.t - a.t) : b.strain;
}

/// Smoothed rate on `n` uniform intervals of [t0, t1], central differences over +-window/2
/// (one-sided at the ends). Returns (time, rate) pairs.
inline std::vector<sample_row> smoothed_rate(const std::vector<sample_row>& r, double t0, double t1,
                                             double window, int n = 200) {
  std::vector<sample_row> out;
  if (!(t1 > t0) || n < 2) return out;
  const double h = 0.5 * window;
  for (int k = 0; k <= n; ++k) {
    const double t = t0 + (t1 - t0) * k / n;
    const double a = std::max(t0, t - h), b = std::min(t1, t + h);
    if (!(b > a)) continue;
    out.push_back({t, (interpolate(r, b) - interpolate(r, a)) / (b - a)});
  }
  return out;
}

/// The rows as the creep-signature checker's stage rows, from t_start on, with the stage
/// stress `target` as the target column: where a hold starts is the checker's definition
/// (creep_signature/analysis.hpp), one for the run's summary and for its check.
inline rptdem::tools::stage_rows checker_rows(const std::vector<sample_row>& r, double t_start,
                                              double target) {
  rptdem::tools::stage_rows s;
  for (const auto& p : r) {
    if (p.t < t_start) continue;
    s.time.push_back(p.t);
    s.strain.push_back(p.strain);
    s.stress.push_back(p.stress);
    s.stress_target.push_back(target);
    s.unbalanced.push_back(p.ru);
  }
  return s;
}

/// When the stage's load is on: the first row at or after t_start whose stress is within
/// tol x |target| of the stage stress (tools::load_on_time). A servo platen lags its ramp, so
/// the end of the load step (t_ramp) can come before the stress is there (the rest of the
/// loading would then count as creep), or after it (a little creep at the ramp's kappa would
/// count as instantaneous). t_ramp when no row qualifies (no stress recorded, or never
/// reached).
inline double load_reached(const std::vector<sample_row>& r, double t_start, double t_ramp,
                           double target, double tol) {
  const double t = rptdem::tools::load_on_time(checker_rows(r, t_start, target), tol);
  return std::isnan(t) ? t_ramp : t;
}

/// When the specimen has settled under the stage's load: the first row at or after t_load
/// (load_reached()) and before t_end with R_u <= static_ratio (tools::settled_time). A load
/// step of a few wave transits leaves the specimen out of equilibrium: it rings down (a
/// strain overshoot), and the bonds the new load breaks break in a cascade over thousands of
/// steps, at the hold's lowest kappa, so in a negligible RPT time. That response is
/// rate-independent: in a slow lab loading it is part of the instantaneous strain, so the
/// creep strain starts here. NaN when static_ratio is 0 or no row qualifies (a stage that
/// goes from its load step to failure).
inline double settled(const std::vector<sample_row>& r, double t_load, double t_end,
                      double static_ratio) {
  return rptdem::tools::settled_time(checker_rows(r, t_load, std::nan("")), t_load, t_end,
                                     static_ratio);
}

/// Numbers of one stage from its rows: stage start t_start, hold start t_hold (settled(),
/// or load_reached() when the stage never settles), stage end t_end.
inline stage_numbers stage_summary(const std::vector<sample_row>& r, double t_start, double t_hold,
                                   double t_end, double window_fraction = 0.05) {
  stage_numbers s;
  if (r.size() < 2) return s;
  const double e0 = interpolate(r, t_start), e1 = interpolate(r, t_hold), e2 = interpolate(r, t_end);
  s.instantaneous_strain = e1 - e0;
  s.creep_strain = e2 - e1;
  const auto rate = smoothed_rate(r, t_hold, t_end, window_fraction * (t_end - t_hold));
  for (const auto& p : rate)
    if (!(p.strain >= s.min_rate_per_h)) {
      s.min_rate_per_h = p.strain;
      s.t_min_rate_h = p.t - t_start;
    }
  return s;
}

}  // namespace ucmct
