// rptdem_lammps_hybrid_coeff.h: the per-type-pair coefficients of pair style rptdem/hybrid
// (LM + flat joint, docs/theory.md §4): the LM words of rptdem/linear, then
//   fj kn ks sigma_c coh phi_deg [rmul L] [g_install G]
// kn, ks per unit area [Pa/m], sigma_c, coh [Pa], phi_deg [deg], rmul [-], g_install [m].
// The flat joint shares the LM's mu, RPT set and kappa.
#pragma once

#include "rptdem/contact/flat_joint.hpp"
#include "rptdem_lammps_coeff.h"

namespace rptdem_lammps {

using fj_creep_model = rptdem::flat_joint_model<3, 2, 4, rptdem::rpt<rptdem::sinh_law>>;
using fj_plain_model = rptdem::flat_joint_model<3, 2, 4, rptdem::no_rpt>;
using fj_traits = rptdem::host_traits<fj_creep_model>;  // raw storage and the i/j swap
static_assert(std::is_same_v<fj_creep_model::state, fj_plain_model::state>,
              "both kinetics share one history layout");

struct hybrid_coeff {
  contact_coeff lm{};
  fj_creep_model::params fj_creep{};
  fj_plain_model::params fj_plain{};
};

/// Parses the coefficient words; throws std::invalid_argument naming the bad argument.
hybrid_coeff parse_hybrid_coeff(const std::vector<std::string>& words);

}  // namespace rptdem_lammps
