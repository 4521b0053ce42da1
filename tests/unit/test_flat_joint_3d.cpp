// Flat-joint contact model, 3D specifics (theory §3.2-3.5, 3.8): partial-opening
// quadrature against closed forms and brute force, quadrature convergence, objectivity
// under rigid rotation, twist resistance from element centroids.
#include <doctest/doctest.h>

#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/contact/flat_joint_quadrature.hpp"
#include "rptdem/core/shear_frame.hpp"
#include "test_flat_joint_support.hpp"

#include <random>

using namespace rptdem;
using fjt::rel;

namespace {

/// Clipped pressure over a full disc of radius R, gap g = g_s + |w| y (y along w):
/// exact circular-segment integrals, compressed part y < y0 = -g_s/|w|.
struct disc_exact {
  double fn, p;  // F = int p dA, P = |int x p dA| (along w)
};
disc_exact clipped_disc(double r, double gs, double wm, double kn) {
  const double y0 = std::clamp(-gs / wm, -r, r);
  const double q = std::sqrt(std::max(r * r - y0 * y0, 0.0));
  const double a = r * r * (0.5 * fjt::pi + std::asin(y0 / r)) + y0 * q;  // int dA
  const double s = -(2.0 / 3.0) * q * q * q;                             // int y dA
  const double t = 2.0 * (y0 * (2.0 * y0 * y0 - r * r) * q / 8.0 +
                          std::pow(r, 4) * std::asin(y0 / r) / 8.0 +
                          std::pow(r, 4) * fjt::pi / 16.0);  // int y^2 dA
  return {kn * (-gs * a - wm * s), std::fabs(kn * (-gs * s - wm * t))};
}

double scale_of(double radius, double gs, double ws, double wt, double kn) {
  return kn * radius * radius * (std::hypot(ws, wt) * radius + std::fabs(gs));
}

/// Brute-force midpoint rule in (r, theta) of the clipped pressure over one sector.
fj::resultant3 brute_sector(const fj::sector& e, double radius, double gs, double ws, double wt,
                            double kn, int nr, int nt) {
  fj::resultant3 out;
  const double r1 = e.r1 * radius, r2 = e.r2 * radius;
  const double hr = (r2 - r1) / nr, ht = (e.th2 - e.th1) / nt;
  for (int i = 0; i < nr; ++i) {
    const double r = r1 + (i + 0.5) * hr;
    for (int j = 0; j < nt; ++j) {
      const double th = e.th1 + (j + 0.5) * ht;
      const double xs = r * std::cos(th), xt = r * std::sin(th);
      const double p = std::max(-kn * (gs + ws * xs + wt * xt), 0.0);
      const double da = r * hr * ht;
      out.fn += p * da;
      out.ps += p * xs * da;
      out.pt += p * xt * da;
      out.energy += 0.5 * p * p / kn * da;
    }
  }
  return out;
}

}  // namespace

TEST_CASE("Gauss-Legendre rules integrate polynomials of degree 2n-1 exactly") {
  for (int n = 1; n <= fj_max_quad_points; ++n) {
    const auto& g = fj::gauss_legendre(n);
    REQUIRE(g.n == n);
    for (int deg = 0; deg <= 2 * n - 1; ++deg) {
      double sum = 0.0;
      for (int i = 0; i < n; ++i) sum += g.w[static_cast<std::size_t>(i)] * std::pow(g.x[static_cast<std::size_t>(i)], deg);
      const double exact = deg % 2 ? 0.0 : 2.0 / (deg + 1);
      CHECK(std::fabs(sum - exact) < 1e-13);
    }
  }
}

TEST_CASE("area moments of the 3D layout sum to the disc's A, I and J") {
  const auto& l = fj::layout<3, 2, 4>::get();
  double a = 0, ss = 0, st = 0, iss = 0, itt = 0, ist = 0;
  for (const auto& e : l.e) {
    a += e.area;
    ss += e.s_s;
    st += e.s_t;
    iss += e.i_ss;
    itt += e.i_tt;
    ist += e.i_st;
  }
  CHECK(rel(a, fjt::pi) < 1e-14);
  CHECK(std::fabs(ss) < 1e-15);
  CHECK(std::fabs(st) < 1e-15);
  CHECK(rel(iss, fjt::pi / 4.0) < 1e-14);
  CHECK(rel(itt, fjt::pi / 4.0) < 1e-14);
  CHECK(std::fabs(ist) < 1e-15);
  // The closed forms of one sector against brute force.
  const auto& e = l.e[5];
  double ba = 0, bi = 0, bst = 0;
  const int m = 2000;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      const double r = e.r1 + (i + 0.5) * (e.r2 - e.r1) / m;
      const double th = e.th1 + (j + 0.5) * (e.th2 - e.th1) / m;
      const double da = r * (e.r2 - e.r1) / m * (e.th2 - e.th1) / m;
      ba += da;
      bi += r * std::sin(th) * r * std::sin(th) * da;
      bst += r * std::cos(th) * r * std::sin(th) * da;
    }
  CHECK(rel(e.area, ba) < 1e-6);
  CHECK(rel(e.i_tt, bi) < 1e-6);
  CHECK(rel(e.i_st, bst) < 1e-5);
}

