// creep_signature/smoothing.hpp: the time-based moving window of theory §7 and the
// strain rate by central differences on the smoothed history.
// Time-based: the window holds the piecewise-linear interpolant of the samples over
// [t-h, t+h], not the samples that fall in it, so uneven sampling does not weight dense
// stretches more. Inside the series the smoothed value is the window mean. Near an end the
// window is cut to [t0, t+h] or [t-h, tN] and the value is that of the least-squares line
// over the cut window at t (for a symmetric window the two coincide): a linear history is
// reproduced exactly everywhere, and the ends keep a window of at least h, so noise is not
// passed through unsmoothed there (a shrinking symmetric window would do that).
#pragma once

#include <cstddef>
#include <vector>

namespace rptdem::tools {

/// The piecewise-linear interpolant of the samples (t, y) at x, clamped to the end values;
/// `t` non-decreasing and not empty, `y` the same size.
double interpolate_linear(const std::vector<double>& t, const std::vector<double>& y, double x);

class smoothed_history {
 public:
  /// `t` non-decreasing with t.back() > t.front(), `y` the same size, finite;
  /// `half_window` h > 0 in the unit of t. Throws std::invalid_argument otherwise.
  smoothed_history(const std::vector<double>& t, const std::vector<double>& y,
                   double half_window);

  /// Smoothed value S(t) (window mean inside, least-squares line near the ends);
  /// t is clamped to [t0, tN].
  double value(double t) const;

  /// The unsmoothed piecewise-linear interpolant of the samples at t, clamped to [t0, tN]
  /// (differences of it measure strains across a fast transient that a window would blur).
  double raw(double t) const { return y0_ + interpolate(t - t0_); }

  /// dS/dt by central differences: (S(b) - S(a)) / (b - a), a = max(t0, t-h),
  /// b = min(tN, t+h); one-sided at the ends.
  double rate(double t) const;

  double t_begin() const { return t0_; }
  double t_end() const { return t0_ + tau_.back(); }
  double half_window() const { return h_; }

 private:
  double interpolate(double tau) const;  // tau = t - t0
  double value_rel(double tau) const;

  double t0_;
  double y0_;
  double h_;
  std::vector<double> tau_;  // times relative to t0: precision with large clock offsets
  std::vector<double> y_;    // values relative to y0: precision with large accumulated strain
};

}  // namespace rptdem::tools
