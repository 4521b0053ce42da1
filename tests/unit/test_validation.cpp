// Bad input: every parameter type's validate() throws parameter_error naming the parameter,
// the value and its unit; kernels never see NaN.
#include <doctest/doctest.h>

#include "rptdem/contact/linear.hpp"
#include "rptdem/kinetics/presets.hpp"

#include <cmath>
#include <limits>
#include <string>

using namespace rptdem;

namespace {
// Runs f, expects a parameter_error whose message contains every fragment.
template <class F>
void expect_error(F&& f, const std::string& name, const std::string& value,
                  const std::string& unit) {
  try {
    f();
    FAIL("no parameter_error for ", name);
  } catch (const parameter_error& e) {
    const std::string what = e.what();
    CHECK(e.name() == name);
    CHECK_MESSAGE(what.find("'" + name + "'") != std::string::npos, what);
    CHECK_MESSAGE(what.find(value) != std::string::npos, what);
    CHECK_MESSAGE(what.find("[" + unit + "]") != std::string::npos, what);
  }
}
const double not_a_number = std::numeric_limits<double>::quiet_NaN();
const double infinity = std::numeric_limits<double>::infinity();

linear_model<2>::params good_lm() {
  linear_model<2>::params p;
  p.kn = 4e10;
  p.ks = 2e10;
  p.mu = 0.6;
  p.rpt = presets::slate();
  return p;
}
}  // namespace

TEST_CASE("Eyring parameters") {
  auto e = presets::slate_eyring();
  CHECK_NOTHROW(e.validate());
  expect_error([&] { auto x = e; x.temperature = 0; x.validate(); }, "temperature", "0", "K");
  expect_error([&] { auto x = e; x.temperature = -5; x.validate(); }, "temperature", "-5", "K");
  expect_error([&] { auto x = e; x.flow_unit_length = 0; x.validate(); }, "flow_unit_length", "0", "m");
  expect_error([&] { auto x = e; x.flow_unit_length = -3e-10; x.validate(); }, "flow_unit_length", "-3e-10", "m");
  expect_error([&] { auto x = e; x.activation_energy = not_a_number; x.validate(); }, "activation_energy", "nan", "J/mol");
  expect_error([&] { auto x = e; x.bonds_per_newton = infinity; x.validate(); }, "bonds_per_newton", "inf", "1/N");
  expect_error([&] { auto x = e; x.activation_energy = 5e6; x.validate(); }, "activation_energy", "5000000", "J/mol");
  CHECK_THROWS_AS(make_rpt(eyring_params{1e5, -1, 3e-10, 1e9}), parameter_error);
}

TEST_CASE("RPT parameters") {
  const auto r = presets::slate();
  CHECK_NOTHROW(r.validate());
  expect_error([&] { auto x = r; x.alpha = 0; x.validate(); }, "rpt.alpha", "0", "m/s");
  expect_error([&] { auto x = r; x.beta = -1; x.validate(); }, "rpt.beta", "-1", "-");
  expect_error([&] { auto x = r; x.fn_min = -1; x.validate(); }, "rpt.fn_min", "-1", "N");
  expect_error([&] { auto x = r; x.m_cut = infinity; x.validate(); }, "rpt.m_cut", "inf", "-");
  expect_error([&] { auto x = r; x.mu_floor = -0.1; x.validate(); }, "rpt.mu_floor", "-0.1", "-");
  expect_error([&] { auto x = r; x.variant = static_cast<coupling>(7); x.validate(); }, "rpt.variant", "7", "-");
}

TEST_CASE("Linear Model parameters") {
  CHECK_NOTHROW(good_lm().validate());
  expect_error([&] { auto x = good_lm(); x.kn = 0; x.validate(); }, "kn", "0", "N/m");
  expect_error([&] { auto x = good_lm(); x.kn = -1; x.validate(); }, "kn", "-1", "N/m");
  expect_error([&] { auto x = good_lm(); x.ks = -2e10; x.validate(); }, "ks", "-2e+10", "N/m");
  expect_error([&] { auto x = good_lm(); x.ks = not_a_number; x.validate(); }, "ks", "nan", "N/m");
  expect_error([&] { auto x = good_lm(); x.mu = -0.1; x.validate(); }, "mu", "-0.1", "-");
  expect_error([&] { auto x = good_lm(); x.mu = infinity; x.validate(); }, "mu", "inf", "-");
  expect_error([&] { auto x = good_lm(); x.emod = -1e9; x.validate(); }, "emod", "-1000000000", "Pa");
  expect_error([&] { auto x = good_lm(); x.emod = 1e9; x.kratio = 0; x.validate(); }, "kratio", "0", "-");
  expect_error([&] { auto x = good_lm(); x.gr = not_a_number; x.validate(); }, "gr", "nan", "m");
  expect_error([&] { auto x = good_lm(); x.beta_n = -0.5; x.validate(); }, "beta_n", "-0.5", "-");
  expect_error([&] { auto x = good_lm(); x.beta_s = infinity; x.validate(); }, "beta_s", "inf", "-");
  expect_error([&] { auto x = good_lm(); x.mode = static_cast<lin_mode>(2); x.validate(); }, "mode", "2", "-");
  expect_error([&] { auto x = good_lm(); x.dp_mode = static_cast<dashpot_mode>(9); x.validate(); }, "dp_mode", "9", "-");
  // The nested RPT parameters are validated too.
  expect_error([&] { auto x = good_lm(); x.rpt.alpha = -1; x.validate(); }, "rpt.alpha", "-1", "m/s");
}

