// Flat-joint contact model (theory §3): strengths, bending, rocking, partial opening,
// energies, RPT creep, i/j swap, robustness. Expected numbers come from the physics
// (closed forms, invariants, the golden relaxation values of theory §1.6.4), not from
// the code's own output.
#include <doctest/doctest.h>

#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/contact/linear.hpp"
#include "rptdem/core/concepts.hpp"
#include "test_flat_joint_support.hpp"

#include <cstring>
#include <random>
#include <type_traits>

using namespace rptdem;
using fjt::rel;

static_assert(ContactLaw<flat_joint_model<2, 2>>);
static_assert(ContactLaw<flat_joint_model<2, 1, 1, no_rpt>>);
static_assert(ContactLaw<flat_joint_model<2, 4, 1, rpt<exp_law>>>);
static_assert(ContactLaw<flat_joint_model<3, 1, 3>>);
static_assert(ContactLaw<flat_joint_model<3, 2, 4, no_rpt>>);
static_assert(std::is_trivially_copyable_v<flat_joint_model<3, 2, 4>::state>);
static_assert(std::is_default_constructible_v<flat_joint_model<2, 2>::state>);
static_assert(flat_joint_model<3, 2, 4>::elements == 8);

// Models used by the dimension-generic tests.
using fj2_2 = flat_joint_model<2, 2, 1, no_rpt>;
using fj2_3 = flat_joint_model<2, 3, 1, no_rpt>;
using fj3_13 = flat_joint_model<3, 1, 3, no_rpt>;
using fj3_24 = flat_joint_model<3, 2, 4, no_rpt>;

namespace {

/// Expected centroid offset of element e (theory §3.2), in the frame (t) or (s, t).
template <class Law>
void expected_centroid(int e, double r, double& x1, double& x2) {
  if constexpr (Law::dim == 2) {
    const double le = 2.0 * r / Law::nr;
    x1 = -r + (e + 0.5) * le;
    x2 = 0.0;
  } else {
    const int i = e / Law::nalpha + 1, j = e % Law::nalpha + 1;
    const double ri = i * r / Law::nr, rim = (i - 1) * r / Law::nr;
    const double dth = 2.0 * fjt::pi / Law::nalpha;
    const double rho = (2.0 / 3.0) * (ri * ri * ri - rim * rim * rim) / (ri * ri - rim * rim) *
                       (Law::nalpha == 1 ? 0.0 : std::sin(dth / 2.0) / (dth / 2.0));
    const double th = (j - 0.5) * dth;
    x1 = rho * std::cos(th);
    x2 = rho * std::sin(th);
  }
}

/// The element offset x_e in global coordinates, from the frame the state carries.
template <class Law>
vec<Law::dim> global_offset(const typename Law::state& s, double x1, double x2) {
  const vec<Law::dim> n = unpack<Law::dim>(s.normal);
  if constexpr (Law::dim == 2) {
    (void)x2;
    return x1 * tangent2(n);
  } else {
    const Eigen::Vector3d sa = unpack<3>(s.s_axis);
    return x1 * sa + x2 * n.cross(sa);
  }
}

}  // namespace

TEST_CASE_TEMPLATE("pure tension breaks every element at sigma_c A in one step", Law, fj2_2,
                   fj2_3, fj3_13, fj3_24) {
  constexpr int D = Law::dim;
  auto p = fjt::params<Law>();
  p.validate();
  auto k = fjt::kin<D>();
  auto s = Law::initial(p, k);
  const double a = fjt::area_of<D>(k.radius);
  // Opening steps of sigma_c/(40.5 kn): the 41st is the first beyond the strength.
  const double dg = p.sigma_c / p.kn / 40.5;
  double f_peak = 0.0;
  int broke_at = -1;
  for (int j = 1; j <= 60; ++j) {
    k.gap = j * dg;
    k.time = 0.25 * j;
    const auto r = Law::evaluate(p, s, k);
    if (r.break_count > 0) {
      broke_at = j;
      CHECK(r.break_count == Law::elements);  // all at once, none earlier
      CHECK(has(r.events, contact_event::bond_broke));
      CHECK(has(r.events, contact_event::separated));
      CHECK(r.bonded == 0);
      CHECK(r.force.norm() == 0.0);
      for (int b = 0; b < r.break_count; ++b) {
        const auto& ev = r.breaks[static_cast<std::size_t>(b)];
        CHECK(ev.element == b);
        CHECK(ev.mode == break_mode::tension);
        CHECK(ev.time == k.time);
        double x1, x2;
        expected_centroid<Law>(ev.element, k.radius, x1, x2);
        const vec<D> expect = k.point + global_offset<Law>(s, x1, x2);
        CHECK((ev.position - expect).norm() < 1e-12 * k.radius);
        CHECK(r.next.elem[static_cast<std::size_t>(b)].mode == break_mode::tension);
      }
      break;
    }
    CHECK(r.bonded == Law::elements);
    CHECK(r.events == contact_event::none);
    // Bonded interface in tension: F = -kn A g along n (pulls piece 2 back).
    CHECK(rel(r.force.dot(k.normal), -p.kn * a * k.gap) < 1e-12);
    f_peak = std::max(f_peak, -r.force.dot(k.normal));
    s = r.next;
  }
  CHECK(broke_at == 41);
  CHECK(rel(f_peak, p.sigma_c * a * 40.0 / 40.5) < 1e-12);  // the last step below sigma_c A
  CHECK(f_peak < p.sigma_c * a);
}

