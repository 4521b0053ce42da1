// Linear Model (theory §2) against analytic results and invariants.
#include <doctest/doctest.h>

#include "rptdem/contact/linear.hpp"
#include "rptdem/core/concepts.hpp"
#include "rptdem/core/kinematics_builders.hpp"
#include "rptdem/kinetics/presets.hpp"

#include <cmath>
#include <random>

using namespace rptdem;

static_assert(ContactLaw<linear_model<2>>);
static_assert(ContactLaw<linear_model<3>>);
static_assert(ContactLaw<linear_model<3, rpt<exp_law>>>);
static_assert(ContactLaw<linear_model<2, no_rpt>>);

namespace {

template <int Dim, class K = rpt<>>
typename linear_model<Dim, K>::params lm_params(double mu = 0.5) {
  typename linear_model<Dim, K>::params p;
  p.kn = 4e10;
  p.ks = 2e10;
  p.mu = mu;
  if constexpr (K::enabled) p.rpt = presets::slate();
  return p;
}

template <int Dim>
ball<Dim> make_ball(const vec<Dim>& x, double r) {
  ball<Dim> b;
  b.position = x;
  b.radius = r;
  b.mass = 1e-3;
  return b;
}

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

}  // namespace

TEST_CASE_TEMPLATE("normal force equals kn times overlap, no tension", V,
                   std::integral_constant<int, 2>, std::integral_constant<int, 3>) {
  constexpr int D = V::value;
  using law = linear_model<D, no_rpt>;
  auto p = lm_params<D, no_rpt>();
  for (double overlap : {1e-9, 1e-6, 3e-5}) {
    vec<D> x2 = vec<D>::Zero();
    x2[0] = 2e-3 - overlap;
    const auto k = ball_ball<D>(make_ball<D>(vec<D>::Zero(), 1e-3), make_ball<D>(x2, 1e-3), 1e-8);
    const auto r = law::evaluate(p, law::initial(p, k), k);
    CHECK(rel(r.force.norm(), p.kn * overlap) < 1e-9);
    CHECK(r.force[0] > 0.0);  // pushes piece 2 away from piece 1
  }
  // Open contact: no force, flagged separated.
  vec<D> x2 = vec<D>::Zero();
  x2[0] = 2.1e-3;
  const auto k = ball_ball<D>(make_ball<D>(vec<D>::Zero(), 1e-3), make_ball<D>(x2, 1e-3), 1e-8);
  const auto r = law::evaluate(p, law::initial(p, k), k);
  CHECK(r.force.norm() == 0.0);
  CHECK(has(r.events, contact_event::separated));
  // Incremental mode integrates to the same force when loaded from first touch.
  auto pi = p;
  pi.mode = lin_mode::incremental;
  contact_kinematics<D> kk;
  kk.normal = vec<D>::UnitX();
  kk.dt = 1e-8;
  kk.radius = 1e-3;
  kk.length = 2e-3;
  auto s = law::initial(pi, kk);
  const double v = -1e-2;  // closing at 1 cm/s
  double gap = 0.0;
  for (int i = 0; i < 1000; ++i) {
    kk.velocity = v * kk.normal;
    gap += v * kk.dt;
    kk.gap = gap;
    s = law::evaluate(pi, s, kk).next;
  }
  CHECK(rel(s.fn, p.kn * (-gap)) < 1e-9);
}

TEST_CASE("deformability method: kn = A E*/L, ks = kn/kappa") {
  using law = linear_model<2, no_rpt>;
  law::params p;
  p.emod = 35e9;
  p.kratio = 2.0;
  p.mu = 0.6;
  p.validate();
  contact_kinematics<2> k;
  k.radius = 0.33e-3;
  k.length = 0.66e-3 + 0.4e-3;
  const auto st = law::stiffness(p, k);
  CHECK(rel(st.kn, 2.0 * 0.33e-3 * 1.0 * 35e9 / k.length) < 1e-14);
  CHECK(rel(st.ks, st.kn / 2.0) < 1e-14);
  contact_kinematics<3> k3;
  k3.radius = 1e-3;
  k3.length = 2e-3;
  linear_model<3, no_rpt>::params p3;
  p3.emod = 1e9;
  p3.kratio = 1.5;
  CHECK(rel(linear_model<3, no_rpt>::stiffness(p3, k3).kn, M_PI * 1e-6 * 1e9 / 2e-3) < 1e-14);
}

