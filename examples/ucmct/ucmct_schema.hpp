// ucmct_schema.hpp: the config keys of rptdem_ucmct, the uniaxial compression multistage
// creep test on slate (theory §6(a), 5.6). Every key has a unit and a check;
// the defaults are the `default` preset (2D, 50 mm x 100 mm, about 10,000 grains), and
// ucmct.toml repeats them with the `quick` preset. Stage stresses are fractions of the
// sigma_peak this run measures in its own short-term test, never absolute numbers.
#pragma once

#include "drivers/driver_config.hpp"
#include "io/config.hpp"

#include <string>

namespace ucmct {

/// The RPT time scale kappa = dt_RPT / dt_DEM of each phase (theory §1.6.5), one key each in
/// the [kappa] table; the keys they replace are errors naming them.
inline void declare_kappa_keys(rptdem::io::schema& s) {
  using namespace rptdem::io::checks;
  s.real("kappa.genesis", 1.0, "-", "kappa of the genesis (sample preparation, not lab time: runs differing in the creep kappa start from the same sample)", positive());
  s.real("kappa.short_term", 1.0, "-", "kappa of the short-term test (at 1 it lasts under a second of lab time)", positive());
  s.real("kappa.ramp", 100.0, "-", "kappa of the load steps (a 0.1 sigma_peak load step lasts creep.ramp_steps x kappa.ramp x dt x host.lab_map of lab time)", positive());
  s.real("kappa.hold_max", 1e8, "-", "upper bound of the adaptive kappa of the creep holds (the quasi-static limits creep.adapt_ru and creep.adapt_servo_tol set it below)", positive());
  s.real("kappa.hold_min", 1.0, "-", "floor of the adaptive kappa of the creep holds (at most kappa.hold_max; equal: no adaptation); at 1 the RPT clock runs at DEM speed, so the floor shapes no result and a hold that still cannot keep up collapses dynamically", positive());
  s.rule(rptdem::io::rules::at_most("kappa.hold_min", "kappa.hold_max"));
  s.retire("host.kappa", "kappa.hold_max");
  s.retire("sample.kappa", "kappa.genesis");
  s.retire("short.kappa", "kappa.short_term");
  s.retire("creep.ramp_kappa", "kappa.ramp");
  s.retire("creep.kappa_min", "kappa.hold_min");
}

/// The holds' adaptive kappa (engine/kappa_adapt.hpp) within [kappa.hold_min, kappa.hold_max].
inline void declare_hold_keys(rptdem::io::schema& s) {
  using namespace rptdem::io::checks;
  s.real("creep.adapt_ru", 1e-3, "-", "quasi-static limit on R_u during holds (5.6 item 5): above it kappa is halved", positive());
  s.real("creep.adapt_servo_tol", 0.005, "-", "quasi-static limit on the platen stress error during holds (5.4: 0.5 %)", positive());
  s.real("creep.lag_fraction", 0.1, "-", "> 0: cap the hold's kappa so the assembly's relaxation (creep.relax_transits wave transits) lasts at most this share of the creep time scale min(t, eps/eps_dot, rise time of the rate), t from the hold's settled start (theory §7.2.0); 0 = no cap", in_range(0.0, 10.0));
  s.real("creep.relax_transits", 3.0, "-", "P-wave transits of the specimen height the assembly needs to follow a change (measured: docs/ucmct.md)", positive());
  s.integer("creep.adapt_every", 200, "-", "steps per adaptive-kappa decision", positive());
  s.integer("creep.collapse_windows", 10, "-", "decisions in a row over the quasi-static limits with kappa at its floor that make a dynamic collapse: the failure event, its strain reported apart from creep", in_range(1, 1000000));
}

/// Creep failure (theory §5.6 item 4, 5.4).
inline void declare_failure_keys(rptdem::io::schema& s) {
  using namespace rptdem::io::checks;
  s.real("creep.fail_rate_factor", 100.0, "-", "failure when the smoothed rate > factor x the stage minimum and rising (5.6 4(i)); 0 = off", non_negative());
  s.real("creep.fail_rate_min_strain", 1e-5, "-", "... and the strain increase over the rate window exceeds this (near-steady creep: the minimum rate is noise, 100 x noise is not a tertiary)", non_negative());
  s.real("creep.fail_strain_factor", 2.0, "-", "failure when strain > factor x peak strain (5.6 4(iii))", positive());
  s.real("creep.fail_stress_ratio", 0.9, "-", "servo failure: stress below this share of target ...", in_range(0.0, 1.0));
  s.real("creep.fail_stress_share", 0.002, "-", "... for more than this share of the stage's lab time (5.4)", in_range(0.0, 1.0));
}

/// Where a stage's hold starts (the per-stage numbers of summary.json).
inline void declare_hold_start_keys(rptdem::io::schema& s) {
  using namespace rptdem::io::checks;
  s.real("creep.load_on_tol", 0.005, "-", "a stage's load is on from the first row with the platen stress within this share of the stage stress: instantaneous strain before, creep strain after (a measurement; fixed when the kappa limits are scaled)", in_range(0.0, 0.5));
  s.real("creep.static_ratio", 1e-5, "-", "... and the hold (creep strain) starts at the first row from there with R_u at or below this: the specimen has settled under the load, so the load step's rate-independent cascade of bond breaks and its overshoot count as instantaneous strain (PFC models are commonly solved to 1e-5 on the same mean ratio; 0: the hold starts at the load on; a measurement)", in_range(0.0, 1.0));
}

inline rptdem::io::schema make_schema() {
  using namespace rptdem::io::checks;
  rptdem::io::schema s;
  // Specimen and genesis (theory §6(a), 5.6 step 1).
  s.real("sample.width", 0.05, "m", "specimen width (x)", positive());
  s.real("sample.height", 0.10, "m", "specimen height (y, the loading axis)", positive());
  rptdem::engine::declare_bound_keys(
      s, {.grow_steps = 3000,
          .settle_max = 40000,
          .lm_emod = 52e9,
          .fj_emod = 52e9,
          .sigma_c = 50.7e6,
          .sigma_c_sd = 10.14e6,
          .coh = 121.7e6,
          .coh_sd = 24.34e6,
          .lab_map = 144.0,
          .lab_map_doc = "calibrated t_lab / t_RPT (24 h <-> 600 s, docs/ucmct.md)"});
  declare_kappa_keys(s);
  s.real("sample.servo_v_max", 1.0, "m/s", "wall servo speed limit of the genesis equilibration", positive());
  // Short-term test: platen fast while elastic, slow from a share of broken bonds on (item 2).
  s.boolean("short.run", true, "run the short-term test (else creep.peak_override gives sigma_peak)");
  s.real("short.platen_velocity", 0.25, "m/s", "top platen velocity of the short-term test while it is elastic (until short.slow_after_broken)", positive());
  s.real("short.slow_after_broken", 0.01, "-", "share of the installed bonds broken before the platen slows to short.v_slow (0: at the first)", in_range(0.0, 1.0));
  s.real("short.v_slow", 0.05, "m/s", "top platen velocity once short.slow_after_broken of the bonds are broken (quasi-static near the peak; docs/ucmct.md)", positive());
  s.real("short.confinement", 1e5, "Pa", "lateral servo stress (near-free faces)", in_range(0.0, 1e12));
  s.real("short.post_peak_drop", 0.15, "-", "end the test when stress falls this share below the peak", in_range(0.01, 0.99));
  s.real("short.max_strain", 0.02, "-", "end the test at this axial strain", positive());
  s.real("short.fit_lo", 0.1, "-", "lower bound of the modulus fit, share of sigma_peak", in_range(0.0, 1.0));
  s.real("short.fit_hi", 0.5, "-", "upper bound of the modulus fit, share of sigma_peak", in_range(0.0, 1.0));
  s.rule(rptdem::io::rules::less("short.fit_lo", "short.fit_hi"));
  s.integer("short.record_every", 100, "-", "history row interval of the short-term test [steps]", positive());
  // Creep stages (theory §5.6).
  s.real_array("creep.ratios", {0.5, 0.6, 0.7, 0.8, 0.9}, "-", "stage stress / sigma_peak (at least one stage; each in (0, 2])", all_of({non_empty(), positive_at_most(2.0)}));
  s.real("creep.stage_lab_h", 24.0, "h", "lab duration of each stage", positive());
  s.integer("creep.last_stage_extend", 1, "-", "lab duration factor of the last stage (1 = same as others)", in_range(1, 1000));
  s.integer("creep.ramp_steps", 4000, "-", "steps of a load step per 0.1 sigma_peak of load increment (constant loading rate; at least this many)", in_range(1, 1e9));
  s.real("creep.servo_v_max", 2.0, "m/s", "platen servo speed limit", positive());
  s.real("creep.confinement", 1e5, "Pa", "lateral servo stress during creep", in_range(0.0, 1e12));
  s.real("creep.peak_override", 0.0, "Pa", "> 0: sigma_peak used when short.run is false", non_negative());
  s.real("creep.peak_strain_override", 0.003, "-", "peak strain used when short.run is false", positive());
  s.rule({{"short.run", "creep.peak_override"}, [](const rptdem::io::config& c) {
            return c.get<bool>("short.run") || c.get<double>("creep.peak_override") > 0.0
                       ? std::string()
                       : std::string("creep.peak_override must be > 0 when short.run = false");
          }});
  declare_hold_keys(s);
  declare_failure_keys(s);
  declare_hold_start_keys(s);
  // Checkpoint and restart of the creep phase (docs/ucmct.md); these keys do not change the
  // results, so a restart does not compare them with the checkpoint's configuration.
  s.integer("checkpoint.every", 20000, "steps", "checkpoint interval during the creep stages (also at every stage end); 0 = at stage ends only", non_negative());
  s.integer("checkpoint.stop_after", 0, "-", "testing aid: exit with code 3 right after writing this many checkpoints in this process (0 = never)", non_negative());
  // Output.
  s.integer("output.record_every", 20, "-", "history row interval of the creep stages [steps]", positive());
  s.integer("output.threads_hint", 2, "-", "threads when --threads is not given (results do not depend on it; 1 is faster on a machine busy with other work)", in_range(1, 4096));
  return s;
}

}  // namespace ucmct
