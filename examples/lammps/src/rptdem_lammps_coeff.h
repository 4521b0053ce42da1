// rptdem_lammps_coeff.h: the per-type-pair coefficients of pair style rptdem/linear and
// their parsing from a pair_coeff line (everything but the two type ranges):
//   kn ks mu RPT [kappa K] [damp beta_n beta_s]
//   RPT = slate | pseudo_rock | none | eyring dF T lambda n1
// Units are SI (units si): kn, ks [N/m], mu [-], dF [J/mol], T [K], lambda [m], n1 [1/N],
// kappa = dt_RPT/dt [-] (0 turns creep off, as RPT none does).
#pragma once

#include "rptdem/contact/linear.hpp"
#include "rptdem/kinetics/rpt.hpp"

#include <string>
#include <vector>

namespace rptdem_lammps {

using creep_model = rptdem::linear_model<3, rptdem::rpt<rptdem::sinh_law>>;
using plain_model = rptdem::linear_model<3, rptdem::no_rpt>;
using state_traits = rptdem::host_traits<creep_model>;  // raw storage and the i/j swap
static_assert(std::is_same_v<creep_model::state, plain_model::state>,
              "both kinetics share one history layout");

/// One type pair's contact law: the LM's parameters with and without RPT, and the choice.
struct contact_coeff {
  creep_model::params creep{};  ///< used when creep_on
  plain_model::params plain{};  ///< the same springs and friction, no RPT
  bool creep_on = false;
  double kappa = 1.0;           ///< dt_RPT / dt [-]
  std::string rpt_name;         ///< as given: slate, pseudo_rock, none or eyring
};

/// Parses the coefficient words; throws std::invalid_argument naming the bad argument.
contact_coeff parse_coeff(const std::vector<std::string>& words);

/// The word at `i` as a finite double; `name` and `unit` describe it in the error, which
/// starts with `style`.
double coeff_number(const std::vector<std::string>& words, std::size_t i, const char* name,
                    const char* unit, const char* style = "rptdem/linear");

/// The one place that hands kappa (the RPT time scale of theory §1.6.5) to a law, for every
/// law of the styles: the RPT clock is the host's and travels with the kinematics.
template <class Kinematics>
inline void apply_kappa(Kinematics& k, double kappa) {
  k.kappa = kappa;
}

}  // namespace rptdem_lammps