TEST_CASE_TEMPLATE("the Coulomb bound is never exceeded", V, std::integral_constant<int, 2>,
                   std::integral_constant<int, 3>) {
  constexpr int D = V::value;
  using law = linear_model<D>;
  auto p = lm_params<D>(0.45);
  std::mt19937_64 gen(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  contact_kinematics<D> k;
  k.normal = vec<D>::UnitX();
  k.dt = 1e-7;
  k.radius = 1e-3;
  k.length = 2e-3;
  k.gap = -1e-6;
  auto s = law::initial(p, k);
  int slips = 0;
  for (int i = 0; i < 20000; ++i) {
    vec<D> n;
    for (int d = 0; d < D; ++d) n[d] = u(gen);
    n = (k.normal + 0.05 * n).normalized();
    k.normal = n;
    k.gap = -1e-6 * (1.0 + 0.9 * u(gen));
    for (int d = 0; d < D; ++d) k.velocity[d] = 0.2 * u(gen);
    const auto r = law::evaluate(p, s, k);
    const double fn = r.force.dot(n);
    const double fs = (r.force - fn * n).norm();
    CHECK(fs <= p.mu * fn * (1.0 + 1e-12));
    if (has(r.events, contact_event::slipping)) ++slips;
    s = r.next;
  }
  CHECK(slips > 100);  // the test did drive the contact to its limit
}

TEST_CASE("rigid 90 degree rotation of a loaded pair keeps |Fn| and |Fs| (3D, any axis)") {
  using law = linear_model<3, no_rpt>;
  auto p = lm_params<3, no_rpt>(0.8);
  std::mt19937_64 gen(7);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    // A loaded pair: overlap plus a shear force built up by a sliding step.
    const Eigen::Vector3d c(0.1 * g(gen), 0.1 * g(gen), 0.1 * g(gen));
    Eigen::Vector3d n0(g(gen), g(gen), g(gen));
    n0.normalize();
    const double r = 1e-3, ov = 2e-6;
    auto b1 = make_ball<3>(c - (r - 0.5 * ov) * n0, r);
    auto b2 = make_ball<3>(c + (r - 0.5 * ov) * n0, r);
    Eigen::Vector3d vt(g(gen), g(gen), g(gen));
    b2.velocity = 0.1 * (vt - vt.dot(n0) * n0);
    const double dt = 1e-7;
    auto k0 = ball_ball<3>(b1, b2, dt);
    auto s = law::evaluate(p, law::initial(p, k0), k0).next;
    s = law::evaluate(p, s, k0).next;  // state with a shear force in place
    const auto ref = law::evaluate(p, s, ball_ball<3>(make_ball<3>(b1.position, r),
                                                      make_ball<3>(b2.position, r), dt));
    // Rigid rotation by 90 degrees in one step about an arbitrary axis through c.
    Eigen::Vector3d axis(g(gen), g(gen), g(gen));
    if (trial == 0) axis = n0;                              // pure twirl
    if (trial == 1) axis = n0.unitOrthogonal();             // pure tilt
    axis.normalize();
    const double theta = 0.5 * M_PI;
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(theta, axis).toRotationMatrix();
    const Eigen::Vector3d w = axis * (theta / dt);
    // The rotated contact: same gap, rotated normal and branches, both pieces spinning at
    // w, and the rigid-body velocity field, whose relative velocity at x_c is zero.
    auto r1 = make_ball<3>(c + rot * (b1.position - c), r);
    auto r2 = make_ball<3>(c + rot * (b2.position - c), r);
    r1.spin = w;
    r2.spin = w;
    r1.velocity = w.cross(r1.position - c);
    r2.velocity = w.cross(r2.position - c);
    const auto kr = ball_ball<3>(r1, r2, dt);
    CHECK(kr.velocity.norm() < 1e-9 * w.norm() * r);
    auto kq = k0;
    kq.normal = rot * k0.normal;
    kq.branch1 = rot * k0.branch1;
    kq.branch2 = rot * k0.branch2;
    kq.velocity.setZero();
    kq.spin1 = w;
    kq.spin2 = w;
    const auto after = law::evaluate(p, s, kq);
    const Eigen::Vector3d n1 = kq.normal;
    const double fn0 = ref.force.dot(k0.normal), fn1 = after.force.dot(n1);
    const double fs0 = (ref.force - fn0 * k0.normal).norm();
    const double fs1 = (after.force - fn1 * n1).norm();
    CHECK(fs0 > 0.0);
    CHECK(rel(fn1, fn0) < 1e-12);
    CHECK(rel(fs1, fs0) < 1e-12);
    if (trial < 2) CHECK((after.force - rot * ref.force).norm() < 1e-12 * ref.force.norm());
  }
}