TEST_CASE("bounds: values validate() used to accept that gave inf or NaN are refused") {
  // A stiffness ratio of 1e-310 made ks = kn/kratio infinite; a huge stiffness, friction or
  // damping overflowed the force or the energy.
  expect_error([&] { auto x = good_lm(); x.emod = 1e9; x.kratio = 1e-310; x.validate(); }, "kratio", "1e-310", "-");
  expect_error([&] { auto x = good_lm(); x.emod = 1e9; x.kratio = 1e300; x.validate(); }, "kratio", "1e+300", "-");
  expect_error([&] { auto x = good_lm(); x.emod = 1e300; x.kratio = 2; x.validate(); }, "emod", "1e+300", "Pa");
  expect_error([&] { auto x = good_lm(); x.kn = 1e-320; x.validate(); }, "kn", "9.999888672e-321", "N/m");
  expect_error([&] { auto x = good_lm(); x.ks = 1e300; x.validate(); }, "ks", "1e+300", "N/m");
  expect_error([&] { auto x = good_lm(); x.mu = 1e300; x.validate(); }, "mu", "1e+300", "-");
  expect_error([&] { auto x = good_lm(); x.gr = 1e300; x.validate(); }, "gr", "1e+300", "m");
  expect_error([&] { auto x = good_lm(); x.beta_n = 1e200; x.validate(); }, "beta_n", "1e+200", "-");
  expect_error([&] { auto x = good_lm(); x.rpt.alpha = 1e300; x.validate(); }, "rpt.alpha", "1e+300", "m/s");
  expect_error([&] { auto x = good_lm(); x.rpt.fn_min = 1e300; x.validate(); }, "rpt.fn_min", "1e+300", "N");
  // The ends of the ranges are valid.
  auto lo = good_lm();
  lo.emod = bounds::modulus_max;
  lo.kratio = bounds::ratio_min;
  CHECK_NOTHROW(lo.validate());
}

TEST_CASE("Eyring parameters: a derived value out of range names its real cause") {
  const auto e = presets::slate_eyring();
  // A very high temperature overflows alpha's prefactor: the flow unit (and T) are named,
  // not the activation energy.
  try {
    auto x = e;
    x.temperature = 1e306;
    x.validate();
    FAIL("no throw");
  } catch (const parameter_error& err) {
    CHECK(err.name() == "flow_unit_length");
    CHECK(std::string(err.what()).find("temperature = 1e+306 K") != std::string::npos);
  }
  // A cold contact underflows alpha: dF/(R T) is named with both values.
  try {
    auto x = e;
    x.temperature = 1.0;
    x.validate();
    FAIL("no throw");
  } catch (const parameter_error& err) {
    CHECK(err.name() == "activation_energy");
    CHECK(std::string(err.what()).find("with temperature = 1 K") != std::string::npos);
    CHECK(std::string(err.what()).find("dF/(R T) = 12027") != std::string::npos);
  }
  // A tiny flow unit underflows alpha although dF/(R T) is fine.
  try {
    auto x = e;
    x.flow_unit_length = 1e-320;
    x.validate();
    FAIL("no throw");
  } catch (const parameter_error& err) {
    CHECK(err.name() == "flow_unit_length");
    CHECK(std::string(err.what()).find("alpha = 0 m/s") != std::string::npos);
  }
  // beta out of range is put on the bonds per newton.
  expect_error([&] { auto x = e; x.bonds_per_newton = 1e-320; x.validate(); }, "bonds_per_newton", "9.999888672e-321", "1/N");
}
