// creep_protocol.hpp: the creep stages of the UCMCT (theory §5.6 steps 3-4) at fractions of
// the measured sigma_peak, each a load step and a hold. A load step is a servo ramp at the
// small kappa.ramp and a constant loading rate, creep.ramp_steps per 0.1 sigma_peak: the lab
// applies a load step in minutes, and the ramp must stay quasi-static. A hold lasts
// creep.stage_lab_h and adapts kappa within [kappa.hold_min, kappa.hold_max]: down while the
// assembly is not quasi-static (theory §5.6 item 5: R_u above creep.adapt_ru, or the platen
// stress off its target by more than creep.adapt_servo_tol, §5.4), up again while it is well
// inside both limits. A hold ends early at creep failure.
#pragma once

#include "creep_state.hpp"
#include "specimen.hpp"
#include "ucmct_config.hpp"

#include "engine/kappa_adapt.hpp"
#include "engine/output.hpp"
#include "engine/protocol.hpp"
#include "engine/rate_watch.hpp"
#include "engine/servo_watch.hpp"

#include "io/errors.hpp"
#include "io/files.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

namespace ucmct {

/// The adaptive kappa of the holds; the utilisation reads the stage stress in force from c.
inline rptdem::engine::kappa_adapt<sim_t> hold_adapt(const settings& cfg, const creep_state& c) {
  rptdem::engine::kappa_adapt<sim_t> adapt;
  adapt.kappa_max = cfg.kappa.hold_max;
  adapt.kappa_min = cfg.kappa.hold_min;
  adapt.every = cfg.creep.adapt_every;
  adapt.lag_fraction = cfg.creep.lag_fraction;
  adapt.relax_time = cfg.creep.relax_time;
  adapt.collapse_windows = static_cast<std::uint32_t>(cfg.creep.collapse_windows);
  adapt.strain = [&c](const sim_t& x) { return c.box.strain(x, 1); };
  adapt.utilisation = [&c, ru_max = cfg.creep.adapt_ru, tol = cfg.creep.adapt_servo_tol](const sim_t& x) {
    const double err = std::fabs(c.box.stress(x, face_top) - c.target_now) / c.target_now;
    return std::max(x.unbalanced_ratio() / ru_max, err / tol);
  };
  return adapt;
}

/// The failure criteria of a hold at stress tgt (theory §5.6 item 4): strain beyond
/// creep.fail_strain_factor x the peak strain, a strain rate running away, or a servo that
/// cannot hold the stress. Records the reason and the time in c; true when failed.
inline bool hold_failed(creep_state& c, const creep_settings& k, sim_t& x, double tgt) {
  namespace io = rptdem::io;
  const double fail_strain = k.fail_strain_factor * c.short_term.eps_peak;
  const double e = c.box.strain(x, 1), q = c.box.stress(x, face_top);
  const bool lost_load = c.servo.add(x.t_lab(), q, tgt);
  const bool runaway = c.watch->add(x.t_lab() / 3600.0, e);
  if (e > fail_strain) c.fail_reason = "strain > " + io::format_double(fail_strain);
  else if (runaway)
    c.fail_reason = "strain rate " + io::format_double(c.watch->rate()) + " /h > " +
                    io::format_double(k.fail_rate_factor) + " x the stage minimum and rising";
  else if (lost_load)
    c.fail_reason = "servo cannot hold the stage stress";
  if (c.fail_reason.empty()) return false;
  c.failed = true;
  c.fail_t_lab_h = x.t_lab() / 3600.0;
  return true;
}

/// Appends the load step and the hold of every stage to pr; the stages act on c, which
/// must outlive pr.
inline void add_creep_stages(rptdem::engine::protocol<sim_t>& pr, const settings& cfg,
                             creep_state& c) {
  namespace engine = rptdem::engine;
  const creep_settings& k = cfg.creep;
  const double peak = c.short_term.sigma_peak;
  const double kappa_ramp = cfg.kappa.ramp, kappa_hold = cfg.kappa.hold_start();
  const auto adapt = hold_adapt(cfg, c);
  double prev_target = k.confinement;
  for (std::size_t i = 0; i < k.ratios.size(); ++i) {
    const double ext = k.extend(i);
    const double tgt = k.ratios[i] * peak;
    const std::string of = std::to_string(i + 1) + "/" + std::to_string(k.ratios.size());
    engine::stage<sim_t> l;
    l.name = "load " + of;
    const double tenths = std::fabs(tgt - prev_target) / (0.1 * peak);
    prev_target = tgt;
    const double steps = std::ceil(static_cast<double>(k.ramp_steps) * std::max(1.0, tenths));
    if (!(steps <= 1e12))  // a count, not a run of weeks; the cast of a larger one is undefined
      throw rptdem::io::config_error(
          "creep.ramp_steps", "config",
          "rptdem_ucmct: load step " + of + " would take " + rptdem::io::format_double(steps) +
              " steps (creep.ramp_steps per 0.1 sigma_peak, sigma_peak " +
              rptdem::io::format_double(peak) + " Pa): lower creep.ramp_steps or the step");
    l.steps = static_cast<std::uint64_t>(steps);
    engine::axis_setting top{c.box.group[face_top], 1};
    top.target = tgt;
    top.ramp_fraction = 0.8;  // then hold the target for the last fifth of the load step
    top.v_max = k.servo_v_max;
    l.axes.push_back(top);
    l.axes.push_back({c.box.group[face_bottom], 1, engine::drive::fixed});
    lateral_servo(l, c.box, k.confinement);
    l.on_start = [&c, tgt, i, kappa_ramp](sim_t& x) {
      c.target_now = tgt;
      c.stage_now = static_cast<int>(i);
      x.set_kappa(kappa_ramp);
    };
    l.on_step = [&c](sim_t& x, double) { c.box.update_areas(x); };
    pr.stages.push_back(l);

    engine::stage<sim_t> h = l;
    h.name = "creep " + of;
    h.steps = 0;
    h.duration_lab = k.stage_s * ext;
    h.axes[0].ramp_fraction = 0.0;
    h.adapt = adapt;
    h.on_start = [&c, &k, ext, kappa_hold](sim_t& x) {
      // The hold continues at the ramp's kappa and the controller raises it as far as the
      // assembly stays quasi-static: the fastest creep of a stage is at its start.
      x.set_kappa(kappa_hold);
      c.servo = engine::servo_watch(k.fail_stress_ratio, k.fail_stress_share * k.stage_s * ext);
      c.watch = std::make_unique<engine::rate_watch>(0.02 * k.stage_s * ext / 3600.0,
                                                     k.fail_rate_factor, k.fail_rate_min_strain);
    };
    h.check_every = 50;
    h.until = [&c, &k, tgt](sim_t& x) { return hold_failed(c, k, x, tgt); };
    pr.stages.push_back(h);
  }
}

/// The history's collapse flag from pr's controller (the hold in force is collapsing now)
/// and, when the hold has just failed in a collapse, its onset into c's stage record, in lab
/// hours and axial strain: that strain is the failure event's, not creep.
inline void note_collapse(creep_state& c, const rptdem::engine::protocol<sim_t>& pr,
                          const sim_t& x) {
  const auto& m = pr.control;
  c.collapsed = m.collapsed();
  if (!c.collapsed || !c.failed || c.stages.empty()) return;
  c.stages.back().t_collapse = (pr.stage_t0 + m.collapse_t) * x.settings.lab_map / 3600.0;
  c.stages.back().strain_collapse = m.collapse_e;
}

/// The creep history's columns: the state's stage, stage stress and failure flag, the
/// specimen's columns, and the kappa in force.
inline void add_creep_columns(rptdem::engine::recorder<sim_t>& rec, const creep_state& c) {
  rec.add("stage", [&c](const sim_t&) { return static_cast<double>(c.stage_now); });
  add_columns(rec, c.box);
  rec.add("stress_target_Pa", [&c](const sim_t&) { return c.target_now; });
  rec.add("failed", [&c](const sim_t&) { return c.failed ? 1.0 : 0.0; });
  rec.add("collapsed", [&c](const sim_t&) { return c.collapsed ? 1.0 : 0.0; });
  rec.add("kappa", [](const sim_t& x) { return x.kappa(); });
}

}  // namespace ucmct