TEST_CASE_TEMPLATE("swapping i and j gives equal and opposite forces", V,
                   std::integral_constant<int, 2>, std::integral_constant<int, 3>) {
  constexpr int D = V::value;
  using law = linear_model<D>;
  using traits = linear_state_traits<D>;
  auto p = lm_params<D>(0.6);
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    vec<D> x1, x2, v1, v2;
    for (int d = 0; d < D; ++d) {
      x1[d] = 1e-3 * u(gen);
      v1[d] = 0.1 * u(gen);
      v2[d] = 0.1 * u(gen);
    }
    vec<D> dir;
    for (int d = 0; d < D; ++d) dir[d] = u(gen);
    x2 = x1 + (1.9e-3 + 0.05e-3 * u(gen)) * dir.normalized();
    auto b1 = make_ball<D>(x1, 1e-3);
    auto b2 = make_ball<D>(x2, 0.95e-3);
    b1.velocity = v1;
    b2.velocity = v2;
    if constexpr (D == 2) {
      b1.spin = 30 * u(gen);
      b2.spin = 30 * u(gen);
    } else {
      b1.spin = Eigen::Vector3d(30 * u(gen), 30 * u(gen), 30 * u(gen));
      b2.spin = Eigen::Vector3d(30 * u(gen), 30 * u(gen), 30 * u(gen));
    }
    const auto k12 = ball_ball<D>(b1, b2, 1e-7);
    const auto k21 = ball_ball<D>(b2, b1, 1e-7);
    // Two steps so that the stored shear force matters.
    auto s12 = law::evaluate(p, law::initial(p, k12), k12).next;
    auto s21 = traits::swap(s12);
    const auto r12 = law::evaluate(p, s12, k12);
    const auto r21 = law::evaluate(p, s21, k21);
    const double scale = r12.force.norm() + 1e-30;
    CHECK((r12.force + r21.force).norm() <= 1e-12 * scale);
    if constexpr (D == 2) {
      CHECK(std::fabs(r12.moment1 - r21.moment2) <= 1e-12 * scale * 1e-3);
      CHECK(std::fabs(r12.moment2 - r21.moment1) <= 1e-12 * scale * 1e-3);
    } else {
      CHECK((r12.moment1 - r21.moment2).norm() <= 1e-12 * scale * 1e-3);
    }
    // swapped(k) is the same contact as building it with the balls exchanged.
    const auto ks = swapped(k12);
    CHECK((ks.normal - k21.normal).norm() < 1e-12);
    CHECK((ks.velocity - k21.velocity).norm() < 1e-9 * (k21.velocity.norm() + 1e-30));
  }
}

TEST_CASE_TEMPLATE("an undamped load-unload cycle creates no energy", V,
                   std::integral_constant<int, 2>, std::integral_constant<int, 3>) {
  constexpr int D = V::value;
  using law = linear_model<D, no_rpt>;
  auto p = lm_params<D, no_rpt>(0.3);
  contact_kinematics<D> k;
  k.normal = vec<D>::UnitX();
  k.dt = 1e-6;
  k.radius = 1e-3;
  k.length = 2e-3;
  auto s = law::initial(p, k);
  vec<D> shear_dir = vec<D>::Zero();
  shear_dir[1] = 1.0;
  double work = 0.0, slip = 0.0, gap = 0.0;
  vec<D> f_prev = vec<D>::Zero();
  const int n = 4000;
  for (int i = 0; i < 4 * n; ++i) {
    // load normal and shear, shear back and forth past the Coulomb limit, unload
    const int phase = i / n;
    const double vn = phase == 0 ? -1e-3 : (phase == 3 ? 1e-3 : 0.0);
    const double vs = phase == 1 ? 1.5e-3 : (phase == 2 ? -2.0e-3 : (phase == 3 ? 0.5e-3 : 0.0));
    k.velocity = vn * k.normal + vs * shear_dir;
    gap += vn * k.dt;
    k.gap = gap;
    const auto r = law::evaluate(p, s, k);
    // Work done on the contact by the pieces: -F_on_2 . d(delta), trapezoidal.
    work += -0.5 * (f_prev + r.force).dot(k.velocity * k.dt);
    slip += r.energy.slip;
    f_prev = r.force;
    s = r.next;
  }
  CHECK(std::fabs(gap) < 1e-15);
  CHECK(0.5 * s.fn * s.fn / p.kn < 1e-9 * slip);
  // After the cycle no energy is stored: all work went into slip; none was created.
  CHECK(slip > 0.0);
  CHECK(work >= -1e-12 * slip);
  CHECK(rel(work, slip) < 2e-3);
  // A purely elastic cycle (no slip) returns exactly what it took.
  auto pe = p;
  pe.mu = 10.0;
  auto se = law::initial(pe, k);
  double we = 0.0, ge = 0.0;
  f_prev.setZero();
  for (int i = 0; i < 2 * n; ++i) {
    const double vn = i < n ? -1e-3 : 1e-3;
    const double vs = i < n ? 1e-3 : -1e-3;
    k.velocity = vn * k.normal + vs * shear_dir;
    ge += vn * k.dt;
    k.gap = ge;
    const auto r = law::evaluate(pe, se, k);
    we += -0.5 * (f_prev + r.force).dot(k.velocity * k.dt);
    f_prev = r.force;
    se = r.next;
  }
  const double peak = 0.5 * p.kn * std::pow(n * 1e-9, 2);
  CHECK(std::fabs(we) < 1e-9 * peak);
}

