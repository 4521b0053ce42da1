// creep_signature/log_bins.cpp: see log_bins.hpp.
#include "creep_signature/log_bins.hpp"

#include "creep_signature/smoothing.hpp"
#include "creep_signature/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rptdem::tools {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Bins of ratio r from `from` up to `last`: the number of them for >= per_decade a decade.
std::size_t bins_for(double from, double to, double per_decade) {
  const double n = std::ceil(per_decade * std::log10(to / from) - 1e-9);
  return static_cast<std::size_t>(std::max(1.0, n));
}

// Rows of `time` within [a, b].
std::size_t rows_in(const std::vector<double>& time, double a, double b) {
  const auto lo = std::lower_bound(time.begin(), time.end(), a);
  const auto hi = std::upper_bound(time.begin(), time.end(), b);
  return hi > lo ? static_cast<std::size_t>(hi - lo) : 0;
}

}  // namespace

std::vector<double> log_edges(double first, double split, double last, double per_decade) {
  if (!(first > 0.0) || !(last > first) || !(per_decade > 0.0)) return {};
  const bool has_split = split > first && split < last;
  const double anchor = has_split ? split : last;
  const std::size_t n = bins_for(first, anchor, per_decade);
  const double r = std::pow(anchor / first, 1.0 / static_cast<double>(n));
  std::vector<double> e;
  for (std::size_t j = 0; j < n; ++j) e.push_back(first * std::pow(r, static_cast<double>(j)));
  e.push_back(anchor);  // exactly, not first r^n
  // Beyond the split the same ratio, up to `last`; a sliver below 1e-9 of it is dropped.
  for (double x = anchor * r; x < last * (1.0 - 1e-9); x *= r) e.push_back(x);
  if (e.back() < last) e.push_back(last);
  return e;
}

log_bins bin_rates(const std::vector<double>& time, const std::vector<double>& y, double t0,
                   const std::vector<double>& edges, std::size_t min_rows,
                   const std::vector<double>& cracks) {
  log_bins b;
  if (edges.size() < 2 || time.size() < 2) return b;
  std::vector<double> kept{edges.front()};
  for (std::size_t j = 1; j < edges.size(); ++j)
    if (rows_in(time, t0 + kept.back(), t0 + edges[j]) >= min_rows) kept.push_back(edges[j]);
  if (kept.back() != edges.back()) {
    if (kept.size() < 2) return b;  // not one bin holds min_rows rows
    kept.back() = edges.back();     // the leftover joins the last bin
  }
  b.merged = edges.size() - kept.size();
  std::vector<double> ct, cy;  // the finite crack rows
  for (std::size_t i = 0; i < cracks.size() && i < time.size(); ++i)
    if (std::isfinite(cracks[i])) {
      ct.push_back(time[i]);
      cy.push_back(cracks[i]);
    }
  const bool with_cracks = ct.size() >= 2;
  for (std::size_t j = 0; j + 1 < kept.size(); ++j) {
    const double lo = kept[j], hi = kept[j + 1], w = hi - lo;
    b.lo.push_back(lo);
    b.hi.push_back(hi);
    b.t.push_back(std::sqrt(lo * hi));
    b.rate.push_back((interpolate_linear(time, y, t0 + hi) - interpolate_linear(time, y, t0 + lo)) / w);
    if (with_cracks)
      b.crack_rate.push_back(
          (interpolate_linear(ct, cy, t0 + hi) - interpolate_linear(ct, cy, t0 + lo)) / w);
  }
  return b;
}

double rate_at(const log_bins& b, double t) {
  if (b.size() == 0) return nan;
  if (!(t > b.t.front())) return b.rate.front();
  if (!(t < b.t.back())) return b.rate.back();
  const auto k = static_cast<std::size_t>(std::upper_bound(b.t.begin(), b.t.end(), t) - b.t.begin());
  const double ta = b.t[k - 1], tb = b.t[k], ra = b.rate[k - 1], rb = b.rate[k];
  if (ra > 0.0 && rb > 0.0) {
    const double u = std::log(t / ta) / std::log(tb / ta);
    return std::exp(std::log(ra) + u * (std::log(rb) - std::log(ra)));
  }
  return ra + (rb - ra) * (t - ta) / (tb - ta);
}

double log_creep_coefficient(const std::vector<double>& time, const std::vector<double>& y,
                             double t0, const log_bins& b) {
  if (b.size() == 0) return nan;
  std::vector<double> x, e;
  for (std::size_t j = 0; j <= b.size(); ++j) {
    const double edge = j < b.size() ? b.lo[j] : b.hi.back();
    x.push_back(std::log(edge));
    e.push_back(interpolate_linear(time, y, t0 + edge));
  }
  return fit_line(x, e).slope;
}

}  // namespace rptdem::tools
