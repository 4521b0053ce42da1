// creep_signature/stats.hpp: the few statistics the checker's criteria use.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

namespace rptdem::tools {

/// The median (mean of the two middle values for an even count); NaN when empty.
double median(std::vector<double> v);

/// Spearman rank correlation (average ranks for ties); NaN if either series is constant or
/// the sizes differ or are < 3.
double rank_correlation(const std::vector<double>& a, const std::vector<double>& b);

/// The least-squares line y = slope x + intercept and its R^2 (the squared Pearson
/// correlation; NaN for a constant y). slope and intercept are NaN with fewer than 2 points
/// or a constant x.
struct line_fit {
  double slope = std::numeric_limits<double>::quiet_NaN();
  double intercept = std::numeric_limits<double>::quiet_NaN();
  double r2 = std::numeric_limits<double>::quiet_NaN();
  std::size_t points = 0;
};
line_fit fit_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace rptdem::tools
