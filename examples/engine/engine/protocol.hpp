// engine/protocol.hpp: a loading protocol as a list of stages (theory §5.6): each stage
// sets how wall-group axes are driven (fixed, velocity, stress servo), ramps servo targets
// over a fraction of the stage and holds them, and ends after a step count, an RPT-time or
// lab-time duration (1.6.8: steps = t_RPT / (kappa dt)), or when the assembly is static.
// Host actions (excavation, staged release of boundary forces) run at a stage's start or
// every step through callbacks, so the cases need no change to the engine core. A stage may
// adapt kappa to keep the assembly quasi-static (engine/kappa_adapt.hpp).
#pragma once

#include "engine/kappa_adapt.hpp"
#include "engine/simulation.hpp"

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rptdem::engine {

/// How one axis of one wall group is driven during a stage.
struct axis_setting {
  std::uint32_t group = 0;
  int axis = 0;
  drive mode = drive::servo;
  double velocity = 0.0;      ///< velocity mode [m/s]
  double target = 0.0;        ///< servo target at the end of the ramp [Pa]
  double ramp_fraction = 0.0; ///< share of the stage over which the target is ramped [-]
  double area = 0.0;          ///< > 0 replaces the axis' area [m^2]
  double sign = 0.0;          ///< != 0 replaces the axis' loading sign
  double v_max = 0.0;         ///< > 0 replaces the axis' servo speed limit [m/s]
};

template <class Sim>
struct stage {
  std::string name;
  std::uint64_t steps = 0;          ///< > 0: run this many steps
  double duration_rpt = 0.0;        ///< > 0: run this long in RPT time [s]
  double duration_lab = 0.0;        ///< > 0: run this long in lab time [s]
  bool until_static = false;        ///< end when R_u < static_ratio (checked every check_every)
  double static_ratio = 1e-3;       ///< R_u threshold (theory §5.6) [-]
  double static_ke = 0.0;           ///< > 0: also require kinetic energy below this [J]
  std::uint64_t check_every = 100;
  std::uint64_t max_steps = 0;      ///< safety limit for until_static stages (0 = none)
  std::uint64_t min_steps = 0;      ///< until_static: run at least this many
  std::vector<axis_setting> axes;
  std::function<void(Sim&)> on_start;               ///< host action at the stage start
  std::function<void(Sim&, double fraction)> on_step;  ///< host action every step
  std::function<bool(Sim&)> until;  ///< extra end condition, checked every check_every
  kappa_adapt<Sim> adapt;           ///< adaptive kappa from the stage start (off by default)
};

/// Runs stages in order; its position is part of the checkpoint.
template <class Sim>
class protocol {
 public:
  std::vector<stage<Sim>> stages;

  // Persistent position (checkpointed).
  std::uint32_t index = 0;         ///< current stage
  std::uint64_t stage_step = 0;    ///< steps done in the current stage
  double stage_t0 = 0.0;           ///< t_rpt at the stage start [s]
  std::vector<double> ramp_from;   ///< servo targets at the stage start, per axis setting
  bool started = false;            ///< current stage's start actions done
  bool static_reached = false;
  /// Adaptive stages: the controller's memory (its kappa is the last decision; the kappa in
  /// force is the simulation's).
  kappa_memory control;

  bool done() const { return index >= stages.size(); }

  /// Progress of the current stage in [0, 1] (for ramps and the progress line).
  double fraction(const Sim& s) const {
    if (done()) return 1.0;
    const auto& st = stages[index];
    double f = 0.0;
    if (st.steps > 0) f = static_cast<double>(stage_step) / static_cast<double>(st.steps);
    else if (st.duration_rpt > 0.0) f = (s.t_rpt() - stage_t0) / st.duration_rpt;
    else if (st.duration_lab > 0.0) f = (s.t_rpt() - stage_t0) * s.settings.lab_map / st.duration_lab;
    else if (st.max_steps > 0) f = static_cast<double>(stage_step) / static_cast<double>(st.max_steps);
    return f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f);
  }

  /// One step of the protocol. Returns true when a stage ended at this step.
  bool advance(Sim& s) {
    if (done()) return false;
    auto& st = stages[index];
    if (!started) begin(s, st);
    if (st.adapt.enabled()) adapt_before(s, st);
    apply_targets(s, st);
    if (st.on_step) st.on_step(s, fraction(s));
    s.step();
    ++stage_step;
    if (st.adapt.enabled()) adapt_after(s, st);
    if (finished(s, st)) {
      ++index;
      started = false;
      return true;
    }
    return false;
  }

  /// Runs the current stage to its end.
  void run_stage(Sim& s) {
    while (!done() && !advance(s)) {
    }
  }

 private:
  void begin(Sim& s, stage<Sim>& st) {
    stage_step = 0;
    stage_t0 = s.t_rpt();
    static_reached = false;
    ramp_from.assign(st.axes.size(), 0.0);
    for (std::size_t k = 0; k < st.axes.size(); ++k) {
      const auto& a = st.axes[k];
      auto& c = s.group(a.group).axis.at(static_cast<std::size_t>(a.axis));
      // A servo continuing from a servo ramps from its current target; from anything else
      // it ramps from the stress the wall measures now.
      ramp_from[k] = c.mode == drive::servo ? c.target : s.groups()[a.group].measured(a.axis);
      c.mode = a.mode;
      c.velocity = a.velocity;
      if (a.area > 0.0) c.area = a.area;
      if (a.sign != 0.0) c.sign = a.sign;
      if (a.v_max > 0.0) c.v_max = a.v_max;
      if (a.mode == drive::servo && !(a.ramp_fraction > 0.0)) c.target = a.target;
    }
    if (st.on_start) st.on_start(s);
    control = kappa_memory{};
    if (st.adapt.enabled()) {
      st.adapt.validate();
      control = st.adapt.begin(s.kappa());
    }
    started = true;
  }

  void set_kappa(Sim& s) const {
    if (s.kappa() != control.kappa) s.set_kappa(control.kappa);
  }

  // Also re-applies the controller's kappa should a host action have changed it.
  void adapt_before(Sim& s, const stage<Sim>& st) {
    set_kappa(s);
    if (stage_step % st.adapt.sample_every == 0) {
      control.sum += st.adapt.measure(s);
      ++control.n;
    }
  }

  void adapt_after(Sim& s, const stage<Sim>& st) {
    if (stage_step % st.adapt.every != 0 || control.n == 0) return;
    const double e = st.adapt.strain ? st.adapt.strain(s) : std::nan("");
    st.adapt.decide(control, s.t_rpt() - stage_t0, e);
    set_kappa(s);
  }

  void apply_targets(Sim& s, const stage<Sim>& st) const {
    const double f = fraction(s);
    for (std::size_t k = 0; k < st.axes.size(); ++k) {
      const auto& a = st.axes[k];
      if (a.mode != drive::servo) continue;
      auto& c = s.groups()[a.group].axis[static_cast<std::size_t>(a.axis)];
      const double g = a.ramp_fraction > 0.0 ? std::min(1.0, f / a.ramp_fraction) : 1.0;
      c.target = ramp_from[k] + (a.target - ramp_from[k]) * g;
    }
  }

  bool finished(Sim& s, const stage<Sim>& st) {
    if (st.steps > 0 && stage_step >= st.steps) return true;
    if (st.duration_rpt > 0.0 && s.t_rpt() - stage_t0 >= st.duration_rpt) return true;
    if (st.duration_lab > 0.0 && (s.t_rpt() - stage_t0) * s.settings.lab_map >= st.duration_lab)
      return true;
    if (st.until_static && stage_step >= st.min_steps && stage_step % st.check_every == 0) {
      bool ok = s.unbalanced_ratio() < st.static_ratio;
      if (ok && st.static_ke > 0.0) ok = s.kinetic_energy() < st.static_ke;
      if (ok) {
        static_reached = true;
        return true;
      }
    }
    if (st.until && stage_step >= st.min_steps && stage_step % st.check_every == 0 &&
        st.until(s))
      return true;
    if (st.max_steps > 0 && stage_step >= st.max_steps) return true;
    return false;
  }
};

}  // namespace rptdem::engine
