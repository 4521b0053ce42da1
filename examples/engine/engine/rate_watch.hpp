// engine/rate_watch.hpp: the on-line strain rate of a creep stage and the rate criterion of
// creep failure, theory §5.6 step 4(i): "strain rate > 100 x minimum stage rate and still
// accelerating". The rate is the secant over a trailing window in lab time (theory §7 smooths
// over 2 % of the stage duration). A burst of bond breaks is a step in strain, so the secant
// over it is a plateau one window long that then falls; a tertiary keeps rising. Hence the
// criterion: above factor x the minimum for at least one full window, and still rising. In a
// near-steady secondary the windowed strain increase is at the level of the strain noise, so
// the minimum can be almost zero and noise a hundred times it: a window counts as above only
// when its strain increase also exceeds `strain_floor`.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>

namespace rptdem::engine {

class rate_watch {
 public:
  /// window: trailing window [time unit of add()]; factor: failure when rate > factor x min;
  /// strain_floor: the least strain increase over a window that can count as above [-].
  rate_watch(double window, double factor, double strain_floor = 0.0)
      : window_(window), factor_(factor), floor_(strain_floor) {}

  /// Adds a sample (t increasing) and returns true when the rate criterion holds.
  bool add(double t, double strain) {
    samples_.push_back({t, strain});
    while (samples_.size() > 2 && samples_[1].t <= t - window_) samples_.pop_front();
    const auto& a = samples_.front();
    if (t - a.t < window_) return false;  // no full window yet
    const double rate = (strain - a.strain) / (t - a.t);
    const double previous = rate_;
    rate_ = rate;
    if (rate > 0.0 && rate < min_) min_ = rate;
    const bool above = factor_ > 0.0 && min_ < std::numeric_limits<double>::infinity() &&
                       rate > factor_ * min_ && strain - a.strain > floor_;
    if (!above) above_since_ = std::numeric_limits<double>::quiet_NaN();
    else if (std::isnan(above_since_)) above_since_ = t;
    return above && t - above_since_ >= window_ && rate > previous;
  }

  double rate() const { return rate_; }          ///< last windowed rate [strain / time]
  double min_rate() const { return min_; }       ///< smallest positive windowed rate so far

  /// The whole state to a checkpoint archive and back (io/checkpoint.hpp put/get), so a
  /// stage restarted mid-way keeps its window and minimum and trips at the same sample.
  template <class W>
  void save(W& w) const {
    w.put(window_); w.put(factor_); w.put(floor_); w.put(rate_); w.put(min_); w.put(above_since_);
    w.put(static_cast<std::uint64_t>(samples_.size()));
    for (const auto& x : samples_) {
      w.put(x.t); w.put(x.strain);
    }
  }
  template <class R>
  void load(R& r) {
    r.get(window_); r.get(factor_); r.get(floor_); r.get(rate_); r.get(min_); r.get(above_since_);
    std::uint64_t n = 0;
    r.get(n);
    samples_.clear();
    for (std::uint64_t k = 0; k < n; ++k) {  // a corrupt count ends at the payload's end
      sample x{};
      r.get(x.t); r.get(x.strain);
      samples_.push_back(x);
    }
  }

 private:
  struct sample {
    double t, strain;
  };
  double window_, factor_, floor_;
  std::deque<sample> samples_;
  double rate_ = std::numeric_limits<double>::quiet_NaN();
  double min_ = std::numeric_limits<double>::infinity();
  double above_since_ = std::numeric_limits<double>::quiet_NaN();  ///< t the rate went above
};

}  // namespace rptdem::engine
