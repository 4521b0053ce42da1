// engine/servo_watch.hpp: the servo criterion of creep failure, theory §5.6 step 4(ii)
// and 5.4: the servo cannot hold the stage load. Once the stress has reached `ratio` x the
// target, the lab time it then spends below that level is summed; the stage has failed when
// the sum exceeds `limit`. Lab time, not steps: with an adaptive kappa one step is anything
// from a fraction of a millisecond (crack cascades at the kappa floor) to minutes of lab
// time, so a step count says nothing about how long the load was lost.
#pragma once

namespace rptdem::engine {

class servo_watch {
 public:
  /// ratio: share of the target below which the load counts as lost [-];
  /// limit: lab time below it that fails the stage [time unit of add()].
  servo_watch(double ratio, double limit) : ratio_(ratio), limit_(limit) {}

  /// Adds a check at lab time t (increasing) with stress q and target q_target; the interval
  /// since the previous check counts as below when q is. Returns true when the stage failed.
  /// held_ is only ever set by a check, so an interval is counted only after a first one.
  bool add(double t, double q, double q_target) {
    if (q >= ratio_ * q_target) held_ = true;
    else if (held_) below_ += t - last_t_;
    last_t_ = t;
    return below_ > limit_;
  }

  double time_below() const { return below_; }  ///< lab time below ratio x target so far
  bool held() const { return held_; }           ///< the stress has reached ratio x target

  /// The whole state to a checkpoint archive and back (io/checkpoint.hpp put/get).
  template <class W>
  void save(W& w) const {
    w.put(ratio_); w.put(limit_); w.put(below_); w.put(last_t_); w.put(held_);
  }
  template <class R>
  void load(R& r) {
    r.get(ratio_); r.get(limit_); r.get(below_); r.get(last_t_); r.get(held_);
  }

 private:
  double ratio_, limit_;
  double below_ = 0.0;
  double last_t_ = 0.0;
  bool held_ = false;
};

}  // namespace rptdem::engine