TEST_CASE_TEMPLATE("shear under compression breaks at (c + sigma tan phi) A", Law, fj2_2, fj3_13,
                   fj3_24) {
  constexpr int D = Law::dim;
  for (auto mode : {fj_residual::zero, fj_residual::residual}) {
    CAPTURE(static_cast<int>(mode));
    auto p = fjt::params<Law>();
    p.res_mode = mode;
    p.coh_res = 2e6;
    auto k = fjt::kin<D>();
    auto s = Law::initial(p, k);
    const double a = fjt::area_of<D>(k.radius);
    const double sigma = 5e6;
    const double tau_c = p.coh + sigma * std::tan(p.phi_deg * fjt::pi / 180.0);
    k.gap = -sigma / p.kn;
    s = Law::evaluate(p, s, k).next;  // compress, no shear yet
    const vec<D> dir = fjt::in_plane<D>();
    k.velocity = dir * (tau_c / (p.ks * 40.5) / k.dt);  // 41st step exceeds tau_c
    int broke_at = -1;
    double f_peak = 0.0;
    for (int j = 1; j <= 60; ++j) {
      const auto r = Law::evaluate(p, s, k);
      CHECK(rel(r.fn, sigma * a) < 1e-12);
      const vec<D> fs = r.force - r.force.dot(k.normal) * k.normal;
      if (r.break_count > 0) {
        broke_at = j;
        CHECK(r.break_count == Law::elements);
        for (int b = 0; b < r.break_count; ++b)
          CHECK(r.breaks[static_cast<std::size_t>(b)].mode == break_mode::shear);
        if (mode == fj_residual::zero) {
          CHECK(fs.norm() == 0.0);  // M_r = 0: the shear force drops to zero
        } else {                    // M_r = 1: to the residual strength c_r + mu sigma
          CHECK(rel(fs.norm(), a * (p.coh_res + p.mu * sigma)) < 1e-12);
        }
        s = r.next;
        break;
      }
      CHECK(rel(fs.norm(), j * tau_c / 40.5 * a) < 1e-10);
      CHECK(fs.dot(dir) < 0.0);  // resists the relative motion of piece 2
      f_peak = std::max(f_peak, fs.norm());
      s = r.next;
    }
    CHECK(broke_at == 41);
    CHECK(rel(f_peak, tau_c * a * 40.0 / 40.5) < 1e-10);
    // Keep shearing: the broken interface slides at mu sigma A (+ c_r A with M_r = 1).
    typename Law::result r;
    for (int j = 0; j < 100; ++j) {
      r = Law::evaluate(p, s, k);
      s = r.next;
    }
    const double limit = a * (p.mu * sigma + (mode == fj_residual::residual ? p.coh_res : 0.0));
    const vec<D> fs = r.force - r.force.dot(k.normal) * k.normal;
    CHECK(rel(fs.norm(), limit) < 1e-12);
    CHECK(has(r.events, contact_event::slipping));
    if (mode == fj_residual::residual) {
      // Opening loses the residual cohesion for good.
      auto ko = k;
      ko.gap = 1e-9;
      ko.velocity.setZero();
      const auto ro = Law::evaluate(p, s, ko);
      CHECK(ro.force.norm() == 0.0);
      CHECK(ro.deletable == (ko.gap > p.g_install));
      s = ro.next;
      for (int j = 0; j < 100; ++j) s = Law::evaluate(p, s, k).next;
      r = Law::evaluate(p, s, k);
      const vec<D> f2 = r.force - r.force.dot(k.normal) * k.normal;
      CHECK(rel(f2.norm(), a * p.mu * sigma) < 1e-12);
    }
  }
}

