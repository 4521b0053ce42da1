// rptdem/kinetics/eyring.hpp: Eyring's rate process parameters of a contact (docs/theory.md
// 1.1-1.2; paper Eqs. 2-3):
//   alpha = lambda (2 k T / h) exp(-dF / (R T))     [m/s]
//   beta  = lambda / (2 k T n1)                     [-]
// Constants are those of the paper (theory §1.1), so the Table-1 numbers reproduce.
#pragma once

#include "rptdem/core/parameter_error.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace rptdem {

namespace constants {
inline constexpr double boltzmann = 1.381e-23;  ///< k [J/K]
inline constexpr double planck = 6.626e-34;     ///< h [J s]
inline constexpr double gas = 8.314;            ///< R [J/(K mol)]
}  // namespace constants

struct eyring_params {
  double activation_energy;  ///< Delta F, activation free energy [J/mol]
  double temperature;        ///< T [K]
  double flow_unit_length;   ///< lambda, jump distance of a flow unit [m]
  double bonds_per_newton;   ///< n1, bonds per unit normal contact force [1/N]

  /// alpha [m/s]: net jump frequency scale times the jump distance.
  double alpha() const {
    using namespace constants;
    return flow_unit_length * (2.0 * boltzmann * temperature / planck) *
           std::exp(-activation_energy / (gas * temperature));
  }
  /// beta [-]: work of the shear force per bond over half a jump, in units of kT, per unit m.
  double beta() const {
    return flow_unit_length / (2.0 * constants::boltzmann * temperature * bonds_per_newton);
  }

  /// Each value positive and finite, and alpha, beta within the double range; an error
  /// names the parameter that puts a derived value out of range, with the others it used.
  void validate() const {
    check::positive("activation_energy", activation_energy, "J/mol");
    check::positive("temperature", temperature, "K");
    check::positive("flow_unit_length", flow_unit_length, "m");
    check::positive("bonds_per_newton", bonds_per_newton, "1/N");
    // alpha = prefactor exp(-x): a large x (cold, or a high barrier) underflows it to zero,
    // and creep would silently vanish; the prefactor itself can leave the range too.
    const double x = activation_energy / (constants::gas * temperature);
    if (!(x < 700.0))
      throw parameter_error("activation_energy", activation_energy, "J/mol",
                            "with temperature = " + text(temperature) +
                                " K gives dF/(R T) = " + text(x) +
                                ": must be < 700 (alpha underflows to 0)");
    const double a = alpha();
    if (!(a > 0.0) || !std::isfinite(a))
      throw parameter_error("flow_unit_length", flow_unit_length, "m",
                            "with temperature = " + text(temperature) + " K and dF/(R T) = " +
                                text(x) + " gives alpha = " + text(a) +
                                " m/s, outside the double range");
    const double b = beta();
    if (!(b > 0.0) || !std::isfinite(b))
      throw parameter_error("bonds_per_newton", bonds_per_newton, "1/N",
                            "with flow_unit_length = " + text(flow_unit_length) +
                                " m and temperature = " + text(temperature) +
                                " K gives beta = " + text(b) + ", outside the double range");
  }

 private:
  static std::string text(double v) {
    std::ostringstream os;
    os << std::setprecision(6) << v;
    return os.str();
  }
};

}  // namespace rptdem
