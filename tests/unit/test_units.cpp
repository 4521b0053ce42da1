// Boost.Units constructors give exactly the SI doubles of the plain API.
#include <doctest/doctest.h>

#ifdef RPTDEM_HAVE_UNITS
#include "rptdem/kinetics/presets.hpp"
#include "rptdem/units/units.hpp"

using namespace rptdem;

TEST_CASE("units: Eyring parameters with units equal the slate preset") {
  namespace si = boost::units::si;
  const auto e = units::eyring(100e3 * units::joule_per_mole, 293.0 * si::kelvin,
                               3e-10 * si::meter, 1e9 * units::per_newton);
  const auto s = presets::slate();
  const auto r = units::rpt(e);
  CHECK(r.alpha == s.alpha);
  CHECK(r.beta == s.beta);
  const auto p = units::linear<linear_model<2>>(4e10 * units::newton_per_metre,
                                                2e10 * units::newton_per_metre,
                                                0.6 * si::si_dimensionless);
  CHECK(p.kn == 4e10);
  CHECK(p.ks == 2e10);
  CHECK(p.mu == 0.6);
  CHECK_THROWS_AS(units::eyring(100e3 * units::joule_per_mole, -1.0 * si::kelvin,
                                3e-10 * si::meter, 1e9 * units::per_newton),
                  parameter_error);
}
#endif