TEST_CASE_TEMPLATE("pure bending of a bonded interface gives M = -kn I theta", Law, fj2_2, fj2_3,
                   fj3_13, fj3_24) {
  constexpr int D = Law::dim;
  auto p = fjt::params<Law>();
  auto k = fjt::kin<D>();
  const auto s = Law::initial(p, k);
  const double theta = 2e-4;  // edge stress kn theta R = 2 MPa < sigma_c
  k.spin2 = fjt::bend_spin<D>(theta / k.dt);
  const auto r = Law::evaluate(p, s, k);
  const double i = fjt::inertia_of<D>(k.radius);
  const double m_expect = p.kn * i * theta;
  CHECK(r.bonded == Law::elements);
  CHECK(r.force.norm() < 1e-12 * p.kn * fjt::area_of<D>(k.radius) * theta * k.radius);
  if constexpr (D == 2) {
    CHECK(rel(r.moment_c, -m_expect) < 1e-12);
    CHECK(rel(r.moment2, -m_expect) < 1e-12);
    CHECK(rel(r.moment1, m_expect) < 1e-12);
  } else {
    const Eigen::Vector3d axis = fjt::bend_spin<3>(1.0);
    CHECK((r.moment_c + m_expect * axis).norm() < 1e-12 * m_expect);
    CHECK((r.moment2 - r.moment_c).norm() < 1e-12 * m_expect);
    CHECK((r.moment1 + r.moment_c).norm() < 1e-12 * m_expect);
  }
  CHECK(rel(r.energy.strain, 0.5 * p.kn * i * theta * theta) < 1e-12);
}

TEST_CASE_TEMPLATE("elastic energies and stiffnesses of a bonded interface", Law, fj2_2, fj3_24) {
  constexpr int D = Law::dim;
  auto p = fjt::params<Law>();
  auto k = fjt::kin<D>();
  const double a = fjt::area_of<D>(k.radius);
  auto s = Law::initial(p, k);
  k.gap = -3e-7;
  k.velocity = fjt::in_plane<D>() * (1e-7 / k.dt);
  const auto r = Law::evaluate(p, s, k);
  const double fn = p.kn * a * 3e-7, fs = p.ks * a * 1e-7;
  CHECK(rel(r.fn, fn) < 1e-12);
  CHECK(rel((r.force - r.fn * k.normal).norm(), fs) < 1e-12);
  CHECK(rel(r.energy.strain, 0.5 * fn * fn / (p.kn * a) + 0.5 * fs * fs / (p.ks * a)) < 1e-12);
  CHECK(r.energy.slip == 0.0);
  CHECK(r.energy.creep == 0.0);

  const auto st = Law::stiffness(p, k);
  CHECK(rel(st.kn, p.kn * a) < 1e-15);
  CHECK(rel(st.ks, p.ks * a) < 1e-15);
  CHECK(rel(st.kn_rot, p.kn * fjt::inertia_of<D>(k.radius)) < 1e-15);
  if constexpr (D == 2) {
    CHECK(st.ks_rot == 0.0);
  } else {
    CHECK(rel(st.ks_rot, p.ks * 0.5 * fjt::pi * std::pow(k.radius, 4)) < 1e-15);
  }
  // Deformability method: kn = E*/L, ks = kn/kappa*; radius multiplier scales R.
  auto q = p;
  q.emod = 35e9;
  q.kratio = 2.0;
  q.rmul = 0.5;
  const auto sq = Law::stiffness(q, k);
  const double kn = 35e9 / k.length, rr = 0.5 * k.radius;
  CHECK(rel(sq.kn, kn * fjt::area_of<D>(rr)) < 1e-15);
  CHECK(rel(sq.ks, 0.5 * kn * fjt::area_of<D>(rr)) < 1e-15);
  q.radius = 2e-3;  // a set radius overrides the multiplier
  CHECK(rel(Law::stiffness(q, k).kn, kn * fjt::area_of<D>(2e-3)) < 1e-15);
}

