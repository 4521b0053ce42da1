// engine/thread_team.hpp: how many OpenMP threads a step runs on. No result depends on it
// (every sum has a fixed order, engine/reduce.hpp), so the choice may follow the machine:
// a step of fewer than omp_min_items grains and contacts runs on one thread, and a larger
// one on whichever of 1 and omp_get_max_threads() threads (at most one per processor) its
// own recent steps ran faster with. On a shared machine a team waits at every barrier for
// its slowest thread, and a thread the kernel has descheduled can hold a step for a whole
// time slice: 2 threads then run slower than 1, and only a measurement tells
// (docs/performance.md).
//
// The measurement runs in windows of at least window_s of step time and min_steps steps;
// steps that rebuilt the neighbour list are not counted (they are slower with any team),
// nor is the first step on a team (it wakes its threads). After `hold` windows on the
// chosen team, the other team is probed: it ends as soon as its steps are `lost` times
// slower than the chosen team's last window, and otherwise runs a window, followed by one
// more on the chosen team unless the probe won clearly. The team of N wins if it takes less
// than `margin` of the time of 1: N cores of a shared machine must save a tenth of the time.
// The hold doubles up to hold_max while the choice stands, and is long enough that the
// probes cost at most `budget` of the run however slow the other team is; it ends early when
// a window is `lost` times slower or faster than at the decision (other work started or
// stopped).
#pragma once

#include "engine/reduce.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

namespace rptdem::engine {

/// Off: every step above the cutoff runs on omp_get_max_threads() threads (the tests of the
/// threaded paths, benchmarks of a fixed team). On unless the environment sets
/// RPTDEM_ADAPT_THREADS=0.
inline bool adapt_threads = [] {
  const char* v = std::getenv("RPTDEM_ADAPT_THREADS");
  return v == nullptr || std::string_view(v) != "0";
}();

class thread_team {
 public:
  static constexpr double window_s = 0.02;      ///< step time per window [s]
  static constexpr std::uint32_t min_steps = 3;
  static constexpr std::uint32_t hold_min = 4;  ///< windows
  static constexpr std::uint32_t hold_max = 256;
  static constexpr double margin = 0.9;   ///< N threads must take < margin x 1's time
  static constexpr double lost = 1.5;     ///< a probe this much slower ends at once
  static constexpr double budget = 0.02;  ///< share of the run the probes may cost

  /// The team of the next step for `items` grains or contacts (whichever is more).
  int size(std::size_t items) {
    const int asked = omp_get_max_threads();
    timing_ = false;
    if (asked < 2 || static_cast<std::int64_t>(items) < omp_min_items) return 1;
    if (!adapt_threads) return asked;
    if (asked != asked_) {
      // More threads than processors only wait for each other at the barriers.
      asked_ = asked;
      restart(std::min(asked, std::max(1, omp_get_num_procs())));
    }
    if (max_ < 2) return 1;
    timing_ = true;
    return current_;
  }
  /// The team the last size() chose when it was measuring, else 1 (serial helpers follow it).
  int current() const { return timing_ ? current_ : 1; }

  /// The step just run took `seconds`; `counted` false for a step that rebuilt the list.
  void took(double seconds, bool counted) {
    if (!timing_ || !counted) return;
    if (phase_ == phase::probe) {
      probe_cost_ += seconds;
      ++probe_steps_;
      if (probe_cost_ > lost * ref_ * probe_steps_) return decide(ref_, probe_cost_ / probe_steps_);
    }
    if (skip_) {
      skip_ = false;
      return;
    }
    sum_ += seconds;
    ++n_;
    if (sum_ >= window_s && n_ >= min_steps) end_window(sum_ / n_);
  }

  /// Seconds per step on 1 and on the full team at the last decision (0: none yet).
  double serial_step() const { return t_one_; }
  double team_step() const { return t_team_; }

 private:
  enum class phase : std::uint8_t { hold, probe, trail };

  int asked_ = 0;    // omp_get_max_threads() the choice was made for
  int max_ = 0;      // the full team: asked_, at most one per processor
  int best_ = 1;     // the chosen team
  int current_ = 1;  // the team of the window being measured
  phase phase_ = phase::hold;
  std::uint32_t left_ = 1;  // hold windows before the next probe
  std::uint32_t min_left_ = 0;  // hold windows the last probe's cost asks for
  std::uint32_t since_ = 0;     // hold windows since the last decision
  std::uint32_t hold_ = hold_min;
  double sum_ = 0.0;  // step time of this window [s]
  std::uint32_t n_ = 0;
  double ref_ = 0.0;    // the chosen team's last window [s per step]
  double chosen_ = 0.0;  // the chosen team at the decision [s per step]
  double probe_ = 0.0;  // the probe's window [s per step]
  double probe_cost_ = 0.0;  // all the probe's steps [s]
  std::uint32_t probe_steps_ = 0;
  double t_one_ = 0.0, t_team_ = 0.0;
  bool timing_ = false;
  bool skip_ = true;

  void restart(int max) {
    max_ = max;
    best_ = max;  // start from what was asked for
    chosen_ = 0.0;
    hold_ = hold_min;
    t_one_ = t_team_ = 0.0;
    run(best_, phase::hold);
    left_ = 1;
  }
  // The next windows run on team t; the first step on a team of several is not counted.
  void run(int t, phase p) {
    skip_ = t > 1 && t != current_;
    current_ = t;
    phase_ = p;
    sum_ = 0.0;
    n_ = 0;
  }
  int other(int t) const { return t == 1 ? max_ : 1; }

  void end_window(double per_step) {
    switch (phase_) {
      case phase::hold:
        // A window far from the decision's: the machine changed, probe now (within the budget).
        ++since_;
        if (--left_ > 0 && !(since_ >= min_left_ && (per_step > lost * chosen_ ||
                                                       lost * per_step < chosen_)))
          return run(best_, phase::hold);
        ref_ = per_step;
        probe_cost_ = 0.0;
        probe_steps_ = 0;
        return run(other(best_), phase::probe);
      case phase::probe:
        probe_ = per_step;
        if (lost * probe_ < ref_) return decide(ref_, probe_);  // a clear win
        return run(best_, phase::trail);
      case phase::trail:
        return decide(0.5 * (ref_ + per_step), probe_);
    }
  }

  // The chosen team took `chosen` and the other `probed` seconds per step.
  void decide(double chosen, double probed) {
    const double one = best_ == 1 ? chosen : probed;
    const double team = best_ == 1 ? probed : chosen;
    t_one_ = one;
    t_team_ = team;
    const int pick = team < margin * one ? max_ : 1;
    chosen_ = pick == 1 ? one : team;
    hold_ = pick == best_ ? std::min(2 * hold_, hold_max) : hold_min;
    best_ = pick;
    // Hold long enough that the next probe, as costly as this one, stays within the budget.
    const double cost = std::max(probe_cost_, probe_steps_ * std::max(one, team));
    min_left_ = static_cast<std::uint32_t>(std::ceil(cost / (budget * window_s)));
    left_ = std::max(hold_, min_left_);
    since_ = 0;
    run(best_, phase::hold);
  }
};

}  // namespace rptdem::engine
