// The conformance suite of the host contract (core/host_contract.hpp), instantiated over
// every law: the LM and the flat joint, 2D and 3D, with and without RPT. The expectations
// are physics (Newton's third law, frame indifference, no load no creep) and the contract's
// own rules (raw storage round trip, i/j swap involution, validation by name, the friction
// override, bonds installed with the host's values).
#include <doctest/doctest.h>

#include "law_fixtures.hpp"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace rptdem;
using conformance::fixture;
using conformance::kin_source;

namespace {

// The contract can fail: a law without host_traits, and one whose traits lack swap.
struct law_without_traits : linear_model<2> {};
struct law_without_swap : linear_model<2> {};
}  // namespace

template <>
struct rptdem::host_traits<law_without_swap> {
  using law = linear_model<2>;
  static step_stiffness stiffness(const law::params&, const law::kinematics&) { return {}; }
  static constexpr bool outlives_neighbours = false;
  static bool keep_alive(const law::result&) { return false; }
  static bond_breaks breaks(const law::result&) { return {}; }
  static bond_counts bonds(const law::state&) { return {}; }
  static constexpr bool skips_when_open = false;
  static double open_gap(const law::params&) { return 0.0; }
  static constexpr int doubles = 7;
  static void pack(const law::state&, double*) {}
  static law::state unpack(const double*) { return {}; }
  static double friction(const law::params&) { return 0.0; }
  static law::params with_friction(law::params p, double) { return p; }
  static law::state with_friction(law::state s, double) { return s; }
};

static_assert(ContactLaw<law_without_traits> && !HostLaw<law_without_traits>);
static_assert(ContactLaw<law_without_swap> && !HostLaw<law_without_swap>);

#define RPTDEM_CONFORMANCE_LAWS                                                         \
  linear_model<2>, linear_model<2, no_rpt>, linear_model<3>, linear_model<3, no_rpt>,    \
      flat_joint_model<2, 2>, flat_joint_model<2, 2, 1, no_rpt>, flat_joint_model<3, 1, 3>, \
      flat_joint_model<3, 1, 3, no_rpt>

static_assert(HostLaw<linear_model<2>> && HostLaw<linear_model<2, no_rpt>>);
static_assert(HostLaw<linear_model<3>> && HostLaw<linear_model<3, no_rpt>>);
static_assert(HostLaw<flat_joint_model<2, 2>> && HostLaw<flat_joint_model<2, 2, 1, no_rpt>>);
static_assert(HostLaw<flat_joint_model<3, 1, 3>> && HostLaw<flat_joint_model<3, 1, 3, no_rpt>>);
// The flat joint installs bonds, the LM does not.
static_assert(BondingLaw<flat_joint_model<2, 2>> && BondingLaw<flat_joint_model<3, 1, 3, no_rpt>>);
static_assert(!BondingLaw<linear_model<2>> && !BondingLaw<linear_model<3, no_rpt>>);

