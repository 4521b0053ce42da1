// rptdem_lammps_hybrid_coeff.cpp: parsing of the pair_coeff words of rptdem/hybrid.
#include "rptdem_lammps_hybrid_coeff.h"

#include <algorithm>
#include <stdexcept>

namespace rptdem_lammps {
namespace {

constexpr const char* style = "rptdem/hybrid";

double number(const std::vector<std::string>& w, std::size_t i, const char* name,
              const char* unit) {
  return coeff_number(w, i, name, unit, style);
}

/// The flat joint's words after "fj" into the base of both kinetics' params.
rptdem::flat_joint_params_base parse_fj(const std::vector<std::string>& w) {
  rptdem::flat_joint_params_base p;
  p.kn = number(w, 0, "fj kn", "Pa/m");
  p.ks = number(w, 1, "fj ks", "Pa/m");
  p.sigma_c = number(w, 2, "fj sigma_c", "Pa");
  p.coh = number(w, 3, "fj coh", "Pa");
  p.phi_deg = number(w, 4, "fj phi_deg", "deg");
  for (std::size_t i = 5; i < w.size(); i += 2) {
    if (w[i] == "rmul") {
      p.rmul = number(w, i + 1, "fj rmul", "-");
    } else if (w[i] == "g_install") {
      p.g_install = number(w, i + 1, "fj g_install", "m");
    } else {
      throw std::invalid_argument(std::string("pair_coeff ") + style + ": unknown keyword '" +
                                  w[i] + "' after fj (rmul L, g_install G)");
    }
  }
  return p;
}

}  // namespace

hybrid_coeff parse_hybrid_coeff(const std::vector<std::string>& words) {
  const auto fj_at = std::find(words.begin(), words.end(), "fj");
  if (fj_at == words.end())
    throw std::invalid_argument(std::string("pair_coeff ") + style +
                                ": missing 'fj kn ks sigma_c coh phi_deg' after the LM words");
  hybrid_coeff c;
  c.lm = parse_coeff(std::vector<std::string>(words.begin(), fj_at));
  const rptdem::flat_joint_params_base base =
      parse_fj(std::vector<std::string>(fj_at + 1, words.end()));
  static_cast<rptdem::flat_joint_params_base&>(c.fj_plain) = base;
  c.fj_plain.mu = c.lm.plain.mu;
  static_cast<rptdem::flat_joint_params_base&>(c.fj_creep) = c.fj_plain;
  c.fj_creep.rpt = c.lm.creep.rpt;
  c.fj_plain.validate();
  if (c.lm.creep_on) c.fj_creep.validate();
  return c;
}

}  // namespace rptdem_lammps
