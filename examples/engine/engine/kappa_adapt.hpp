// engine/kappa_adapt.hpp: an adaptive RPT time scale kappa for a creep stage. theory §1.6.5
// maps DEM time to RPT time by dt_RPT = kappa dt_DEM, an identity only while the assembly is
// quasi-static; 5.6 item 5 says what to do when it is not: "R_u < 1e-3 outside tertiary creep;
// if not, reduce kappa". A fixed kappa large enough for a slow stage makes a fast one (late
// creep, tertiary) outrun the walls: the servo falls behind its target and the strain rate is
// capped by the platen speed, which hides the tertiary acceleration. This controller lowers
// kappa while a quasi-static utilisation (default R_u / 1e-3) exceeds 1 and raises it again
// when the utilisation falls below `low`, within [kappa_min, kappa_max]. Lab time stays exact:
// t_RPT accumulates kappa dt step by step, whatever kappa is.
// R_u alone does not make a hold quasi-static: slow creep leaves R_u tiny while the assembly
// still needs a few wave transits (relax_time of mechanical time) to follow it, which at kappa
// is kappa relax_time of RPT time. 1.6.5 asks that relaxation << creep time; the creep time
// of a hold is the time since it began (log-time creep), so the optional lag cap keeps
// kappa relax_time <= lag_fraction (t_RPT - t_start). The cap grows with the hold, so
// kappa follows it smoothly instead of in factor-of-2 jumps, each of which would make the
// lab-time strain rate jump too.
#pragma once

#include "rptdem/core/parameter_error.hpp"

#include <cstdint>
#include <functional>
#include <limits>

namespace rptdem::engine {

template <class Sim>
struct kappa_adapt {
  double kappa_max = 0.0;          ///< > 0 enables the controller; the upper bound [-]
  double kappa_min = 1.0;          ///< lower bound [-]
  double factor = 2.0;             ///< kappa is multiplied or divided by this per decision [-]
  double low = 0.25;               ///< raise kappa when the mean utilisation is below this [-]
  std::uint64_t every = 500;       ///< steps per decision (longer than a wave transit) [-]
  std::uint64_t sample_every = 10; ///< steps between utilisation samples [-]
  double lag_fraction = 0.0;       ///< > 0 enables the lag cap: relaxation / hold time [-]
  double relax_time = 0.0;         ///< mechanical time the assembly needs to follow a change [s]
  /// Quasi-static utilisation, > 1 means too fast. Empty: R_u / 1e-3 (theory §5.6).
  std::function<double(const Sim&)> utilisation;

  bool enabled() const { return kappa_max > 0.0; }

  void validate() const {
    check::positive("kappa_adapt.kappa_min", kappa_min, "-");
    if (!(kappa_max >= kappa_min))
      throw parameter_error("kappa_adapt.kappa_max", kappa_max, "-", "must be >= kappa_min");
    if (!(factor > 1.0)) throw parameter_error("kappa_adapt.factor", factor, "-", "must be > 1");
    check::in_range("kappa_adapt.low", low, "-", 0.0, 1.0);
    if (every == 0) throw parameter_error("kappa_adapt.every", 0.0, "steps", "must be > 0");
    if (sample_every == 0 || sample_every > every)
      throw parameter_error("kappa_adapt.sample_every", static_cast<double>(sample_every), "steps",
                            "must lie in [1, every]");
    check::non_negative("kappa_adapt.lag_fraction", lag_fraction, "-");
    if (lag_fraction > 0.0) check::positive("kappa_adapt.relax_time", relax_time, "s");
  }

  bool lag_capped() const { return lag_fraction > 0.0; }

  /// The largest kappa whose relaxation time in RPT time, kappa relax_time, is within
  /// lag_fraction of the RPT time since the hold began; +inf without the cap.
  double lag_cap(double t_rpt_since_start) const {
    if (!lag_capped()) return std::numeric_limits<double>::infinity();
    return lag_fraction * t_rpt_since_start / relax_time;
  }

  /// The kappa a stage starts at: the lag cap is 0 at the start, so kappa_min; else clamped.
  double start(double kappa) const { return lag_capped() ? kappa_min : clamp(kappa); }

  /// next() limited by the lag cap, never below kappa_min.
  double next(double kappa, double mean_utilisation, double t_rpt_since_start) const {
    const double k = next(kappa, mean_utilisation);
    const double cap = lag_cap(t_rpt_since_start);
    return k > cap ? clamp(cap) : k;
  }

  double measure(const Sim& s) const {
    return utilisation ? utilisation(s) : s.unbalanced_ratio() / 1e-3;
  }

  /// The next kappa from the current one and the window's mean utilisation.
  double next(double kappa, double mean_utilisation) const {
    if (mean_utilisation > 1.0) return clamp(kappa / factor);
    if (mean_utilisation < low) return clamp(kappa * factor);
    return clamp(kappa);
  }

  /// Clamps a starting kappa into the bounds.
  double clamp(double kappa) const {
    return kappa < kappa_min ? kappa_min : (kappa > kappa_max ? kappa_max : kappa);
  }
};

}  // namespace rptdem::engine
