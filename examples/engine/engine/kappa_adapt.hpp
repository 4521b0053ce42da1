// engine/kappa_adapt.hpp: the adaptive RPT time scale kappa of a creep stage (theory §1.6.5,
// §7.2.0). dt_RPT = kappa dt_DEM maps DEM time to RPT time, an identity only while the
// assembly is quasi-static. Two limits set kappa:
// - the utilisation rule (theory §5.6 item 5): kappa is divided by `factor` while the mean
//   quasi-static utilisation (default R_u / 1e-3) of a window exceeds 1 and multiplied by it
//   while the utilisation is below `low`;
// - the lag cap: the assembly needs relax_time of mechanical time (a few wave transits) to
//   follow a change, which at kappa is kappa relax_time of RPT time. That lag must stay a
//   small share of the current creep time scale tau:
//       kappa relax_time <= lag_fraction tau,   tau = min(t, eps / eps_dot)
//   where t is the time since the stage settled (the creep time of a decelerating hold,
//   whose rate falls like a power of t), eps the creep strain since then and eps_dot its
//   current rate. Once the rate rises, eps / eps_dot falls below t, and so does the rise
//   time of the rate, eps_dot / eps_ddot, which tends to the remaining time before a
//   rupture: tau is the least of the three, so tertiary creep is followed at a falling
//   kappa. A cap on t alone cannot follow an acceleration.
// Rates are measured between anchors of (t, eps) at least lag_fraction tau and one
// relaxation apart, so their own lag is of the order of the controller's.
// A dynamic collapse is a failure event, not creep: the utilisation stays above 1 with kappa
// at its floor (set by the rule, not by the lag cap) for collapse_windows windows after the
// stage had settled. While it lasts its onset (time and strain) is kept, so that a host whose
// stage fails in it reports that strain apart from creep. Lab time stays exact whatever kappa does: t_RPT accumulates
// kappa dt step by step.
#pragma once

#include "rptdem/core/parameter_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

namespace rptdem::engine {

/// What the controller remembers within one stage; the protocol checkpoints it.
struct kappa_memory {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double kappa = 0.0;          ///< the last decision; 0 = not adapting [-]
  double sum = 0.0;            ///< utilisation summed over the window [-]
  std::uint64_t n = 0;         ///< samples in the window
  std::uint64_t changes = 0;   ///< kappa changes in the stage
  bool settled = false;        ///< the stage has been quasi-static for a window
  double t_settled = nan;      ///< RPT time since the stage start when it first was [s]
  double e_settled = nan;      ///< strain then [-]
  double t_a = nan, e_a = nan; ///< rate anchor: the rate is taken from here [s], [-]
  double t_b = nan, e_b = nan; ///< the next anchor [s], [-]
  double time_scale = nan;     ///< the last creep time scale tau [s]
  double rise_time = std::numeric_limits<double>::infinity();  ///< of a rising rate [s]
  std::uint32_t over = 0;      ///< consecutive windows over the limit at the floor
  double over_t = nan, over_e = nan;          ///< when and where that run of windows began
  double collapse_t = nan, collapse_e = nan;  ///< onset of the collapse in force [s], [-]
  double last_t = 0.0, last_e = nan;          ///< the previous decision's time [s] and strain

  /// The stage is collapsing now (its onset in collapse_t, collapse_e).
  bool collapsed() const { return !std::isnan(collapse_t); }
};

template <class Sim>
struct kappa_adapt {
  double kappa_max = 0.0;          ///< > 0 enables the controller; the upper bound [-]
  double kappa_min = 1.0;          ///< the floor [-]
  double factor = 2.0;             ///< kappa is multiplied or divided by this per decision [-]
  double low = 0.25;               ///< raise kappa when the mean utilisation is below this [-]
  std::uint64_t every = 500;       ///< steps per decision (longer than a wave transit) [-]
  std::uint64_t sample_every = 10; ///< steps between utilisation samples [-]
  double lag_fraction = 0.0;       ///< > 0 enables the lag cap: relaxation / creep time [-]
  double relax_time = 0.0;         ///< mechanical time the assembly needs to follow a change [s]
  std::uint32_t collapse_windows = 10;  ///< windows over the limit at the floor: collapse
  /// Quasi-static utilisation, > 1 means too fast. Empty: R_u / 1e-3 (theory §5.6).
  std::function<double(const Sim&)> utilisation;
  /// The creep strain measure of the rate time scale [-]. Empty: tau = t alone.
  std::function<double(const Sim&)> strain;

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
    if (collapse_windows == 0)
      throw parameter_error("kappa_adapt.collapse_windows", 0.0, "windows", "must be > 0");
  }

  bool lag_capped() const { return lag_fraction > 0.0; }

  /// The largest kappa whose relaxation, kappa relax_time of RPT time, is within
  /// lag_fraction of the creep time scale tau [s]; +inf without the cap.
  double lag_cap(double tau) const {
    if (!lag_capped()) return std::numeric_limits<double>::infinity();
    return lag_fraction * tau / relax_time;
  }