TEST_CASE("RPT creep slip at fixed m equals alpha sinh(beta m) dt") {
  using law = linear_model<2>;
  auto p = lm_params<2>(0.6);
  contact_kinematics<2> k;
  k.normal = vec<2>::UnitX();
  k.dt = 1e-7;
  k.radius = 1e-3;
  k.length = 2e-3;
  const double fn = 3.3e4;
  k.gap = -fn / p.kn;
  for (double m : {0.2, 0.4, 0.55}) {
    // A step short enough that the rate is constant over it (C cosh(beta m) = 1e-8).
    k.dt = 1e-8 * fn / (p.rpt.beta * p.ks * p.rpt.alpha * std::cosh(p.rpt.beta * m));
    auto s = law::initial(p, k);
    s.fs = m * fn;
    const auto r = law::evaluate(p, s, k);
    const double slip = r.next.creep_slip - s.creep_slip;
    CHECK(rel(slip, p.rpt.alpha * std::sinh(p.rpt.beta * m) * k.dt) < 1e-6);
    CHECK(has(r.events, contact_event::crept));
    CHECK(rel(r.energy.creep, m * fn * slip) < 1e-6);  // F_s times the creep slip
    // Relaxation only: the direction is kept.
    CHECK(r.next.fs > 0.0);
    CHECK(r.next.fs < m * fn);
  }
  // Held for a long time at fixed displacement, the contact follows the closed form.
  auto s = law::initial(p, k);
  s.fs = 0.6 * fn;
  for (int i = 0; i < 1000; ++i) {
    k.dt = 1e-3;
    s = law::evaluate(p, s, k).next;
  }
  const double c = p.rpt.beta * p.ks * p.rpt.alpha * 1.0 / fn;
  const double m_ref = 2.0 / p.rpt.beta * std::atanh(std::tanh(0.5 * p.rpt.beta * 0.6) * std::exp(-c));
  CHECK(rel(s.fs / fn, m_ref) < 1e-10);
}

TEST_CASE("dashpots: modes 0-3") {
  using law = linear_model<2, no_rpt>;
  auto p = lm_params<2, no_rpt>(0.1);
  p.beta_n = 0.3;
  p.beta_s = 0.2;
  contact_kinematics<2> k;
  k.normal = vec<2>::UnitX();
  k.dt = 1e-7;
  k.radius = 1e-3;
  k.length = 2e-3;
  k.mass = 5e-4;
  k.gap = -1e-9;
  k.velocity = vec<2>(2.0, 5.0);  // opening fast and sliding
  auto s = law::initial(p, k);
  const double fn = p.kn * 1e-9;
  const double fnd = -2 * 0.3 * std::sqrt(k.mass * p.kn) * 2.0;
  CHECK(fn + fnd < 0.0);  // the case where the modes differ
  p.dp_mode = dashpot_mode::full;
  auto r = law::evaluate(p, s, k);
  CHECK(rel(r.fn_dashpot, fnd) < 1e-12);
  CHECK(r.energy.dashpot > 0.0);
  p.dp_mode = dashpot_mode::no_tension;
  r = law::evaluate(p, s, k);
  CHECK(r.force.dot(k.normal) == doctest::Approx(0.0).scale(fn));
  p.dp_mode = dashpot_mode::slip_cut;
  r = law::evaluate(p, s, k);
  CHECK(has(r.events, contact_event::slipping));
  const double ft = r.force.dot(tangent2(k.normal));
  CHECK(std::fabs(ft) == doctest::Approx(p.mu * fn));  // spring only, capped
  p.dp_mode = dashpot_mode::both;
  r = law::evaluate(p, s, k);
  CHECK(r.force.dot(k.normal) == doctest::Approx(0.0).scale(fn));
}