TEST_CASE("slip energy of an unbonded element sliding at its Coulomb limit") {
  using law = flat_joint_model<2, 1, 1, no_rpt>;
  auto p = fjt::params<law>();
  auto k = fjt::kin<2>();
  auto s = law::initial(p, k, default_install<2>(p, fj_interface::slit));
  const double a = fjt::area_of<2>(k.radius);
  k.gap = -1e-7;
  const double fn = p.kn * a * 1e-7, trial = 3.0 * p.mu * fn;
  k.velocity = vec<2>(0.0, trial / (p.ks * a) / k.dt);
  const auto r = law::evaluate(p, s, k);
  CHECK(has(r.events, contact_event::slipping));
  CHECK(has(r.events, contact_event::slip_onset));
  CHECK(rel(std::fabs(r.force.y()), p.mu * fn) < 1e-12);
  // Dissipated: the limit force times the plastic slip (trial - limit)/(ks A).
  CHECK(rel(r.energy.slip, p.mu * fn * (trial - p.mu * fn) / (p.ks * a)) < 1e-12);
  const auto r2 = law::evaluate(p, r.next, k);
  CHECK(has(r2.events, contact_event::slipping));
  CHECK_FALSE(has(r2.events, contact_event::slip_onset));
}

TEST_CASE("a fully broken 2D interface in compression rocks about its edge: |M| <= F_n R") {
  // Wedge-shaped pressure on the compressed length w at the edge xi = R:
  // F = kn t theta w^2 / 2, lever arm R - w/3, so M = -F (R - w/3) -> -F R as theta grows.
  for (int nr : {1, 2, 3}) {
    CAPTURE(nr);
    auto run = [&](auto law_tag) {
      using law = decltype(law_tag);
      auto p = fjt::params<law>();
      const auto k0 = fjt::kin<2>();
      const double r = k0.radius, f = 100.0;
      const auto s = law::initial(p, k0, default_install<2>(p, fj_interface::slit));
      double last_ratio = 0.0;
      for (double theta : {1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1.0, 10.0}) {
        const double w = std::sqrt(2.0 * f / (p.kn * theta));
        REQUIRE(w < 2.0 * r);
        auto k = k0;
        k.spin2 = theta / k.dt;
        k.gap = theta * (r - w);  // g_s = theta xi0, xi0 = R - w
        const auto res = law::evaluate(p, s, k);
        CHECK(rel(res.fn, f) < 1e-9);
        CHECK(rel(res.moment_c, -f * (r - w / 3.0)) < 1e-9);
        CHECK(std::fabs(res.moment_c) < f * r);
        const double ratio = -res.moment_c / (f * r);
        CHECK(ratio > last_ratio);
        last_ratio = ratio;
      }
      CHECK(last_ratio > 0.9995);
      // And never more than F_n R, whatever the gap and rotation.
      std::mt19937_64 gen(7);
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      for (int i = 0; i < 2000; ++i) {
        auto k = k0;
        k.spin2 = 1e-2 * u(gen) / k.dt;
        k.gap = 1e-5 * u(gen);
        const auto res = law::evaluate(p, s, k);
        CHECK(std::fabs(res.moment_c) <= res.fn * r * (1.0 + 1e-12));
      }
    };
    if (nr == 1) run(flat_joint_model<2, 1, 1, no_rpt>{});
    if (nr == 2) run(flat_joint_model<2, 2, 1, no_rpt>{});
    if (nr == 3) run(flat_joint_model<2, 3, 1, no_rpt>{});
  }
}