TEST_CASE("3D partial opening of a full disc equals the circular-segment closed form") {
  using law = flat_joint_model<3, 1, 1, no_rpt>;
  auto p = fjt::params<law>();
  const auto k0 = fjt::kin<3>();
  const double r = k0.radius;
  const auto s = law::initial(p, k0, default_install<3>(p, fj_interface::slit));
  for (int nq : {8, 0})
  for (double frac : {-0.95, -0.5, -0.1, 0.0, 0.3, 0.7, 0.99}) {
    CAPTURE(frac);
    CAPTURE(nq);
    p.quad_points = nq;
    const double theta = 1e-3;
    auto k = k0;
    k.spin2 = fjt::bend_spin<3>(theta / k.dt);
    k.gap = -frac * theta * r;  // opening line at y0 = frac R
    const auto res = law::evaluate(p, s, k);
    const auto ex = clipped_disc(r, k.gap, theta, p.kn);
    CHECK(rel(res.fn, ex.fn) < 1e-10);
    CHECK(rel(res.moment_c.norm(), ex.p) < 1e-10);
    // Moment about the bending axis, opposing the rotation.
    CHECK(res.moment_c.dot(fjt::bend_spin<3>(1.0)) < 0.0);
  }
}

TEST_CASE("3D sector quadrature against brute force, and its convergence 8 -> 16 points") {
  const auto& l = fj::layout<3, 2, 4>::get();
  std::mt19937_64 gen(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double radius = 1e-3, kn = 1e13;
  int partial = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    const double ws = 1e-3 * u(gen), wt = 1e-3 * u(gen), gs = 1e-6 * u(gen);
    for (const auto& e : l.e) {
      double lo, hi;
      fj::linear_range(e, e.r1 * radius, e.r2 * radius, ws, wt, lo, hi);
      if (!(gs + hi > 0.0 && gs + lo < 0.0)) continue;  // only partially open elements
      const auto q8 = fj::unbonded_sector(e, radius, gs, ws, wt, kn, 8);
      const auto q16 = fj::unbonded_sector(e, radius, gs, ws, wt, kn, 16);
      const auto q0 = fj::unbonded_sector(e, radius, gs, ws, wt, kn, 0);  // closed form
      CHECK(std::fabs(q0.fn - q16.fn) < 1e-12 * scale_of(radius, gs, ws, wt, kn));
      CHECK(std::fabs(q0.ps - q16.ps) < 1e-12 * scale_of(radius, gs, ws, wt, kn) * radius);
      CHECK(std::fabs(q0.pt - q16.pt) < 1e-12 * scale_of(radius, gs, ws, wt, kn) * radius);
      const double scale = kn * radius * radius * (std::hypot(ws, wt) * radius + std::fabs(gs));
      if (q16.fn < 1e-6 * scale) continue;  // a sliver: relative change meaningless
      ++partial;
      const double change = std::fabs(q8.fn - q16.fn) / q16.fn;
      worst = std::max(worst, change);
      CHECK(change < 1e-3);  // the required convergence criterion
      if (trial < 40) {
        const auto bf = brute_sector(e, radius, gs, ws, wt, kn, 400, 400);
        CHECK(std::fabs(q8.fn - bf.fn) < 2e-5 * scale);
        CHECK(std::fabs(q8.ps - bf.ps) < 2e-5 * scale * radius);
        CHECK(std::fabs(q8.pt - bf.pt) < 2e-5 * scale * radius);
        CHECK(std::fabs(q8.energy - bf.energy) < 2e-5 * scale * scale / kn / (radius * radius));
      }
    }
  }
  CHECK(partial > 100);
  MESSAGE("worst relative change of F_n from 8 to 16 points: ", worst);
}

TEST_CASE("quadrature convergence through the law: 16 x 16 changes F_n by < 1e-3") {
  using law = flat_joint_model<3, 2, 4, no_rpt>;
  auto p8 = fjt::params<law>();
  auto p16 = p8;
  p16.quad_points = 16;
  const auto k0 = fjt::kin<3>();
  const auto s = law::initial(p8, k0, default_install<3>(p8, fj_interface::slit));
  std::mt19937_64 gen(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    auto k = k0;
    k.gap = 1e-6 * u(gen);
    k.spin2 = Eigen::Vector3d(0.0, u(gen), u(gen)) * (2e-3 / k.dt);
    const auto a = law::evaluate(p8, s, k), b = law::evaluate(p16, s, k);
    if (b.fn <= 0.0) continue;
    CHECK(std::fabs(a.fn - b.fn) < 1e-3 * b.fn);
    CHECK((a.moment_c - b.moment_c).norm() < 1e-3 * b.moment_c.norm() + 1e-300);
  }
}