TEST_CASE("state traits: pack/unpack round trip and trivially copyable state") {
  static_assert(std::is_trivially_copyable_v<linear_state<3>>);
  linear_state<3> s;
  s.fn = 1.5;
  s.fs = {1.0, -2.0, 3.0};
  s.normal = {0.0, 0.6, 0.8};
  s.mu_c = 0.4;
  s.creep_slip = 1e-9;
  s.sliding = true;
  double buf[linear_state_traits<3>::doubles];
  linear_state_traits<3>::pack(s, buf);
  const auto t = linear_state_traits<3>::unpack(buf);
  CHECK(t.fn == s.fn);
  CHECK(t.fs == s.fs);
  CHECK(t.normal == s.normal);
  CHECK(t.mu_c == s.mu_c);
  CHECK(t.creep_slip == s.creep_slip);
  CHECK(t.sliding);
}

TEST_CASE("no NaN or infinity: F_n = 1e-300, huge m, dt = 1e5 s") {
  using law = linear_model<3>;
  auto p = lm_params<3>(0.6);
  contact_kinematics<3> k;
  k.normal = Eigen::Vector3d::UnitZ();
  k.radius = 1e-3;
  k.length = 2e-3;
  for (double gap : {-1e-300 / 4e10, -1e-310, -1e-6}) {
    for (double dt : {1e-9, 1e5}) {
      k.gap = gap;
      k.dt = dt;
      auto s = law::initial(p, k);
      s.fs = {1e6, 0.0, 0.0};  // m = |F_s|/F_n up to 1e306 before the cap
      k.velocity = Eigen::Vector3d(1.0, 0.0, 0.0);
      const auto r = law::evaluate(p, s, k);
      CHECK(r.force.allFinite());
      CHECK(std::isfinite(r.energy.slip));
      CHECK(std::isfinite(r.energy.creep));
      CHECK(std::isfinite(r.energy.strain));
      CHECK(std::isfinite(r.next.creep_slip));
    }
  }
}

// kappa reaches the law through the kinematics (theory §1.6.5): (kappa, alpha) and
// (1, kappa alpha) give the same history to round-off, and kappa = 0 is a step without RPT.
TEST_CASE_TEMPLATE("the kinematics' kappa is the RPT clock of the step", V,
                   std::integral_constant<int, 2>, std::integral_constant<int, 3>) {
  constexpr int D = V::value;
  using law = linear_model<D>;
  const double kappa = 7200.0;
  auto pa = lm_params<D>(0.6);
  auto pb = pa;
  pb.rpt.alpha = pa.rpt.alpha * kappa;
  contact_kinematics<D> k;
  k.normal = vec<D>::UnitX();
  k.gap = -1e-6;  // F_n = kn 1e-6 = 4e4 N
  k.radius = 1e-3;
  k.length = 2e-3;
  k.dt = 1e-7;
  k.velocity = vec<D>::Zero();
  k.velocity[1] = 1e-2;  // shear loading, at the Coulomb limit after 1,200 steps
  auto ka = k, kb = k, k0 = k;
  ka.kappa = kappa;
  kb.kappa = 1.0;
  k0.kappa = 0.0;
  CHECK(ka.dt_rpt() == kappa * k.dt);
  auto sa = law::initial(pa, k), sb = sa, s0 = sa;
  double creep0 = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const auto ra = law::evaluate(pa, sa, ka);
    const auto rb = law::evaluate(pb, sb, kb);
    const auto r0 = law::evaluate(pa, s0, k0);
    CHECK(ra.force == rb.force);
    CHECK(ra.energy.creep == rb.energy.creep);
    CHECK_FALSE(has(r0.events, contact_event::crept));
    creep0 += r0.energy.creep;
    sa = ra.next;
    sb = rb.next;
    s0 = r0.next;
  }
  CHECK(sa.creep_slip > 0.0);  // the RPT steps crept ...
  CHECK(sa.creep_slip == sb.creep_slip);
  CHECK(s0.creep_slip == 0.0);  // ... the steps without RPT did not
  CHECK(creep0 == 0.0);
}
