// Flat-joint parameters and installation values: every bad input throws parameter_error
// naming the parameter, its value and its unit.
#include <doctest/doctest.h>

#include "rptdem/contact/flat_joint.hpp"
#include "test_flat_joint_support.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <string>

using namespace rptdem;

namespace {

using law2 = flat_joint_model<2, 2>;
using law3 = flat_joint_model<3, 1, 3>;

const double nan_v = std::numeric_limits<double>::quiet_NaN();
const double inf_v = std::numeric_limits<double>::infinity();

template <class F>
void expect_error(F&& f, const std::string& name, const std::string& unit) {
  try {
    f();
    FAIL("no parameter_error for ", name);
  } catch (const parameter_error& e) {
    const std::string what = e.what();
    CHECK_MESSAGE(e.name() == name, what);
    CHECK_MESSAGE(what.find("'" + name + "'") != std::string::npos, what);
    CHECK_MESSAGE(what.find("[" + unit + "]") != std::string::npos, what);
  }
}

template <class Law>
void expect_bad(const std::function<void(typename Law::params&)>& edit, const std::string& name,
                const std::string& unit) {
  auto p = fjt::params<Law>();
  p.validate();  // the baseline is valid
  edit(p);
  expect_error([&] { p.validate(); }, name, unit);
}

}  // namespace

TEST_CASE_TEMPLATE("flat_joint params: each invalid field is named", Law, law2, law3) {
  using P = typename Law::params;
  expect_bad<Law>([](P& p) { p.kn = 0.0; }, "kn", "Pa/m");
  expect_bad<Law>([](P& p) { p.kn = -1e13; }, "kn", "Pa/m");
  expect_bad<Law>([](P& p) { p.ks = -5e12; }, "ks", "Pa/m");
  expect_bad<Law>([](P& p) { p.ks = nan_v; }, "ks", "Pa/m");
  expect_bad<Law>([](P& p) { p.kn = inf_v; }, "kn", "Pa/m");
  expect_bad<Law>([](P& p) { p.emod = -35e9; }, "emod", "Pa");
  expect_bad<Law>([](P& p) { p.emod = nan_v; }, "emod", "Pa");
  expect_bad<Law>([](P& p) { p.emod = 35e9; p.kratio = 0.0; }, "kratio", "-");
  expect_bad<Law>([](P& p) { p.rmul = 0.0; }, "rmul", "-");
  expect_bad<Law>([](P& p) { p.rmul = nan_v; }, "rmul", "-");
  expect_bad<Law>([](P& p) { p.radius = -1e-3; }, "radius", "m");
  expect_bad<Law>([](P& p) { p.radius = inf_v; }, "radius", "m");
  expect_bad<Law>([](P& p) { p.sigma_c = -1.0; }, "sigma_c", "Pa");
  expect_bad<Law>([](P& p) { p.sigma_c = nan_v; }, "sigma_c", "Pa");
  expect_bad<Law>([](P& p) { p.coh = -1.0; }, "coh", "Pa");
  expect_bad<Law>([](P& p) { p.coh = inf_v; }, "coh", "Pa");
  expect_bad<Law>([](P& p) { p.phi_deg = 90.0; }, "phi_deg", "deg");
  expect_bad<Law>([](P& p) { p.phi_deg = -1.0; }, "phi_deg", "deg");
  expect_bad<Law>([](P& p) { p.phi_deg = nan_v; }, "phi_deg", "deg");
  expect_bad<Law>([](P& p) { p.mu = -0.1; }, "mu", "-");
  expect_bad<Law>([](P& p) { p.mu = nan_v; }, "mu", "-");
  expect_bad<Law>([](P& p) { p.coh_res = -1.0; }, "coh_res", "Pa");
  expect_bad<Law>([](P& p) { p.res_mode = static_cast<fj_residual>(2); }, "res_mode", "-");
  expect_bad<Law>([](P& p) { p.g_open = -1e-6; }, "g_open", "m");
  expect_bad<Law>([](P& p) { p.g_install = inf_v; }, "g_install", "m");
  expect_bad<Law>([](P& p) { p.quad_points = -1; }, "quad_points", "-");
  expect_bad<Law>([](P& p) { p.quad_points = 33; }, "quad_points", "-");
  expect_bad<Law>([](P& p) { p.scope = static_cast<rpt_scope>(7); }, "scope", "-");
  expect_bad<Law>([](P& p) { p.rpt.alpha = 0.0; }, "rpt.alpha", "m/s");
  expect_bad<Law>([](P& p) { p.rpt.beta = nan_v; }, "rpt.beta", "-");
  expect_bad<Law>([](P& p) { p.rpt.variant = static_cast<coupling>(3); }, "rpt.variant", "-");

  // Boundaries that are valid: phi = 0, mu = 0, zero strengths, a set radius with rmul 0.
  auto p = fjt::params<Law>();
  p.phi_deg = 0.0;
  p.mu = 0.0;
  p.sigma_c = 0.0;
  p.coh = 0.0;
  p.radius = 1e-3;
  p.rmul = 0.0;
  CHECK_NOTHROW(p.validate());
  p.phi_deg = 89.999;
  CHECK_NOTHROW(p.validate());
}

TEST_CASE_TEMPLATE("flat_joint install values are validated by initial()", Law, law2, law3) {
  constexpr int D = Law::dim;
  const auto p = fjt::params<Law>();
  const auto k = fjt::kin<D>();
  auto bad = [&](const std::function<void(flat_joint_install<D>&)>& edit, const std::string& name,
                 const std::string& unit) {
    auto in = default_install<D>(p);
    edit(in);
    expect_error([&] { (void)Law::initial(p, k, in); }, name, unit);
  };
  bad([](auto& in) { in.type = static_cast<fj_interface>(3); }, "install.type", "-");
  bad([](auto& in) { in.sigma_c = -1.0; }, "install.sigma_c", "Pa");
  bad([](auto& in) { in.coh = nan_v; }, "install.coh", "Pa");
  bad([](auto& in) { in.g_open = -1e-6; }, "install.g_open", "m");
  bad([](auto& in) { in.init_force[0] = inf_v; }, "install.init_force", "N");
  CHECK_NOTHROW((void)Law::initial(p, k, default_install<D>(p, fj_interface::gapped)));
  // The two-argument overload: a bonded interface with the params' mean strengths.
  const auto s = Law::initial(p, k);
  CHECK(s.bonded_count() == Law::elements);
  CHECK(s.sigma_c == p.sigma_c);
  CHECK(s.coh == p.coh);
  CHECK(s.type == fj_interface::bonded);
}

TEST_CASE("tan_phi() follows phi_deg when params of different angles alternate or change") {
  // tan_phi() keeps the last angle and its tangent per thread; a stale value would shift
  // every shear strength. Expected values are std::tan of the angle in radians.
  const double pi = 3.14159265358979323846;
  auto a = fjt::params<law2>();
  auto b = a;
  a.phi_deg = 30.0;
  b.phi_deg = 45.0;
  for (int k = 0; k < 3; ++k) {
    CHECK(a.tan_phi() == std::tan(30.0 * (pi / 180.0)));
    CHECK(b.tan_phi() == std::tan(45.0 * (pi / 180.0)));
  }
  a.phi_deg = 10.0;  // the same object with a new angle
  CHECK(a.tan_phi() == std::tan(10.0 * (pi / 180.0)));
  a.phi_deg = 0.0;
  CHECK(a.tan_phi() == 0.0);
}