TEST_CASE("a loaded bonded 3D interface keeps |F| and |M| under a rigid rotation") {
  using law = flat_joint_model<3, 2, 4>;
  auto p = fjt::params<law>();
  auto k = fjt::kin<3>();
  auto s = law::initial(p, k);
  // Load: compression, shear, bending and twist.
  k.gap = -5e-7;
  k.velocity = Eigen::Vector3d(0.0, 3e-8, -1e-8) / k.dt;
  k.spin2 = Eigen::Vector3d(4e-5, 1e-4, -6e-5) / k.dt;
  auto r0 = law::evaluate(p, s, k);
  REQUIRE(r0.bonded == law::elements);
  s = r0.next;
  // Rigid rotation by 90 degrees about an oblique axis in 400 steps: both pieces spin with
  // omega, the relative velocity at the contact is zero, n and the branches rotate.
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
  const int steps = 400;
  const double dphi = 0.5 * fjt::pi / steps;
  const Eigen::Vector3d omega = axis * (dphi / k.dt);
  const Eigen::AngleAxisd step_rot(dphi, axis);
  k.velocity.setZero();
  k.spin1 = omega;
  k.spin2 = omega;
  Eigen::Vector3d n = k.normal, b1 = k.branch1, b2 = k.branch2;
  law::result r = r0;
  for (int i = 0; i < steps; ++i) {
    n = step_rot * n;
    b1 = step_rot * b1;
    b2 = step_rot * b2;
    k.normal = n.normalized();
    k.branch1 = b1;
    k.branch2 = b2;
    r = law::evaluate(p, s, k);
    s = r.next;
  }
  CHECK(rel(r.force.norm(), r0.force.norm()) < 1e-12);
  CHECK(rel(r.force.dot(k.normal), r0.force.dot(Eigen::Vector3d::UnitX())) < 1e-12);
  CHECK(rel(r.moment_c.norm(), r0.moment_c.norm()) < 1e-12);
  CHECK(rel(r.moment1.norm(), r0.moment1.norm()) < 1e-12);
  CHECK(rel(r.moment2.norm(), r0.moment2.norm()) < 1e-12);
  CHECK(rel(r.energy.strain, r0.energy.strain) < 1e-12);
  // And the force turned with the pair (frame transport is first-order exact per step).
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.5 * fjt::pi, axis).toRotationMatrix();
  CHECK((r.force - rot * r0.force).norm() < 1e-2 * r0.force.norm());
  CHECK((r.moment_c - rot * r0.moment_c).norm() < 1e-2 * r0.moment_c.norm());
}

TEST_CASE("twist is resisted by element shear forces at the centroids") {
  // M_t = -k_s theta_t sum_e A_e rho_e^2 with rho_e from theory §3.2; zero if N_alpha = 1.
  auto check_twist = [](auto law_tag) {
    using law = decltype(law_tag);
    auto p = fjt::params<law>();
    auto k = fjt::kin<3>();
    const auto s = law::initial(p, k);
    const double tw = 1e-4;
    k.spin2 = Eigen::Vector3d(tw / k.dt, 0.0, 0.0);
    const auto r = law::evaluate(p, s, k);
    double sum = 0.0;
    const double dth = 2.0 * fjt::pi / law::nalpha;
    for (int i = 1; i <= law::nr; ++i) {
      const double ri = i * k.radius / law::nr, rim = (i - 1) * k.radius / law::nr;
      const double ae = 0.5 * dth * (ri * ri - rim * rim);
      const double rho = (2.0 / 3.0) * (ri * ri * ri - rim * rim * rim) / (ri * ri - rim * rim) *
                         (law::nalpha == 1 ? 0.0 : std::sin(dth / 2.0) / (dth / 2.0));
      sum += law::nalpha * ae * rho * rho;
    }
    const double expect = -p.ks * tw * sum;
    if (law::nalpha == 1) {
      CHECK(std::fabs(r.moment_c.dot(k.normal)) < 1e-20);
    } else {
      CHECK(rel(r.moment_c.dot(k.normal), expect) < 1e-12);
    }
    CHECK(r.force.norm() < 1e-9 * p.ks * tw * k.radius * fjt::area_of<3>(k.radius));
    CHECK(rel(r.next.theta_t, tw) < 1e-15);
  };
  check_twist(flat_joint_model<3, 1, 3, no_rpt>{});
  check_twist(flat_joint_model<3, 2, 4, no_rpt>{});
  check_twist(flat_joint_model<3, 3, 6, no_rpt>{});
  check_twist(flat_joint_model<3, 2, 1, no_rpt>{});
}