  /// The kappa a stage starts at: the lag cap is 0 at the start, so kappa_min; else clamped.
  double start(double kappa) const { return lag_capped() ? kappa_min : clamp(kappa); }

  /// The utilisation rule limited by the lag cap at time scale tau, never below kappa_min.
  double next(double kappa, double mean_utilisation, double tau) const {
    const double k = next(kappa, mean_utilisation);
    const double cap = lag_cap(tau);
    return k > cap ? clamp(cap) : k;
  }

  double measure(const Sim& s) const {
    return utilisation ? utilisation(s) : s.unbalanced_ratio() / 1e-3;
  }

  /// The utilisation rule alone: the next kappa from the current one and the window's mean.
  double next(double kappa, double mean_utilisation) const {
    if (mean_utilisation > 1.0) return clamp(kappa / factor);
    if (mean_utilisation < low) return clamp(kappa * factor);
    return clamp(kappa);
  }

  /// Clamps a starting kappa into the bounds.
  double clamp(double kappa) const {
    return kappa < kappa_min ? kappa_min : (kappa > kappa_max ? kappa_max : kappa);
  }

  /// The memory of a stage starting at kappa (the simulation's kappa in force).
  kappa_memory begin(double kappa) const {
    kappa_memory m;
    m.kappa = start(kappa);
    return m;
  }

  /// One decision at the end of a window: t is the RPT time since the stage start [s], e the
  /// strain (NaN without a strain measure). Updates m (kappa, counters, anchors, collapse)
  /// and returns the new kappa.
  double decide(kappa_memory& m, double t, double e) const {
    const double u = m.n > 0 ? m.sum / static_cast<double>(m.n) : 0.0;
    m.sum = 0.0;
    m.n = 0;
    if (!m.settled && u <= 1.0) {
      m.settled = true;
      m.t_settled = m.t_a = m.t_b = t;
      m.e_settled = m.e_a = m.e_b = e;
    }
    const double tau = time_scale(m, t, e);
    watch_collapse(m, u, tau);
    m.time_scale = tau;
    const double k = next(m.kappa, u, tau);
    if (k != m.kappa) ++m.changes;
    m.kappa = k;
    m.last_t = t;
    m.last_e = e;
    return k;
  }

 private:
  /// The creep time scale tau at t (RPT time since the stage start [s]) and strain e, and the
  /// anchors moved on (theory §7.2.0). Before the stage settles, tau = t.
  double time_scale(kappa_memory& m, double t, double e) const {
    if (!m.settled) return t;
    const double t_c = t - m.t_settled;
    if (std::isnan(e)) return t_c;
    const double span = std::max(lag_fraction * (std::isnan(m.time_scale) ? t_c : m.time_scale),
                                 m.kappa * relax_time);
    if (t - m.t_b >= span) shift_anchors(m, t, e);
    if (!(t > m.t_a)) return t_c;
    const double creep = e - m.e_settled, rate = (e - m.e_a) / (t - m.t_a);
    // Only a rate in the direction of the creep so far shortens the time scale.
    if (!(creep * rate > 0.0)) return t_c;
    return std::min({t_c, creep / rate, m.rise_time});
  }

  /// The anchors move on: b becomes a, (t, e) becomes b. The rates over the two spans that
  /// end at the new b give the rise time of a rising rate, r2 dt_mid / (r2 - r1), which
  /// tends to the remaining time before a rupture; +inf while the rate does not rise.
  static void shift_anchors(kappa_memory& m, double t, double e) {
    m.rise_time = std::numeric_limits<double>::infinity();
    if (m.t_b > m.t_a && t > m.t_b) {
      const double r1 = (m.e_b - m.e_a) / (m.t_b - m.t_a), r2 = (e - m.e_b) / (t - m.t_b);
      const double creep = e - m.e_settled;
      if (creep * r1 > 0.0 && creep * r2 > 0.0 && std::fabs(r2) > std::fabs(r1))
        m.rise_time = r2 * 0.5 * (t - m.t_a) / (r2 - r1);
    }
    m.t_a = m.t_b;
    m.e_a = m.e_b;
    m.t_b = t;
    m.e_b = e;
  }

  // Over the limit with kappa at the floor that the rule (not the lag cap) set, after the
  // stage settled: collapse_windows of those in a row are a collapse, from the first. A
  // burst the stage recovers from ends the run, and with it the collapse: a collapse is
  // the state a stage fails in, not an event it may have passed through.
  void watch_collapse(kappa_memory& m, double u, double tau) const {
    const bool at_floor = m.kappa <= kappa_min && lag_cap(tau) >= kappa_min * factor;
    if (!(m.settled && at_floor && u > 1.0)) {
      m.over = 0;
      m.over_t = m.over_e = m.collapse_t = m.collapse_e = kappa_memory::nan;
      return;
    }
    if (m.over++ == 0) {
      m.over_t = m.last_t;
      m.over_e = m.last_e;
    }
    if (m.over >= collapse_windows) {
      m.collapse_t = m.over_t;
      m.collapse_e = m.over_e;
    }
  }
};

}  // namespace rptdem::engine
