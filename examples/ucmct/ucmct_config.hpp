// ucmct_config.hpp: the settings rptdem_ucmct reads from its configuration (ucmct_schema.hpp)
// and the ones derived from them, read once, so the phases of the run take plain numbers.
#pragma once

#include "io/config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace ucmct {

/// The RPT time scale kappa = dt_RPT / dt_DEM of each phase [-] (theory §1.6.5).
struct kappa_settings {
  double genesis = 1.0;     ///< sample preparation (kappa.genesis)
  double short_term = 1.0;  ///< the short-term test (kappa.short_term)
  double ramp = 1.0;        ///< the load steps (kappa.ramp)
  double hold_max = 1.0;    ///< the holds' upper bound (kappa.hold_max)
  double hold_min = 1.0;    ///< the holds' lower bound, at most hold_max (kappa.hold_min)
  /// The hold starts at the ramp's kappa, within the hold's bounds' lower end.
  double hold_start() const { return std::max(ramp, hold_min); }
};

/// The creep stages (theory §5.6 steps 3-4): protocol, failure criteria, the holds'
/// quasi-static limits and the per-stage measurement.
struct creep_settings {
  std::vector<double> ratios;       ///< stage stress / sigma_peak [-]
  double stage_s = 0.0;             ///< lab duration of a stage [s]
  std::int64_t last_stage_extend = 1;  ///< lab duration factor of the last stage [-]
  double confinement = 0.0;         ///< lateral servo stress [Pa]
  std::uint64_t ramp_steps = 0;     ///< load step steps per 0.1 sigma_peak [steps]
  double servo_v_max = 0.0;         ///< platen servo speed limit [m/s]
  // Failure (theory §5.6 item 4, §5.4).
  double fail_strain_factor = 0.0;  ///< failure strain / peak strain [-]
  double fail_stress_ratio = 0.0;   ///< servo failure: stress below this share of target [-]
  double fail_stress_share = 0.0;   ///< ... for more than this share of the stage [-]
  double fail_rate_factor = 0.0;    ///< rate > this x the stage minimum and rising [-]
  double fail_rate_min_strain = 0.0;  ///< ... over a strain increase above this [-]
  // The holds' adaptive kappa (engine/kappa_adapt.hpp).
  double adapt_ru = 0.0;            ///< quasi-static limit on R_u [-]
  double adapt_servo_tol = 0.0;     ///< quasi-static limit on the platen stress error [-]
  std::uint64_t adapt_every = 0;    ///< steps per decision [steps]
  double lag_fraction = 0.0;        ///< lag cap share of the creep time scale [-]
  std::int64_t collapse_windows = 0;  ///< decisions over the limits at the floor: collapse
  double relax_time = 0.0;          ///< the assembly's relaxation, wave transits [s]
  // Where a hold starts (stage_stats.hpp).
  double load_on_tol = 0.0;         ///< load on within this share of the stage stress [-]
  double static_ratio = 0.0;        ///< settled once R_u is at most this [-]
  // Rows and checkpoints.
  std::uint64_t record_every = 0;   ///< history row interval [steps]
  std::uint64_t checkpoint_every = 0;       ///< checkpoint interval, 0 = stage ends [steps]
  std::uint64_t checkpoint_stop_after = 0;  ///< testing aid: exit after this many [-]

  /// The lab duration factor of stage k [-]: creep.last_stage_extend for the last, else 1.
  double extend(std::size_t k) const {
    return k + 1 == ratios.size() ? static_cast<double>(last_stage_extend) : 1.0;
  }
};

struct settings {
  kappa_settings kappa;
  creep_settings creep;
};

inline std::uint64_t steps_key(const rptdem::io::config& c, const char* key) {
  return static_cast<std::uint64_t>(c.get<std::int64_t>(key));
}

inline kappa_settings read_kappa(const rptdem::io::config& c) {
  kappa_settings k;
  k.genesis = c.get<double>("kappa.genesis");
  k.short_term = c.get<double>("kappa.short_term");
  k.ramp = c.get<double>("kappa.ramp");
  k.hold_max = c.get<double>("kappa.hold_max");
  k.hold_min = std::min(k.hold_max, c.get<double>("kappa.hold_min"));
  return k;
}

inline creep_settings read_creep(const rptdem::io::config& c) {
  creep_settings s;
  s.ratios = c.get<std::vector<double>>("creep.ratios");
  s.stage_s = c.get<double>("creep.stage_lab_h") * 3600.0;
  s.last_stage_extend = c.get<std::int64_t>("creep.last_stage_extend");
  s.confinement = c.get<double>("creep.confinement");
  s.ramp_steps = steps_key(c, "creep.ramp_steps");
  s.servo_v_max = c.get<double>("creep.servo_v_max");
  s.fail_strain_factor = c.get<double>("creep.fail_strain_factor");
  s.fail_stress_ratio = c.get<double>("creep.fail_stress_ratio");
  s.fail_stress_share = c.get<double>("creep.fail_stress_share");
  s.fail_rate_factor = c.get<double>("creep.fail_rate_factor");
  s.fail_rate_min_strain = c.get<double>("creep.fail_rate_min_strain");
  s.adapt_ru = c.get<double>("creep.adapt_ru");
  s.adapt_servo_tol = c.get<double>("creep.adapt_servo_tol");
  s.adapt_every = steps_key(c, "creep.adapt_every");
  s.lag_fraction = c.get<double>("creep.lag_fraction");
  s.collapse_windows = c.get<std::int64_t>("creep.collapse_windows");
  // The lag cap (engine/kappa_adapt.hpp): the assembly follows a change within a few P-wave
  // transits of the specimen height, the wave speed from the contact modulus and the grain
  // density (the time step's own scaling).
  const double rho = c.get<double>("sample.density") * c.get<double>("host.density_scale");
  const double c_p = std::sqrt(c.get<double>("fj.emod") / rho);  // [m/s]
  s.relax_time = c.get<double>("creep.relax_transits") * c.get<double>("sample.height") / c_p;
  s.load_on_tol = c.get<double>("creep.load_on_tol");
  s.static_ratio = c.get<double>("creep.static_ratio");
  s.record_every = steps_key(c, "output.record_every");
  s.checkpoint_every = steps_key(c, "checkpoint.every");
  s.checkpoint_stop_after = steps_key(c, "checkpoint.stop_after");
  return s;
}

inline settings read_settings(const rptdem::io::config& c) { return {read_kappa(c), read_creep(c)}; }

}  // namespace ucmct
