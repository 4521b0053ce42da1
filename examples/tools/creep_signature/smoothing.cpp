// creep_signature/smoothing.cpp: see smoothing.hpp.
#include "creep_signature/smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rptdem::tools {

smoothed_history::smoothed_history(const std::vector<double>& t, const std::vector<double>& y,
                                   double half_window)
    : t0_(t.empty() ? 0.0 : t.front()), y0_(y.empty() ? 0.0 : y.front()), h_(half_window) {
  if (t.size() < 2 || t.size() != y.size())
    throw std::invalid_argument("smoothed_history: need >= 2 samples of equal length");
  if (!(t.back() > t.front()) || !(half_window > 0.0) || !std::isfinite(half_window))
    throw std::invalid_argument("smoothed_history: zero time span or bad window");
  tau_.reserve(t.size());
  y_.reserve(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0 && t[i] < t[i - 1])
      throw std::invalid_argument("smoothed_history: times must be non-decreasing");
    if (!std::isfinite(y[i])) throw std::invalid_argument("smoothed_history: non-finite value");
    tau_.push_back(t[i] - t0_);
    y_.push_back(y[i] - y0_);
  }
}

double interpolate_linear(const std::vector<double>& t, const std::vector<double>& y, double x) {
  if (x <= t.front()) return y.front();
  if (x >= t.back()) return y.back();
  // First sample strictly after x; the segment [k-1, k] has positive width.
  const auto k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin());
  const double a = t[k - 1], b = t[k];
  return y[k - 1] + (y[k] - y[k - 1]) * (x - a) / (b - a);
}

double smoothed_history::interpolate(double tau) const { return interpolate_linear(tau_, y_, tau); }

double smoothed_history::value_rel(double tau) const {
  const double span = tau_.back();
  tau = std::clamp(tau, 0.0, span);
  const double a = std::max(0.0, tau - h_), b = std::min(span, tau + h_);
  // Moments of the interpolant over [a, b] about the window centre c, segment by segment
  // (the interpolant is linear on each: the trapezoid gives int y, Simpson int u y exactly).
  const double c = 0.5 * (a + b);
  double m0 = 0.0, m1 = 0.0;
  auto add = [&](double p, double yp, double q, double yq) {
    const double len = q - p;
    if (!(len > 0.0)) return;
    m0 += 0.5 * len * (yp + yq);
    const double up = p - c, uq = q - c;
    m1 += len / 6.0 * (up * yp + (up + uq) * (yp + yq) + uq * yq);
  };
  auto first = static_cast<std::size_t>(
      std::upper_bound(tau_.begin(), tau_.end(), a) - tau_.begin());  // first sample > a
  double p = a, yp = interpolate(a);
  for (std::size_t k = first; k < tau_.size() && tau_[k] < b; ++k) {
    add(p, yp, tau_[k], y_[k]);
    p = tau_[k];
    yp = y_[k];
  }
  add(p, yp, b, interpolate(b));
  const double w = b - a;
  const double mean = m0 / w;
  const double slope = m1 / (w * w * w / 12.0);  // least squares: int u y / int u^2
  return mean + slope * (tau - c);
}

double smoothed_history::value(double t) const { return y0_ + value_rel(t - t0_); }

double smoothed_history::rate(double t) const {
  const double span = tau_.back();
  const double tau = std::clamp(t - t0_, 0.0, span);
  const double a = std::max(0.0, tau - h_);
  const double b = std::min(span, tau + h_);
  return (value_rel(b) - value_rel(a)) / (b - a);
}

}  // namespace rptdem::tools