TEST_CASE("2D partially open unbonded elements match the closed forms of theory §3.4") {
  using law = flat_joint_model<2, 3, 1, no_rpt>;
  auto p = fjt::params<law>();
  const auto k0 = fjt::kin<2>();
  const double r = k0.radius, t = 1.0;
  const auto s = law::initial(p, k0, default_install<2>(p, fj_interface::slit));
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int partial = 0;
  for (int i = 0; i < 500; ++i) {
    const double gs = 2e-6 * u(gen), th = 5e-3 * u(gen);
    auto k = k0;
    k.gap = gs;
    k.spin2 = th / k.dt;
    const auto res = law::evaluate(p, s, k);
    double m_sum = 0.0;
    for (int e = 0; e < 3; ++e) {
      const double a = -r + e * 2.0 * r / 3.0, b = a + 2.0 * r / 3.0;
      // Compressed sub-interval [c, d]: theta xi > g_s (theory §3.4).
      double c = a, d = b;
      bool empty = false;
      if (th > 0.0) {
        c = std::max(a, gs / th);
      } else if (th < 0.0) {
        d = std::min(b, gs / th);
      } else {
        empty = !(gs < 0.0);
      }
      double fe = 0.0, sxp = 0.0;
      if (!empty && c < d) {
        fe = t * p.kn * (th * (d * d - c * c) / 2.0 - gs * (d - c));
        sxp = t * p.kn * (th * (d * d * d - c * c * c) / 3.0 - gs * (d * d - c * c) / 2.0);
        if (c > a || d < b) ++partial;
      }
      m_sum += -sxp;
      const double scale = t * p.kn * r * (std::fabs(th) * r + std::fabs(gs));
      CHECK(std::fabs(res.next.elem[static_cast<std::size_t>(e)].fn - fe) < 1e-12 * scale);
    }
    const double mscale = t * p.kn * r * r * (std::fabs(th) * r + std::fabs(gs));
    CHECK(std::fabs(res.moment_c - m_sum) < 1e-12 * mscale);
  }
  CHECK(partial > 100);  // the sample really exercised partial opening
}

TEST_CASE("gapped and slit interfaces: no tension, closing gap, deletion") {
  using law = flat_joint_model<2, 2, 1, no_rpt>;
  auto p = fjt::params<law>();
  p.g_open = 1e-6;
  p.g_install = 5e-7;
  auto k = fjt::kin<2>();
  const double a = fjt::area_of<2>(k.radius);
  const auto sg = law::initial(p, k, default_install<2>(p, fj_interface::gapped));
  CHECK(sg.bonded_count() == 0);
  k.gap = -0.5e-6;  // not yet closed by g_o
  auto r = law::evaluate(p, sg, k);
  CHECK(r.force.norm() == 0.0);
  CHECK(has(r.events, contact_event::separated));
  CHECK_FALSE(r.deletable);  // g_c is within the installation range
  k.gap = -1.5e-6;
  r = law::evaluate(p, sg, k);
  CHECK(rel(r.fn, p.kn * a * 0.5e-6) < 1e-12);

  auto ks = fjt::kin<2>();
  const auto ss = law::initial(p, ks, default_install<2>(p, fj_interface::slit));
  ks.gap = 1e-7;  // opening: a slit carries no tension
  r = law::evaluate(p, ss, ks);
  CHECK(r.force.norm() == 0.0);
  CHECK_FALSE(r.deletable);
  ks.gap = 1e-6;  // beyond g_i with every element open: the host may delete it
  r = law::evaluate(p, ss, ks);
  CHECK(r.deletable);
  // A bonded interface is never deletable.
  const auto sb = law::initial(p, ks);
  ks.gap = 1e-9;
  CHECK_FALSE(law::evaluate(p, sb, ks).deletable);

  // init_force: the replaced LM force is carried from the first step on.
  auto in = default_install<2>(p, fj_interface::bonded);
  in.init_force = vec<2>(200.0, 30.0);  // 200 N compression (pushes piece 2 along +n), 30 N shear
  auto k2 = fjt::kin<2>();
  const auto si = law::initial(p, k2, in);
  r = law::evaluate(p, si, k2);
  CHECK(rel(r.fn, 200.0) < 1e-12);
  CHECK((r.force - in.init_force).norm() < 1e-12 * 200.0);
}

