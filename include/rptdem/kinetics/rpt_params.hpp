// rptdem/kinetics/rpt_params.hpp: the run-time parameters of RPT at a frictional unit.
#pragma once

#include "rptdem/core/bounds.hpp"
#include "rptdem/core/parameter_error.hpp"
#include "rptdem/kinetics/eyring.hpp"

#include <cstdint>

namespace rptdem {

/// How the RPT kinetics couples to the contact (theory §1.6.3).
enum class coupling : std::uint8_t {
  slip = 0,              ///< A (default): exact relaxation of F_s after the Coulomb cap
  rate_friction = 1,     ///< B: Coulomb coefficient from the inverse law of the slip rate
  friction_ratchet = 2,  ///< C: as A, and the Coulomb coefficient ratchets down to m1
};
inline constexpr int coupling_count = 3;

struct rpt_params {
  double alpha = 0.0;        ///< rate scale alpha [m/s]
  double beta = 0.0;         ///< force-ratio sensitivity beta [-]
  coupling variant = coupling::slip;
  double fn_min = 0.0;       ///< below this normal force a unit holds no shear [N]
  double m_cut = -1.0;       ///< exp law only: no creep below this ratio [-]; < 0 means 3/beta
  double mu_floor = 0.0;     ///< rate_friction only: lowest Coulomb coefficient [-]

  /// The guard ratio actually used by the exp law.
  double exp_cutoff() const { return m_cut < 0.0 ? 3.0 / beta : m_cut; }

  void validate() const {
    using namespace bounds;
    check::positive("rpt.alpha", alpha, "m/s");
    check::in_range("rpt.alpha", alpha, "m/s", 0.0, rate_max);
    check::positive("rpt.beta", beta, "-");
    check::in_range("rpt.beta", beta, "-", 0.0, sensitivity_max);
    check::enumerator("rpt.variant", variant, coupling_count);
    check::in_range("rpt.fn_min", fn_min, "N", 0.0, force_max);
    check::finite("rpt.m_cut", m_cut, "-");
    check::in_range("rpt.mu_floor", mu_floor, "-", 0.0, coefficient_max);
  }
};

/// RPT parameters from Eyring's parameters (validated), with the other fields defaulted.
/// The time scale kappa is not a parameter: the host sets it per step in the kinematics.
inline rpt_params make_rpt(const eyring_params& e) {
  e.validate();
  rpt_params p;
  p.alpha = e.alpha();
  p.beta = e.beta();
  p.validate();
  return p;
}

}  // namespace rptdem
