// creep_signature/linear_view.hpp: the linear-time view of a stage (theory §7.2 conventions):
// the strain smoothed by the moving window of window_fraction x its span (smoothing.hpp), its
// rate on a grid, and the criteria judged on it: the ratio-and-monotone primary test, the
// longest band of the secondary test, the rise-and-acceleration of the tertiary test, strain
// divergence. Internal to the checker (analysis.cpp, creep_phases.cpp).
#pragma once

#include "creep_signature/analysis.hpp"
#include "creep_signature/smoothing.hpp"

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace rptdem::tools {

/// Samples (t, y) in time order.
struct series {
  std::vector<double> t, y;
};

/// Rows with t <= t_cut (all if t_cut is NaN) and finite y.
series cut(const std::vector<double>& t, const std::vector<double>& y, double t_cut);

/// Everything that depends on the smoothed rate of the (possibly cut) strain series.
struct rate_view {
  double t0 = 0, t1 = 0, span = 0, h = 0;
  std::vector<double> grid_t, grid_r;
  std::optional<smoothed_history> strain;
  double rate_min = std::numeric_limits<double>::quiet_NaN();
  double t_rate_min = std::numeric_limits<double>::quiet_NaN();
  std::size_t g_min = 0;  ///< grid index of the minimum
};

/// The view of `s` (>= 2 samples, positive span): window window_fraction x span, rate on
/// grid_intervals + 1 points.
rate_view make_view(const series& s, const analysis_options& opt);

/// Check points t_a, t_a + h, ..., t_b (the last one exactly t_b).
std::vector<double> check_points(double ta, double tb, double h);

/// Decreasing (sign = -1) or increasing (sign = +1) within a band of tol x max |r|.
bool monotone(const std::vector<double>& r, double sign, double tol);

/// theory §5.6 4(i): the first grid time after the minimum where the rate is above
/// divergence_factor x the minimum and still accelerating; NaN if none.
double divergence_time(const rate_view& v, const analysis_options& opt);

/// Rate at primary_early and primary_mid x span: ratio >= primary_ratio_min and decreasing.
primary_result primary(const rate_view& v, const analysis_options& opt);

/// The longest grid interval on which the rate stays within +-secondary_band of its mean;
/// its length as a fraction of `reference` (the view's span when NaN).
secondary_result secondary(const rate_view& v, const analysis_options& opt,
                           double reference = std::numeric_limits<double>::quiet_NaN());

/// The rate at the view's end against `rate_min` (the view's minimum when NaN), and whether
/// it increases over the last tertiary_tail of the span.
tertiary_result tertiary(const rate_view& v, const analysis_options& opt,
                         double rate_min = std::numeric_limits<double>::quiet_NaN());

}  // namespace rptdem::tools