TEST_CASE("creep of an unbonded element equals the exact RPT relaxation (golden values)") {
  // theory §1.6.4 golden values: slate, k_s = 2e10 N/m, F_n = 3.3e4 N.
  const double fn = 3.3e4, ksa = 2e10;
  auto run = [&](auto load_tag, auto creep_tag, rpt_scope scope) {
    using loader = decltype(load_tag);
    using creeper = decltype(creep_tag);
    constexpr int D = loader::dim;
    auto k = fjt::kin<D>(0.33e-3, 1e-9);
    const double a = fjt::area_of<D>(k.radius);
    typename creeper::params p = fjt::params<creeper>();
    p.rpt.alpha = 5.44246e-15;  // the table was computed with the rounded values of 1.4
    p.rpt.beta = 37.07063;
    p.ks = ksa / a;
    p.kn = 2.0 * p.ks;
    p.mu = 1.0;
    p.scope = scope;
    typename loader::params pl = fjt::params<loader>();
    static_cast<flat_joint_params_base&>(pl) = p;
    auto s = loader::initial(pl, k, default_install<D>(pl, fj_interface::slit));
    k.gap = -fn / (p.kn * a);
    auto load_to = [&](double m0) {  // elastic shear to |F_s| = m0 F_n, no creep
      auto kl = k;
      kl.velocity = fjt::in_plane<D>() * (m0 * fn / ksa / kl.dt);
      auto st = loader::initial(pl, fjt::kin<D>(0.33e-3, 1e-9),
                                default_install<D>(pl, fj_interface::slit));
      return loader::evaluate(pl, st, kl).next;
    };
    auto shear_of = [&](const typename creeper::result& r) {
      return (r.force - r.force.dot(k.normal) * k.normal).norm();
    };
    // m0 = 0.6, one step of 1 s.
    s = load_to(0.6);
    auto kc = k;
    kc.dt = 1.0;
    const auto r = creeper::evaluate(p, s, kc);
    CHECK(rel(r.fn, fn) < 1e-12);
    CHECK(rel(shear_of(r) / fn, 0.447970752018939) < 1e-10);
    CHECK(has(r.events, contact_event::crept));
    const double f0 = 0.6 * fn, f1 = shear_of(r);
    CHECK(rel(r.energy.creep, (f0 * f0 - f1 * f1) / (2.0 * ksa)) < 1e-9);
    CHECK(rel(r.next.creep_slip, (f0 - f1) / ksa) < 1e-9);
    // m0 = 0.5 relaxed for 12 s in 12 steps: the same as one 12 s step (exact integrator).
    s = load_to(0.5);
    typename creeper::result rr;
    for (int i = 0; i < 12; ++i) {
      rr = creeper::evaluate(p, s, kc);
      s = rr.next;
    }
    CHECK(rel(shear_of(rr) / fn, 0.380709598322108) < 1e-10);
  };
  SUBCASE("2D, one element") {
    run(flat_joint_model<2, 1, 1, no_rpt>{}, flat_joint_model<2, 1, 1>{}, rpt_scope::element);
  }
  SUBCASE("2D, two elements, per element") {
    run(flat_joint_model<2, 2, 1, no_rpt>{}, flat_joint_model<2, 2, 1>{}, rpt_scope::element);
  }
  SUBCASE("2D, two elements, per contact") {
    run(flat_joint_model<2, 2, 1, no_rpt>{}, flat_joint_model<2, 2, 1>{}, rpt_scope::contact);
  }
  SUBCASE("3D, 1 x 3 elements, per element") {
    run(flat_joint_model<3, 1, 3, no_rpt>{}, flat_joint_model<3, 1, 3>{}, rpt_scope::element);
  }
  SUBCASE("3D, 2 x 4 elements, per contact") {
    run(flat_joint_model<3, 2, 4, no_rpt>{}, flat_joint_model<3, 2, 4>{}, rpt_scope::contact);
  }
}

TEST_CASE("an unbonded element creeps like an LM contact of shear stiffness ks A_e") {
  using fj = flat_joint_model<2, 1, 1>;
  using lm = linear_model<2>;
  auto k = fjt::kin<2>(0.5e-3, 1e-6);
  const double a = fjt::area_of<2>(k.radius);
  auto p = fjt::params<fj>();
  p.mu = 0.6;
  lm::params q;
  q.kn = p.kn * a;
  q.ks = p.ks * a;
  q.mu = p.mu;
  q.rpt = p.rpt;
  auto sf = fj::initial(p, k, default_install<2>(p, fj_interface::slit));
  auto sl = lm::initial(q, k);
  k.gap = -2e-7;
  k.velocity = vec<2>(0.0, 0.01);  // shears to the Coulomb limit, then creeps while sliding
  for (int step = 0; step < 200; ++step) {
    if (step == 50) k.velocity.setZero();  // hold: pure relaxation
    if (step == 50) k.dt = 0.1;
    const auto rf = fj::evaluate(p, sf, k);
    const auto rl = lm::evaluate(q, sl, k);
    CHECK(rel(rf.force.y(), rl.force.y()) < 1e-12);
    CHECK(rel(rf.fn, rl.force.x()) < 1e-12);
    CHECK(std::fabs(rf.energy.creep - rl.energy.creep) <= 1e-12 * std::fabs(rl.energy.creep) + 1e-300);
    CHECK(std::fabs(rf.energy.slip - rl.energy.slip) <= 1e-12 * std::fabs(rl.energy.slip) + 1e-300);
    CHECK(rf.events == rl.events);
    sf = rf.next;
    sl = rl.next;
  }
  CHECK(rel(sf.creep_slip, sl.creep_slip) < 1e-12);
  CHECK(sl.creep_slip > 0.0);
}

