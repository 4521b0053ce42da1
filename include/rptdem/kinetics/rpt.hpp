// rptdem/kinetics/rpt.hpp: RPT as a kinetics policy of a frictional unit (an LM contact or
// an unbonded flat-joint element). A law calls, each step,
//   mu = K::friction(p, mu_state, |du_s|, dt, kappa)   before its Coulomb cap,
//   r  = K::relax(p, |F_s|, F_n, k_s, dt, kappa)      after it (F_s *= r.factor),
//   mu_state = K::next_mu(p, mu_state, r)              to keep the ratchet of variant C.
// kappa = dt_RPT / dt is the host's RPT clock for this step (contact_kinematics::kappa,
// theory §1.6.5); precondition kappa >= 0 (the host validates it); 0 means no RPT this step.
// no_rpt is the same interface doing nothing, for laws run without creep.
#pragma once

#include "rptdem/kinetics/rate_laws.hpp"
#include "rptdem/kinetics/rpt_params.hpp"

#include <cmath>

namespace rptdem {

/// Outcome of one RPT relaxation of a frictional unit.
struct unit_relaxation {
  double factor = 1.0;        ///< F_s multiplier m1/m0, in [0, 1]
  double m1 = 0.0;            ///< mobilised ratio after relaxation [-]
  double creep_slip = 0.0;    ///< creep slip along the old F_s direction [m]
  double creep_energy = 0.0;  ///< dissipated shear strain energy [J]
  bool crept = false;         ///< the relaxation changed F_s
};

template <class RateLaw = sinh_law>
struct rpt {
  using params = rpt_params;
  using rate_law = RateLaw;
  static constexpr bool enabled = true;

  /// Coulomb coefficient for this step. Variant B replaces mu by the inverse rate law of the
  /// measured slip rate (in RPT time), kept within [mu_floor, mu]; A and C use the stored
  /// coefficient (mu, or the ratchet of C). With kappa = 0 (no RPT this step) B keeps the
  /// stored coefficient too.
  static double friction(const params& p, double mu_state, double shear_increment, double dt,
                         double kappa) {
    if (p.variant != coupling::rate_friction || kappa == 0.0) return mu_state;
    const double dt_rpt = kappa * dt;
    const double rate = dt_rpt > 0.0 ? shear_increment / dt_rpt : 0.0;
    double mu = RateLaw::inverse(p, rate);
    if (mu < p.mu_floor) mu = p.mu_floor;
    return mu < mu_state ? mu : mu_state;
  }

  /// Exact relaxation of a unit with shear force magnitude fs [N], normal force fn [N] and
  /// shear stiffness ks [N/m] over dt_RPT = kappa dt. Variant B relaxes nothing here, nor
  /// does any variant with kappa = 0 (no RPT this step).
  static unit_relaxation relax(const params& p, double fs, double fn, double ks, double dt,
                               double kappa) {
    unit_relaxation r;
    if (!(fs > 0.0) || p.variant == coupling::rate_friction || kappa == 0.0) return r;
    if (!(fn > p.fn_min)) {  // no normal load: the C -> infinity limit, all shear is released
      r.factor = 0.0;
      r.creep_slip = fs / ks;
      r.creep_energy = 0.5 * fs * fs / ks;
      r.crept = true;
      return r;
    }
    const double m0 = fs / fn;
    const double c = p.beta * ks * (p.alpha * kappa) * dt / fn;
    const relax_step st = RateLaw::step(p, m0, c);
    const double m1 = st.m1;
    r.m1 = m1;
    if (!(m1 < m0)) return r;
    const double dm = st.drop;
    r.factor = std::isfinite(m0) ? m1 / m0 : 0.0;
    const double fs1 = fs * r.factor;
    r.creep_slip = std::isfinite(m0) ? dm * fn / ks : fs / ks;
    r.creep_energy = 0.5 * r.creep_slip * (fs + fs1);  // (fs^2 - fs1^2) / (2 ks)
    r.crept = true;
    return r;
  }

  /// Variant C: the Coulomb coefficient never recovers from a relaxation.
  static double next_mu(const params& p, double mu_state, const unit_relaxation& r) {
    if (p.variant == coupling::friction_ratchet && r.crept && r.m1 < mu_state) return r.m1;
    return mu_state;
  }
};

/// The kinetics of a law without creep.
struct no_rpt {
  struct params {
    void validate() const {}
  };
  static constexpr bool enabled = false;
  static double friction(const params&, double mu_state, double, double, double) {
    return mu_state;
  }
  static unit_relaxation relax(const params&, double, double, double, double, double) {
    return {};
  }
  static double next_mu(const params&, double mu_state, const unit_relaxation&) {
    return mu_state;
  }
};

}  // namespace rptdem
