// io/progress.hpp: the progress line of a long run, on stderr:
//
//     stage 3/5 hold  42.0%  strain 0.231%  broken 1204  8.31e+04 steps/s  ETA 0:12:05
//
// On a terminal the line is rewritten in place with '\r' at most every `tty_interval_s`
// (default 0.25 s). When stderr is not a terminal (a log file, a pipe, CI) a plain line,
// ended by '\n' and without '\r', is printed every `plain_interval_s` (default 10 s;
// --progress-interval) and at each new stage. --quiet turns it off. update() is cheap (one
// clock read when nothing is printed), so the host may call it every step.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <string_view>

namespace rptdem::io {

/// What the host reports. Fields left at their defaults are not shown.
struct progress_status {
  std::string stage{};                                        ///< e.g. "genesis", "stage 3/5"
  double fraction = std::numeric_limits<double>::quiet_NaN();  ///< [0, 1] of the stage done
  double strain = std::numeric_limits<double>::quiet_NaN();    ///< [-] shown in %
  std::int64_t broken_bonds = -1;                          ///< cumulative broken bonds
  std::int64_t step = 0;                                   ///< total steps so far
};

class progress {
 public:
  enum class mode { automatic, tty, plain };  ///< automatic: tty iff the stream is a terminal
  struct options {
    bool quiet = false;
    std::FILE* stream = stderr;
    mode style = mode::automatic;
    double tty_interval_s = 0.25;
    double plain_interval_s = 10.0;
    /// Wall-clock source in seconds; empty = std::chrono::steady_clock (tests inject one).
    std::function<double()> clock{};
  };

  progress();
  explicit progress(options o);

  /// Prints when the interval has elapsed since the last print (and always at the first
  /// call of a new stage). Steps/s is measured between prints; the ETA extrapolates the
  /// fraction done over the time spent in the current stage.
  void update(const progress_status& s);
  /// Prints the final state of a stage or run and ends the line (in a log, unless the last
  /// line already shows this stage at this step).
  void finish(const progress_status& s);
  /// Prints a message on its own line without garbling the progress line.
  void message(std::string_view text);

  /// The text of one progress line (no '\r' or '\n'); NaN rate or ETA are not shown.
  static std::string format(const progress_status& s, double steps_per_s, double eta_s);
  /// "h:mm:ss" (or "d days h:mm:ss" beyond 99 h).
  static std::string format_duration(double seconds);

  bool enabled() const noexcept { return !opt_.quiet; }
  bool is_tty() const noexcept { return tty_; }

 private:
  double now() const;
  void print(const progress_status& s, bool final_line);
  options opt_;
  bool tty_ = false;
  bool started_ = false;
  bool line_open_ = false;  // a '\r' line is on screen
  std::string stage_;
  double stage_t0_ = 0, last_t_ = 0;
  std::int64_t last_step_ = 0;
  double rate_ = std::numeric_limits<double>::quiet_NaN();
  std::size_t last_len_ = 0;
};

}  // namespace rptdem::io