TEST_CASE("bonded elements do not creep; variant C ratchets mu per element or per contact") {
  using law = flat_joint_model<2, 2, 1>;
  auto p = fjt::params<law>();
  auto k = fjt::kin<2>();
  auto s = law::initial(p, k);
  k.gap = -1e-6;
  k.velocity = vec<2>(0.0, 1e-7 / k.dt);  // 0.5 MPa shear: far below the strength
  s = law::evaluate(p, s, k).next;
  k.velocity.setZero();
  k.dt = 100.0;
  const auto r = law::evaluate(p, s, k);
  CHECK_FALSE(has(r.events, contact_event::crept));
  CHECK(r.next.elem[0].fs == s.elem[0].fs);

  for (auto scope : {rpt_scope::element, rpt_scope::contact}) {
    CAPTURE(static_cast<int>(scope));
    auto q = p;
    q.rpt.variant = coupling::friction_ratchet;
    q.scope = scope;
    auto kk = fjt::kin<2>();
    auto st = law::initial(q, kk, default_install<2>(q, fj_interface::slit));
    kk.gap = -1e-6;
    kk.spin2 = 1e-4 / kk.dt;  // uneven pressure: element 1 carries more than element 0
    kk.velocity = vec<2>(0.0, 2e-7 / kk.dt);
    st = law::evaluate(q, st, kk).next;
    kk.spin2 = 0.0;
    kk.velocity.setZero();
    kk.dt = 1.0;
    const auto rr = law::evaluate(q, st, kk);
    const auto& e0 = rr.next.elem[0];
    const auto& e1 = rr.next.elem[1];
    CHECK(e0.mu_c < q.mu);
    CHECK(e1.mu_c < q.mu);
    if (scope == rpt_scope::contact) {
      CHECK(e0.mu_c == e1.mu_c);  // one coefficient per contact: m1 of the contact
      CHECK(rel(e0.mu_c, std::fabs(e0.fs + e1.fs) / (e0.fn + e1.fn)) < 1e-12);
    } else {
      CHECK(rel(e0.mu_c, std::fabs(e0.fs) / e0.fn) < 1e-12);
      CHECK(rel(e1.mu_c, std::fabs(e1.fs) / e1.fn) < 1e-12);
      CHECK(e0.mu_c != e1.mu_c);
    }
  }
}

