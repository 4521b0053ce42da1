// rptdem/contact/material.hpp: the material values a host sets on the contact laws' params,
// named once, so that the same material reads the same in every host, test and benchmark.
// Geometry (radius multiplier, set radius), residual mode, quadrature and RPT scope keep the
// params' defaults; RPT is set separately, since a law may run without it.
#pragma once

#include "rptdem/contact/flat_joint_params.hpp"
#include "rptdem/contact/linear.hpp"

namespace rptdem {

/// Deformability and friction of linear-model contacts (theory §2.2, §2.4).
struct lm_material {
  double emod = 0.0;    ///< effective modulus E* [Pa]; 0 keeps the params' kn, ks
  double kratio = 0.0;  ///< kappa* = k_n/k_s [-]
  double mu = 0.0;      ///< Coulomb friction coefficient [-]
};

/// Deformability, strengths and friction of flat-joint contacts (theory §3.3, §3.6, §3.7).
struct fj_material {
  double emod = 0.0;       ///< effective modulus E* [Pa]; 0 keeps the params' kn, ks
  double kratio = 0.0;     ///< kappa* = k_n/k_s [-]
  double sigma_c = 0.0;    ///< mean tensile strength [Pa]
  double coh = 0.0;        ///< mean cohesion c [Pa]
  double phi_deg = 0.0;    ///< local friction angle phi [deg]
  double mu = 0.0;         ///< Coulomb coefficient of unbonded elements [-]
  double g_install = 0.0;  ///< installation gap g_i [m]
};

inline void set_material(linear_params_base& p, const lm_material& m) {
  p.emod = m.emod;
  p.kratio = m.kratio;
  p.mu = m.mu;
}

inline void set_material(flat_joint_params_base& p, const fj_material& m) {
  p.emod = m.emod;
  p.kratio = m.kratio;
  p.sigma_c = m.sigma_c;
  p.coh = m.coh;
  p.phi_deg = m.phi_deg;
  p.mu = m.mu;
  p.g_install = m.g_install;
}

}  // namespace rptdem