namespace {

template <class Law>
std::vector<double> packed_state(const typename Law::state& s) {
  std::vector<double> v(static_cast<std::size_t>(host_traits<Law>::doubles));
  host_traits<Law>::pack(s, v.data());
  return v;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

template <int D>
double moment_diff(const angular<D>& a, const angular<D>& b) {
  if constexpr (D == 2) return std::fabs(a - b);
  else return (a - b).norm();
}

// A state with history: a bonded (or fresh) contact loaded by `steps` random steps.
template <class Law>
typename Law::state loaded_state(const typename Law::params& p, kin_source<Law::dim>& src,
                                 int steps) {
  auto s = Law::initial(p, src.next());
  for (int i = 0; i < steps; ++i) s = Law::evaluate(p, s, src.next()).next;
  return s;
}

}  // namespace

TEST_CASE_TEMPLATE("conformance: the i/j swap gives the opposite force and swapped moments",
                   Law, RPTDEM_CONFORMANCE_LAWS) {
  constexpr int D = Law::dim;
  using traits = host_traits<Law>;
  const auto p = fixture<Law>::params();
  const double fscale = fixture<Law>::force_scale(p), mscale = fscale * 1e-3;
  kin_source<D> src(11);
  auto s = Law::initial(p, src.next());
  int loaded = 0;
  for (int step = 0; step < 60; ++step) {
    const auto k = src.next();
    const auto r1 = Law::evaluate(p, s, k);
    const auto r2 = Law::evaluate(p, traits::swap(s), swapped(k));
    loaded += r1.force.norm() > 1e-2 * fscale ? 1 : 0;
    CHECK((r1.force + r2.force).norm() <= 1e-12 * fscale);
    CHECK(moment_diff<D>(r1.moment1, r2.moment2) <= 1e-12 * mscale);
    CHECK(moment_diff<D>(r1.moment2, r2.moment1) <= 1e-12 * mscale);
    // The swapped contact's next state is the swap of the next state.
    const auto a = packed_state<Law>(r1.next), b = packed_state<Law>(traits::swap(r2.next));
    for (std::size_t i = 0; i < a.size(); ++i)
      CHECK(std::fabs(a[i] - b[i]) <= 1e-12 * (std::fabs(a[i]) + fscale));
    s = r1.next;
  }
  CHECK(loaded > 20);  // the contact carried load, so the checks bind
}

TEST_CASE_TEMPLATE("conformance: a rigid rotation leaves |F_n| and |F_s| unchanged (3D)", Law,
                   RPTDEM_CONFORMANCE_LAWS) {
  if constexpr (Law::dim == 3) {
    const auto p = fixture<Law>::params();
    const double fscale = fixture<Law>::force_scale(p);
    for (int axis = 0; axis < 4; ++axis) {
      const Eigen::Vector3d ax = axis < 3 ? Eigen::Vector3d::Unit(axis)
                                          : Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
      const Eigen::Matrix3d q = Eigen::AngleAxisd(0.7 + axis, ax).toRotationMatrix();
      kin_source<3> src(21 + static_cast<std::uint64_t>(axis));
      auto s = Law::initial(p, src.next());
      auto t = fixture<Law>::rotate(s, q);
      int sheared = 0;
      for (int step = 0; step < 40; ++step) {
        const auto k = src.next();
        auto kq = k;
        kq.normal = q * k.normal;
        kq.point = q * k.point;
        kq.branch1 = q * k.branch1;
        kq.branch2 = q * k.branch2;
        kq.velocity = q * k.velocity;
        kq.spin1 = q * k.spin1;
        kq.spin2 = q * k.spin2;
        const auto r = Law::evaluate(p, s, k);
        const auto rq = Law::evaluate(p, t, kq);
        const double fn = r.force.dot(k.normal), fnq = rq.force.dot(kq.normal);
        const double fs = (r.force - fn * k.normal).norm();
        const double fsq = (rq.force - fnq * kq.normal).norm();
        CHECK(std::fabs(std::fabs(fn) - std::fabs(fnq)) <= 1e-12 * fscale);
        CHECK(std::fabs(fs - fsq) <= 1e-12 * fscale);
        CHECK((q * r.force - rq.force).norm() <= 1e-12 * fscale);  // the force rotates with it
        sheared += fs > 1e-3 * fscale ? 1 : 0;
        s = r.next;
        t = rq.next;
      }
      CHECK(sheared > 10);  // shear history was carried, so the rotation of it is tested
    }
  }
}

TEST_CASE_TEMPLATE("conformance: zero load gives zero force and no creep", Law,
                   RPTDEM_CONFORMANCE_LAWS) {
  constexpr int D = Law::dim;
  const auto p = fixture<Law>::params();
  contact_kinematics<D> k;  // touching (gap 0), at rest, RPT much faster than DEM
  k.radius = 1e-3;
  k.length = 2e-3;
  k.mass = 1e-5;
  k.branch1 = 1e-3 * k.normal;
  k.branch2 = -1e-3 * k.normal;
  k.dt = 1e-7;
  k.kappa = 1e6;
  auto s = Law::initial(p, k);
  for (int step = 0; step < 20; ++step) {
    const auto r = Law::evaluate(p, s, k);
    CHECK(r.force.norm() == 0.0);
    CHECK(moment_diff<D>(r.moment1, zero_spin<D>()) == 0.0);
    CHECK(moment_diff<D>(r.moment2, zero_spin<D>()) == 0.0);
    CHECK(r.energy.creep == 0.0);
    CHECK_FALSE(has(r.events, contact_event::crept));
    CHECK(r.next.creep_slip == 0.0);
    s = r.next;
  }
}

TEST_CASE_TEMPLATE("conformance: raw storage round trip and the swap involution", Law,
                   RPTDEM_CONFORMANCE_LAWS) {
  using traits = host_traits<Law>;
  CHECK(traits::doubles == fixture<Law>::raw_doubles);  // the LAMMPS history layout
  const auto p = fixture<Law>::params();
  kin_source<Law::dim> src(31);
  for (int steps : {0, 5, 40}) {
    const auto s = loaded_state<Law>(p, src, steps);
    const auto a = packed_state<Law>(s);
    const auto back = traits::unpack(a.data());
    CHECK(same_bits(packed_state<Law>(back), a));
    CHECK(same_bits(packed_state<Law>(traits::swap(traits::swap(s))), a));
    const auto k = src.next();  // the unpacked state evaluates exactly as the original
    const auto r1 = Law::evaluate(p, s, k), r2 = Law::evaluate(p, back, k);
    CHECK(std::memcmp(r1.force.data(), r2.force.data(), sizeof(double) * Law::dim) == 0);
  }
}

TEST_CASE_TEMPLATE("conformance: validation rejects a bad parameter by name", Law,
                   RPTDEM_CONFORMANCE_LAWS) {
  const auto good = fixture<Law>::params();
  CHECK_NOTHROW(good.validate());
  for (const auto& [spoil, name] : fixture<Law>::bad()) {
    auto p = good;
    spoil(p);
    try {
      p.validate();
      FAIL("validate accepted a bad " << name);
    } catch (const parameter_error& e) {
      CHECK(e.name() == name);
    }
  }
}

TEST_CASE_TEMPLATE("conformance: the contract's stiffness and skip rule are consistent", Law,
                   RPTDEM_CONFORMANCE_LAWS) {
  using traits = host_traits<Law>;
  const auto p = fixture<Law>::params();
  kin_source<Law::dim> src(41);
  const auto k = src.next();
  const step_stiffness st = traits::stiffness(p, k);
  CHECK(st.kn > 0.0);
  CHECK(st.ks > 0.0);
  CHECK(st.krot >= 0.0);
  if constexpr (traits::skips_when_open) {
    // Beyond open_gap a fresh contact carries nothing and keeps its state: skipping is exact.
    auto ko = k;
    ko.gap = traits::open_gap(p) + 1e-9;
    const auto s = Law::initial(p, ko);
    const auto r = Law::evaluate(p, s, ko);
    CHECK(r.force.norm() == 0.0);
    CHECK(same_bits(packed_state<Law>(r.next), packed_state<Law>(s)));
  }
  const auto s0 = Law::initial(p, k);
  const bond_counts b = traits::bonds(s0);
  CHECK(b.now <= b.installed);
}

TEST_CASE_TEMPLATE("conformance: a friction override is the law's own state at that friction",
                   Law, RPTDEM_CONFORMANCE_LAWS) {
  using traits = host_traits<Law>;
  const auto p = fixture<Law>::params();
  const double mu = traits::friction(p);
  REQUIRE(mu > 0.0);
  const auto p0 = traits::with_friction(p, 0.0);
  CHECK(traits::friction(p0) == 0.0);
  CHECK_NOTHROW(p0.validate());
  CHECK(traits::friction(traits::with_friction(p0, mu)) == mu);
  // A contact made frictionless, then given the friction back, is the contact the law makes
  // with that friction: what a host packing frictionless relies on.
  kin_source<Law::dim> src(51);
  const auto k = src.next();
  const auto s = traits::with_friction(Law::initial(p0, k), mu);
  CHECK(same_bits(packed_state<Law>(s), packed_state<Law>(Law::initial(p, k))));
}

TEST_CASE_TEMPLATE("conformance: a bond starts as installed and carries the force it is given",
                   Law, RPTDEM_CONFORMANCE_LAWS) {
  if constexpr (BondingLaw<Law>) {
    constexpr int D = Law::dim;
    using traits = host_traits<Law>;
    const auto p = fixture<Law>::params();
    kin_source<D> src(61);
    auto k = src.next();
    k.gap = -2e-7;  // closed, at rest, no time passing: nothing may change the carried force
    k.velocity.setZero();
    k.spin1 = zero_spin<D>();
    k.spin2 = zero_spin<D>();
    k.dt = 0.0;
    const bond_install<D> mean = traits::bond_defaults(p);
    CHECK(mean.kind == bond_kind::bonded);
    CHECK(same_bits(packed_state<Law>(traits::bond(p, k, mean)),
                    packed_state<Law>(Law::initial(p, k))));
    const double fscale = fixture<Law>::force_scale(p);
    vec<D> tangent = vec<D>::Zero();
    tangent[1] = 1.0;
    tangent -= tangent.dot(k.normal) * k.normal;
    tangent.normalize();
    for (bond_kind kind : {bond_kind::bonded, bond_kind::slit}) {
      bond_install<D> b = mean;
      b.kind = kind;
      b.tensile_strength = 0.5 * mean.tensile_strength;
      b.force = fscale * (k.normal + 0.1 * tangent);  // compression, shear below any cap
      const auto s = traits::bond(p, k, b);
      const bond_counts n = traits::bonds(s);
      CHECK(n.now == n.installed);
      CHECK((n.installed > 0) == (kind == bond_kind::bonded));
      const auto r = Law::evaluate(p, s, k);
      CHECK((r.force - b.force).norm() <= 1e-9 * fscale);
    }
    bond_install<D> open = mean;
    open.kind = bond_kind::gapped;
    CHECK(traits::bonds(traits::bond(p, k, open)).installed == 0);
    open.kind = static_cast<bond_kind>(7);  // not a kind: rejected by name
    CHECK_THROWS_AS(traits::bond(p, k, open), parameter_error);
  }
}
