// creep_signature/log_bins.hpp: strain rates on log-spaced time bins (theory §7.2
// conventions). A hold's creep decays over decades of time, and its bond breaks lift the rate
// locally; binned in log time the decay is clear and a power law ε̇ ∝ t^-p is a straight line
// of slope -p. t is the time since the hold's settled start t0.
//
// Each bin's rate is its strain increment over its width, from the piecewise-linear
// interpolant of the rows (as the creep strain is measured), so the bins of a power law give
// exactly rate(centre) x a constant that is the same for every bin of the same width ratio:
// the fitted exponent is the law's.
#pragma once

#include <cstddef>
#include <vector>

namespace rptdem::tools {

/// Bin edges from `first` to `last` (times since t0, 0 < first < last): evenly spaced in log
/// time at a ratio that gives at least `per_decade` bins per decade and an edge exactly at
/// `split` when first < split < last (the edge the primary criterion ends at). The last edge
/// is `last` itself (the last bin may be narrower). Empty when !(last > first).
std::vector<double> log_edges(double first, double split, double last, double per_decade);

struct log_bins {
  std::vector<double> lo, hi;        ///< [time] edges, time since t0
  std::vector<double> t;             ///< [time] geometric centre sqrt(lo hi)
  std::vector<double> rate;          ///< [1/time] strain increment / width
  std::vector<double> crack_rate;    ///< [1/time] dN/dt on the same bins; empty without cracks
  std::size_t merged = 0;            ///< bins joined with a neighbour for too few rows
  std::size_t size() const { return t.size(); }
};

/// The rates of y (rows at `time`, sorted, finite) on `edges` (times since t0). A bin with
/// fewer than `min_rows` rows inside it (edges included) is joined to the next one (the last
/// to the one before), so no rate is a single segment's slope spread over several bins.
/// `cracks` (same rows, NaN allowed) is binned on the final edges when not empty.
log_bins bin_rates(const std::vector<double>& time, const std::vector<double>& y, double t0,
                   const std::vector<double>& edges, std::size_t min_rows,
                   const std::vector<double>& cracks = {});

/// The binned rate at time t since t0: interpolated between bin centres, in log-log where
/// both neighbours are positive (exact for a power law), linearly otherwise; the nearest
/// bin's rate outside the centres. NaN when there is no bin.
double rate_at(const log_bins& b, double t);

/// The log-creep coefficient dε/d ln t: the least-squares slope of the strain at the bin
/// edges against ln(edge). For ε = a ln(t/τ) it is a. NaN with fewer than 2 edges.
double log_creep_coefficient(const std::vector<double>& time, const std::vector<double>& y,
                             double t0, const log_bins& b);

}  // namespace rptdem::tools