TEST_CASE_TEMPLATE("i/j swap gives equal and opposite force, exchanged moments", Law,
                   flat_joint_model<2, 2>, flat_joint_model<2, 3, 1, no_rpt>,
                   flat_joint_model<3, 1, 3>, flat_joint_model<3, 2, 4>) {
  constexpr int D = Law::dim;
  using traits = typename Law::traits;
  auto p = fjt::params<Law>();
  p.sigma_c = 3e6;  // weak enough that some elements break on the way
  if constexpr (Law::kinetics::enabled) p.rpt = presets::slate();
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto k = fjt::kin<D>();
  k.kappa = 1e6;  // strong creep
  vec<D> n;
  for (int d = 0; d < D; ++d) n[d] = u(gen);
  k.normal = n.normalized();
  k.branch1 = -k.radius * k.normal;
  k.branch2 = k.radius * k.normal;
  auto s = Law::initial(p, k);
  int broken = 0;
  for (int step = 0; step < 40; ++step) {
    k.gap = -4e-7 + 6e-7 * u(gen) * (step > 20 ? 1.0 : 0.3);
    for (int d = 0; d < D; ++d) k.velocity[d] = 2e-2 * u(gen);
    if constexpr (D == 2) {
      k.spin1 = 200.0 * u(gen);
      k.spin2 = 200.0 * u(gen);
    } else {
      for (int d = 0; d < 3; ++d) {
        k.spin1[d] = 200.0 * u(gen);
        k.spin2[d] = 200.0 * u(gen);
      }
    }
    const auto r1 = Law::evaluate(p, s, k);
    const auto r2 = Law::evaluate(p, traits::swap(s), swapped(k));
    const double fscale = p.kn * fjt::area_of<D>(k.radius) * 1e-6;
    const double mscale = fscale * k.radius;
    CHECK((r1.force + r2.force).norm() < 1e-12 * fscale);
    if constexpr (D == 2) {
      CHECK(std::fabs(r1.moment1 - r2.moment2) < 1e-12 * mscale);
      CHECK(std::fabs(r1.moment2 - r2.moment1) < 1e-12 * mscale);
    } else {
      CHECK((r1.moment1 - r2.moment2).norm() < 1e-12 * mscale);
      CHECK((r1.moment2 - r2.moment1).norm() < 1e-12 * mscale);
    }
    CHECK(std::fabs(r1.energy.strain - r2.energy.strain) <= 1e-12 * r1.energy.strain + 1e-300);
    CHECK(r1.break_count == r2.break_count);
    const auto back = traits::swap(r2.next);
    for (int e = 0; e < Law::elements; ++e) {
      const auto& a = r1.next.elem[static_cast<std::size_t>(e)];
      const auto& b = back.elem[static_cast<std::size_t>(e)];
      CHECK(a.bonded == b.bonded);
      CHECK(std::fabs(a.fn - b.fn) < 1e-12 * fscale);
      if constexpr (D == 2) {
        CHECK(std::fabs(a.fs - b.fs) < 1e-12 * fscale);
      } else {
        CHECK(std::fabs(a.fs[0] - b.fs[0]) < 1e-12 * fscale);
        CHECK(std::fabs(a.fs[1] - b.fs[1]) < 1e-12 * fscale);
      }
    }
    broken += r1.break_count;
    s = r1.next;
  }
  CHECK(broken > 0);
  CHECK(s.bonded_count() < Law::elements);

  // pack/unpack round trip: the same state, so the same evaluation bit for bit.
  std::array<double, traits::doubles> raw{};
  traits::pack(s, raw.data());
  const auto s2 = traits::unpack(raw.data());
  std::array<double, traits::doubles> raw2{};
  traits::pack(s2, raw2.data());
  CHECK(std::memcmp(raw.data(), raw2.data(), sizeof(raw)) == 0);
  const auto ra = Law::evaluate(p, s, k), rb = Law::evaluate(p, s2, k);
  CHECK(ra.force == rb.force);
}

TEST_CASE_TEMPLATE("no NaN or inf for tiny normal forces and large rotations", Law,
                   flat_joint_model<2, 2>, flat_joint_model<3, 1, 3>, flat_joint_model<3, 2, 4>) {
  constexpr int D = Law::dim;
  auto p = fjt::params<Law>();
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto type : {fj_interface::bonded, fj_interface::slit}) {
    auto k = fjt::kin<D>();
    auto s = Law::initial(p, k, default_install<D>(p, type));
    // F_n -> 0+ with shear: the unit cannot hold shear (RPT releases it), no overflow.
    for (double g : {-1e-300, -1e-200, -1e-30, -1e-12}) {
      k.gap = g;
      k.velocity = fjt::in_plane<D>() * 1.0;
      const auto r = Law::evaluate(p, s, k);
      CHECK(fjt::all_finite(r));
      s = r.next;
    }
    // Large, random rotations and flips of the normal with large time steps.
    for (int step = 0; step < 300; ++step) {
      vec<D> n;
      for (int d = 0; d < D; ++d) n[d] = u(gen);
      if (step % 7 == 0) n = -unpack<D>(s.normal);  // exact reversal
      k.normal = n.normalized();
      k.gap = 1e-5 * u(gen) * (step % 3 == 0 ? 1e-290 : 1.0);
      for (int d = 0; d < D; ++d) k.velocity[d] = 1e3 * u(gen);
      k.dt = step % 2 ? 1.0 : 1e-7;
      if constexpr (D == 2) {
        k.spin1 = 1e3 * u(gen);
        k.spin2 = 1e6 * u(gen);
      } else {
        for (int d = 0; d < 3; ++d) {
          k.spin1[d] = 1e3 * u(gen);
          k.spin2[d] = 1e6 * u(gen);
        }
      }
      const auto r = Law::evaluate(p, s, k);
      REQUIRE(fjt::all_finite(r));
      s = r.next;
    }
  }
}
