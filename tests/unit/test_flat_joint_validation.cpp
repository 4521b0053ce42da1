// Flat-joint parameters and installation values: every bad input throws parameter_error
// naming the parameter, its value and its unit.
#include <doctest/doctest.h>

#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/core/kinematics_check.hpp"
#include "test_flat_joint_support.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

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
  // A stale tangent would shift every shear strength. Expected values are std::tan of the
  // angle in radians.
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

TEST_CASE("validate() fills the derived values with their definitions") {
  const double pi = 3.14159265358979323846;
  auto p = fjt::params<law2>();
  for (const double deg : {0.0, 10.0, 30.0, 45.0, 89.999}) {
    p.phi_deg = deg;
    p.validate();
    CHECK(p.derived.phi_deg == deg);
    CHECK(p.derived.tan_phi == std::tan(deg * (pi / 180.0)));
    CHECK(p.tan_phi() == std::tan(deg * (pi / 180.0)));
  }
  // Never validated, or changed after validate(): tan_phi() still follows phi_deg.
  auto q = fjt::params<law2>();
  CHECK(q.tan_phi() == std::tan(30.0 * (pi / 180.0)));
  q.validate();
  q.phi_deg = 20.0;
  CHECK(q.tan_phi() == std::tan(20.0 * (pi / 180.0)));
  const law2::params d{};  // the defaults are consistent: phi 0, tan 0
  CHECK(d.tan_phi() == 0.0);
  CHECK(d.derived.tan_phi == 0.0);
}

namespace {

// Exact equality of everything a step hands the host.
template <class R>
bool same_result(const R& x, const R& y) {
  bool ok = x.force == y.force && x.moment1 == y.moment1 && x.moment2 == y.moment2 &&
            x.fn == y.fn && x.energy.strain == y.energy.strain &&
            x.energy.slip == y.energy.slip && x.energy.creep == y.energy.creep &&
            x.events == y.events && x.bonded == y.bonded && x.break_count == y.break_count &&
            x.next.creep_slip == y.next.creep_slip;
  for (std::size_t e = 0; e < x.next.elem.size(); ++e) {
    const auto &a = x.next.elem[e], &b = y.next.elem[e];
    ok = ok && a.fn == b.fn && a.fs == b.fs && a.mu_c == b.mu_c && a.bonded == b.bonded;
  }
  return ok;
}

}  // namespace

TEST_CASE_TEMPLATE("evaluate() keeps no state between calls: two friction angles alternate",
                   Law, law2, law3) {
  // Bonded elements sheared under pressure break when |F_s| > (c + sigma tan phi) A_e, so
  // the step of the break depends on phi. Contacts with phi = 10 and 45 deg evaluated in
  // turn must give what each gives alone.
  constexpr int D = Law::dim;
  using result = typename Law::result;
  auto a = fjt::params<Law>();
  a.phi_deg = 10.0;
  a.validate();
  auto b = a;
  b.phi_deg = 45.0;
  b.validate();
  const auto k0 = fjt::kin<D>();  // installed touching, stress-free
  auto k = k0;
  k.gap = -2e-7;                          // sigma = k_n 2e-7 = 2 MPa
  k.velocity = 0.2 * fjt::in_plane<D>();  // k_s A du grows 1 MPa a step
  const int steps = 40;
  auto alone = [&](const typename Law::params& p) {
    std::vector<result> out;
    auto s = Law::initial(p, k0);
    for (int i = 0; i < steps; ++i) {
      out.push_back(Law::evaluate(p, s, k));
      s = out.back().next;
    }
    return out;
  };
  const auto ra = alone(a), rb = alone(b);
  auto sa = Law::initial(a, k0), sb = Law::initial(b, k0);
  int differ = 0;
  for (int i = 0; i < steps; ++i) {
    const auto x = Law::evaluate(a, sa, k);
    const auto y = Law::evaluate(b, sb, k);
    CHECK(same_result(x, ra[static_cast<std::size_t>(i)]));
    CHECK(same_result(y, rb[static_cast<std::size_t>(i)]));
    if (!same_result(x, y)) ++differ;
    sa = x.next;
    sb = y.next;
  }
  CHECK(differ > 0);  // the angles matter in this loading
  CHECK(ra.back().bonded == 0);  // both broke within the run
  CHECK(rb.back().bonded == 0);
}

TEST_CASE_TEMPLATE("flat_joint params: values that used to give inf or NaN are refused", Law, law2,
                   law3) {
  using P = typename Law::params;
  expect_bad<Law>([](P& p) { p.emod = 35e9; p.kratio = 1e-310; }, "kratio", "-");
  expect_bad<Law>([](P& p) { p.radius = 1e200; }, "radius", "m");
  expect_bad<Law>([](P& p) { p.radius = 1e-300; }, "radius", "m");
  expect_bad<Law>([](P& p) { p.rmul = 1e200; }, "rmul", "-");
  expect_bad<Law>([](P& p) { p.kn = 1e300; }, "kn", "Pa/m");
  expect_bad<Law>([](P& p) { p.emod = 1e300; p.kratio = 2.0; }, "emod", "Pa");
  expect_bad<Law>([](P& p) { p.sigma_c = 1e300; }, "sigma_c", "Pa");
  expect_bad<Law>([](P& p) { p.mu = 1e300; }, "mu", "-");
  expect_bad<Law>([](P& p) { p.g_install = 1e300; }, "g_install", "m");
}

TEST_CASE("check_kinematics: zero radii and out-of-range motion are refused by name") {
  auto k = fjt::kin<3>();
  k.mass = 1e-6;
  CHECK_NOTHROW(check_kinematics(k));
  auto bad = [&](const std::function<void(contact_kinematics<3>&)>& edit, const std::string& name,
                 const std::string& unit) {
    auto x = k;
    edit(x);
    expect_error([&] { check_kinematics(x); }, name, unit);
  };
  bad([](auto& x) { x.radius = 0.0; }, "kinematics.radius", "m");
  bad([](auto& x) { x.length = 0.0; }, "kinematics.length", "m");
  bad([](auto& x) { x.gap = 1e300; }, "kinematics.gap", "m");
  bad([](auto& x) { x.dt = 1e300; }, "kinematics.dt", "s");
  bad([](auto& x) { x.velocity[1] = 1e300; }, "kinematics.velocity", "m/s");
  bad([](auto& x) { x.dt = 1.0; x.velocity[1] = 1e4; }, "kinematics.velocity", "m (|v| dt)");
  bad([](auto& x) { x.spin2[2] = 1e300; }, "kinematics.spin", "rad/s");
  bad([](auto& x) { x.normal *= 2.0; }, "kinematics.normal", "-");
  bad([](auto& x) { x.kappa = -1.0; }, "kinematics.kappa", "-");
  bad([](auto& x) { x.branch1[0] = std::numeric_limits<double>::quiet_NaN(); }, "kinematics.branch1", "m");
  // Within the bounds the law is finite even at their ends (tests/fuzz covers the inside).
  auto p = fjt::params<law3>();
  p.emod = bounds::modulus_max;
  p.kratio = bounds::ratio_min;
  p.validate();
  auto e = k;
  e.radius = bounds::length_max;
  e.length = bounds::length_min;
  e.gap = -bounds::length_max;
  check_kinematics(e);
  CHECK(fjt::all_finite(law3::evaluate(p, law3::initial(p, e), e)));
}
