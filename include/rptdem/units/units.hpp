// rptdem/units/units.hpp: Boost.Units constructors for rptdem's parameters. Quantities stay
// at the API boundary; kernels take plain SI doubles (the PlayRho lesson: units inside a
// kernel cost run time). This is the only rptdem header that includes Boost.
#pragma once

#include "rptdem/contact/linear.hpp"
#include "rptdem/kinetics/eyring.hpp"
#include "rptdem/kinetics/rpt_params.hpp"

#include <boost/units/quantity.hpp>
#include <boost/units/systems/si.hpp>

namespace rptdem::units {

namespace bu = boost::units;
namespace si = boost::units::si;

using length = bu::quantity<si::length>;
using velocity = bu::quantity<si::velocity>;
using force = bu::quantity<si::force>;
using pressure = bu::quantity<si::pressure>;
using temperature = bu::quantity<si::temperature>;
using time = bu::quantity<si::time>;
using dimensionless = bu::quantity<si::dimensionless>;
using stiffness = bu::quantity<bu::divide_typeof_helper<si::force, si::length>::type>;
using molar_energy = bu::quantity<bu::divide_typeof_helper<si::energy, si::amount>::type>;
using per_force = bu::quantity<bu::divide_typeof_helper<si::dimensionless, si::force>::type>;

inline constexpr auto joule_per_mole = si::joule / si::mole;
inline constexpr auto newton_per_metre = si::newton / si::meter;
inline constexpr auto per_newton = si::si_dimensionless / si::newton;

/// Eyring parameters with units checked at compile time (validated).
inline eyring_params eyring(molar_energy activation_energy, temperature t, length flow_unit,
                            per_force bonds_per_newton) {
  eyring_params e{activation_energy.value(), t.value(), flow_unit.value(),
                  bonds_per_newton.value()};
  e.validate();
  return e;
}

/// RPT parameters from Eyring's parameters (the time scale kappa is the host's, set per step
/// in contact_kinematics::kappa).
inline rpt_params rpt(const eyring_params& e) { return make_rpt(e); }

namespace detail {
/// The params of the linear model Law with the base values b (rpt left at its default).
template <class Law>
typename Law::params linear_of(const linear_params_base& b) {
  typename Law::params p;
  static_cast<linear_params_base&>(p) = b;
  return p;
}
}  // namespace detail

/// Linear-model parameters from stiffnesses and a friction coefficient; set `rpt`, then
/// call validate().
template <class Law>
typename Law::params linear(stiffness kn, stiffness ks, dimensionless mu) {
  return detail::linear_of<Law>({.kn = kn.value(), .ks = ks.value(), .mu = mu.value()});
}

/// Linear-model parameters by the deformability method (E*, kappa*); set `rpt`, then
/// call validate().
template <class Law>
typename Law::params linear_deformable(pressure emod, dimensionless kratio, dimensionless mu) {
  return detail::linear_of<Law>(
      {.emod = emod.value(), .kratio = kratio.value(), .mu = mu.value()});
}

}  // namespace rptdem::units
