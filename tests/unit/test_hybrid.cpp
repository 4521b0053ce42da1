// Hybrid dispatch and state storage (theory §4; docs/hybrid.md): dispatching through a model
// id must be bit-identical to calling the law directly, for every law of the set, through
// the tagged record, the dispatch callback and the per-law pools; bad ids are errors.
#include <doctest/doctest.h>

#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/contact/linear.hpp"
#include "rptdem/contact/material.hpp"
#include "rptdem/core/concepts.hpp"
#include "rptdem/core/kinematics_builders.hpp"
#include "rptdem/hybrid/assignment.hpp"
#include "rptdem/hybrid/hybrid.hpp"
#include "rptdem/hybrid/pair_hash.hpp"
#include "rptdem/kinetics/presets.hpp"

#include <cstdint>
#include <cstring>
#include <set>
#include <tuple>
#include <type_traits>
#include <vector>

using namespace rptdem;

namespace {

// Three distinguishable 2D "laws": LM with sinh RPT (sped up so creep shows within a few
// steps), LM without creep but with dashpots and the deformability method, LM with the
// exp law and the friction ratchet (variant C).
using lm_sinh2 = linear_model<2>;
using lm_plain2 = linear_model<2, no_rpt>;
using lm_exp2 = linear_model<2, rpt<exp_law>>;
using hyb2 = hybrid<lm_sinh2, lm_plain2, lm_exp2>;
using lm_sinh3 = linear_model<3>;
using lm_plain3 = linear_model<3, no_rpt>;
using hyb3 = hybrid<lm_sinh3, lm_plain3>;

static_assert(hyb2::count == 3);
static_assert(hyb3::count == 2);
static_assert(hyb2::dim == 2 && hyb3::dim == 3);
static_assert(std::is_same_v<hyb2::law<0>, lm_sinh2>);
static_assert(std::is_same_v<hyb2::law<2>, lm_exp2>);
static_assert(std::is_same_v<hyb2::model_id, std::uint8_t>);
static_assert(std::is_same_v<hyb2::params,
                             std::tuple<lm_sinh2::params, lm_plain2::params, lm_exp2::params>>);
static_assert(std::is_trivially_copyable_v<hyb2::state>);
static_assert(std::is_trivially_copyable_v<hyb3::state>);
static_assert(std::is_trivially_copyable_v<contact_handle>);
static_assert(sizeof(hyb3::state::bytes) >= sizeof(lm_sinh3::state));
static_assert(HybridMember<lm_sinh2> && HybridMember<lm_plain3>);

template <int D, class K>
typename linear_model<D, K>::params lm_params(double mu) {
  typename linear_model<D, K>::params p;
  p.kn = 4e10;
  p.ks = 2e10;
  p.mu = mu;
  if constexpr (K::enabled) {
    p.rpt = presets::slate();  // with kappa = 1e3 in the kinematics, creep shows per step
  }
  return p;
}

hyb2::params params2() {
  auto a = lm_params<2, rpt<>>(0.6);
  auto b = lm_params<2, no_rpt>(0.5);
  b.emod = 2e10;
  b.kratio = 2.0;
  b.beta_n = 0.2;
  b.beta_s = 0.1;
  b.dp_mode = dashpot_mode::both;
  auto c = lm_params<2, rpt<exp_law>>(0.7);
  c.rpt.variant = coupling::friction_ratchet;
  return {a, b, c};
}

hyb3::params params3() {
  auto b = lm_params<3, no_rpt>(0.4);
  b.beta_n = 0.1;
  return {lm_params<3, rpt<>>(0.6), b};
}

// The hybrids of the paper: LM + FJCM, 2D (N_r = 2) and 3D (N_r = 1, N_alpha = 3).
using fj2 = flat_joint_model<2, 2>;
using fj3 = flat_joint_model<3, 1, 3>;
using lmfj2 = hybrid<lm_sinh2, fj2>;
using lmfj3 = hybrid<lm_sinh3, fj3>;
static_assert(HybridMember<fj2> && HybridMember<fj3>);
static_assert(std::is_trivially_copyable_v<lmfj2::state>);
static_assert(sizeof(lmfj2::state::bytes) == sizeof(fj2::state));  // the larger state

// Strengths such that bonded elements survive some steps of the random kinematics below and
// then break in tension or shear; unbonded elements then slide and creep (mu in RPT range).
template <class FJ>
typename FJ::params fj_params() {
  typename FJ::params p;
  set_material(p, {.emod = 2e10, .kratio = 2.0, .sigma_c = 2e7, .coh = 4e7, .phi_deg = 30.0,
                   .mu = 0.6});
  p.rpt = presets::slate();
  return p;
}

lmfj2::params params_lmfj2() { return {lm_params<2, rpt<>>(0.6), fj_params<fj2>()}; }
lmfj3::params params_lmfj3() { return {lm_params<3, rpt<>>(0.6), fj_params<fj3>()}; }

// Random but physical kinematics of two balls: overlaps up to 2 um (some open contacts),
// velocities up to 1 m/s, spins up to 50 rad/s, random normals (3D: shear rotation).
template <int D>
struct kin_source {
  splitmix64 g;
  explicit kin_source(std::uint64_t seed) : g(seed) {}
  double u(double lo, double hi) { return lo + (hi - lo) * unit_interval(g()); }
  vec<D> random_vec(double a) {
    vec<D> v;
    for (int i = 0; i < D; ++i) v[i] = u(-a, a);
    return v;
  }
  vec<D> unit() {
    for (;;) {
      const vec<D> v = random_vec(1.0);
      const double n = v.norm();
      if (n > 0.1 && n <= 1.0) return v / n;
    }
  }
  angular<D> spin() {
    if constexpr (D == 2) {
      return u(-50.0, 50.0);
    } else {
      return Eigen::Vector3d(u(-50, 50), u(-50, 50), u(-50, 50));
    }
  }
  contact_kinematics<D> next() {
    ball<D> b1, b2;
    b1.radius = u(0.8e-3, 1.2e-3);
    b2.radius = u(0.8e-3, 1.2e-3);
    b1.mass = u(1e-6, 1e-5);
    b2.mass = u(1e-6, 1e-5);
    b1.position = random_vec(1e-2);
    b2.position = b1.position + (b1.radius + b2.radius + u(-2e-6, 2e-7)) * unit();
    b1.velocity = random_vec(1.0);
    b2.velocity = random_vec(1.0);
    b1.spin = spin();
    b2.spin = spin();
    auto k = ball_ball<D>(b1, b2, 1e-6, u(0.0, 1.0));
    k.kappa = 1e3;  // RPT sped up so relaxation is visible per step
    return k;
  }
};

template <int D>
bool same_state(const linear_state<D>& a, const linear_state<D>& b) {
  return a.fn == b.fn && a.fs == b.fs && a.normal == b.normal && a.mu_c == b.mu_c &&
         a.creep_slip == b.creep_slip && a.sliding == b.sliding;
}

template <int D>
bool same_element(const fj_element_state<D>& a, const fj_element_state<D>& b) {
  return a.fs == b.fs && a.fn == b.fn && a.mu_c == b.mu_c && a.bonded == b.bonded &&
         a.mode == b.mode && a.sliding == b.sliding && a.residual == b.residual;
}

template <int D, int Ne>
bool same_state(const flat_joint_state<D, Ne>& a, const flat_joint_state<D, Ne>& b) {
  for (std::size_t e = 0; e < a.elem.size(); ++e) {
    if (!same_element(a.elem[e], b.elem[e])) return false;
  }
  return a.normal == b.normal && a.s_axis == b.s_axis && a.radius == b.radius &&
         a.gap_ref == b.gap_ref && a.theta_b == b.theta_b && a.theta_t == b.theta_t &&
         a.sigma_c == b.sigma_c && a.coh == b.coh && a.creep_slip == b.creep_slip &&
         a.type == b.type;
}

bool same_energy(const contact_energy& a, const contact_energy& b) {
  return a.strain == b.strain && a.slip == b.slip && a.creep == b.creep && a.dashpot == b.dashpot;
}

// A law's own result against the hybrid's common result of law I.
template <class H, std::size_t I>
bool same_result(const typename H::template law_result<I>& d, const typename H::result& h) {
  return h.next.model == I && d.force == h.force && d.moment1 == h.moment1 &&
         d.moment2 == h.moment2 && same_energy(d.energy, h.energy) && d.events == h.events &&
         same_state(d.next, h.next.template get<I>());
}

// Two common results of the same hybrid.
template <class H>
bool same_common(const typename H::result& a, const typename H::result& b) {
  if (a.next.model != b.next.model) return false;
  const bool next_equal = H::dispatch(a.next.model, [&](auto I) {
    constexpr std::size_t i = decltype(I)::value;
    return same_state(a.next.template get<i>(), b.next.template get<i>());
  });
  return next_equal && a.force == b.force && a.moment1 == b.moment1 && a.moment2 == b.moment2 &&
         same_energy(a.energy, b.energy) && a.events == b.events;
}

template <class R>
bool same_law_result(const R& a, const R& b) {
  return a.force == b.force && a.moment1 == b.moment1 && a.moment2 == b.moment2 &&
         same_energy(a.energy, b.energy) && a.events == b.events && same_state(a.next, b.next);
}

// A flat joint's own result also carries the interface moment, the break records and the
// deletion flag: the hybrid must hand them through unchanged.
template <int D, int Ne>
bool same_law_result(const flat_joint_result<D, Ne>& a, const flat_joint_result<D, Ne>& b) {
  if (a.break_count != b.break_count) return false;
  for (int i = 0; i < a.break_count; ++i) {
    const auto& x = a.breaks[static_cast<std::size_t>(i)];
    const auto& y = b.breaks[static_cast<std::size_t>(i)];
    if (x.element != y.element || x.mode != y.mode || !(x.position == y.position) ||
        x.time != y.time) {
      return false;
    }
  }
  return a.force == b.force && a.moment1 == b.moment1 && a.moment2 == b.moment2 &&
         a.moment_c == b.moment_c && a.fn == b.fn && a.bonded == b.bonded &&
         a.deletable == b.deletable && same_energy(a.energy, b.energy) && a.events == b.events &&
         same_state(a.next, b.next);
}

// For every law I of H: many contacts over many steps of random kinematics, each committed,
// evaluated directly, through hybrid::evaluate (both overloads) and through dispatch.
template <class H>
void check_bit_identical(const typename H::params& p, std::uint64_t seed) {
  constexpr int D = H::dim;
  H::for_each_law([&](auto I) {
    constexpr std::size_t i = decltype(I)::value;
    using L = typename H::template law<i>;
    using R = typename L::result;
    const auto& q = std::get<i>(p);
    kin_source<D> src(seed + i);
    std::size_t evaluations = 0, mismatches = 0, wrong_law = 0, other_law_differs = 0;
    std::size_t crept = 0, broke = 0;
    std::set<unsigned> masks;  // distinct event combinations seen
    for (int c = 0; c < 200; ++c) {
      const auto k0 = src.next();
      auto sd = L::initial(q, k0);
      auto st = H::initial(p, static_cast<model_id>(i), k0);
      if (st.model != i || !same_state(st.template get<i>(), sd)) ++mismatches;
      for (int step = 0; step < 30; ++step) {
        const auto k = src.next();
        const R rd = L::evaluate(q, sd, k);
        const auto rh = H::evaluate(p, st, k);
        R seen{};
        bool called = false;
        const auto rh2 = H::evaluate(p, st, k, [&](auto J, const auto& r) {
          if constexpr (decltype(J)::value == i) {
            seen = r;
            called = true;
          } else {
            ++wrong_law;
          }
        });
        const R rx = H::dispatch(st.model, [&](auto J) -> R {
          constexpr std::size_t j = decltype(J)::value;
          if constexpr (j == i) {
            return L::evaluate(std::get<j>(p), st.template get<j>(), k);
          } else {
            ++wrong_law;
            return R{};
          }
        });
        ++evaluations;
        if (!same_result<H, i>(rd, rh) || !same_result<H, i>(rd, rh2) || !called ||
            !same_law_result(rd, seen) || !same_law_result(rd, rx)) {
          ++mismatches;
        }
        // The test can only catch a wrong dispatch if the laws differ on this input.
        constexpr std::size_t o = (i + 1) % H::count;
        using LO = typename H::template law<o>;
        if constexpr (std::is_same_v<typename LO::state, typename L::state>) {
          const auto ro = LO::evaluate(std::get<o>(p), sd, k);
          if (!(ro.force == rd.force) || !same_state(ro.next, rd.next)) ++other_law_differs;
        }
        crept += has(rd.events, contact_event::crept) ? 1 : 0;
        broke += has(rd.events, contact_event::bond_broke) ? 1 : 0;
        masks.insert(static_cast<unsigned>(rd.events));
        sd = rd.next;
        st = rh.next;
      }
    }
    CAPTURE(i);
    CHECK(evaluations == 6000);
    CHECK(mismatches == 0);
    CHECK(wrong_law == 0);
    if constexpr (std::is_same_v<typename H::template law<(i + 1) % H::count>::state,
                                 typename L::state>) {
      CHECK(other_law_differs > evaluations / 2);
    }
    // The random kinematics reach the law's branches (slip, separation, creep, breakage).
    CHECK(masks.size() >= 3);
    if constexpr (L::kinetics::enabled) CHECK(crept > 0);
    if constexpr (requires { L::elements; }) CHECK(broke > 0);
  });
}

}  // namespace

TEST_CASE("hybrid dispatch is bit-identical to direct law calls (2D, three laws)") {
  const auto p = params2();
  hyb2::validate(p);
  check_bit_identical<hyb2>(p, 1);
}

TEST_CASE("hybrid dispatch is bit-identical to direct law calls (3D, two laws)") {
  const auto p = params3();
  hyb3::validate(p);
  check_bit_identical<hyb3>(p, 2);
}

TEST_CASE("hybrid LM + flat joint is bit-identical to direct calls (2D, N_r = 2)") {
  const auto p = params_lmfj2();
  lmfj2::validate(p);
  check_bit_identical<lmfj2>(p, 3);
}

TEST_CASE("hybrid LM + flat joint is bit-identical to direct calls (3D, 1 x 3 elements)") {
  const auto p = params_lmfj3();
  lmfj3::validate(p);
  check_bit_identical<lmfj3>(p, 4);
}

TEST_CASE("flat-joint break records reach the host through the per-law result") {
  // A bonded 2D interface pulled open by 1e-5 m: sigma = -k_n g = -E*/L g is far beyond
  // sigma_c, so both elements break in tension in this step.
  const auto p = params_lmfj2();
  kin_source<2> src(9);
  auto k = src.next();
  const auto s = lmfj2::initial(p, 1, k);
  REQUIRE(s.model == 1);
  k.gap += 1e-5;
  int breaks = 0;
  std::size_t law_seen = 99;
  const auto r = lmfj2::evaluate(p, s, k, [&](auto I, const auto& lr) {
    law_seen = decltype(I)::value;
    if constexpr (decltype(I)::value == 1) {
      breaks = lr.break_count;
      for (int b = 0; b < lr.break_count; ++b) {
        CHECK(lr.breaks[static_cast<std::size_t>(b)].mode == break_mode::tension);
      }
    }
  });
  CHECK(law_seen == 1);
  CHECK(breaks == 2);
  CHECK(has(r.events, contact_event::bond_broke));
  CHECK(r.next.get<1>().bonded_count() == 0);
}

TEST_CASE("pools: a flat joint installed with its own draws, next to post-genesis LM contacts") {
  // The host path of docs/hybrid.md: genesis FJ contacts get the interface's drawn
  // strengths and type through the law's own initial(); later contacts are LM (id 0).
  const auto p = params_lmfj2();
  kin_source<2> src(10);
  lmfj2::pools pools;
  auto in = default_install<2>(std::get<1>(p), fj_interface::slit);
  in.sigma_c = 1.5e7;
  const auto k = src.next();
  const auto h = pools.add<1>(fj2::initial(std::get<1>(p), k, in));
  const auto h_new = pools.create(p, exact_fraction_assignment::new_contact_model(), src.next());
  CHECK(h == contact_handle{1, 0});
  CHECK(h_new == contact_handle{0, 0});
  const auto t = pools.tagged(h);
  CHECK(t.get<1>().type == fj_interface::slit);
  CHECK(t.get<1>().sigma_c == 1.5e7);
  CHECK(t.get<1>().bonded_count() == 0);
  const auto r = lmfj2::evaluate(p, t, k);
  const auto d = fj2::evaluate(std::get<1>(p), pools.get<1>()[0], k);
  CHECK(r.force == d.force);
  CHECK(r.moment1 == d.moment1);
}

TEST_CASE("dispatch passes the compile-time index equal to the id") {
  for (model_id id = 0; id < hyb2::count; ++id) {
    const std::size_t got = hyb2::dispatch(id, [](auto I) { return decltype(I)::value; });
    CHECK(got == id);
  }
  // void-returning callbacks work too; reference returns pass through.
  int calls = 0;
  hyb2::dispatch(1, [&](auto) { ++calls; });
  CHECK(calls == 1);
  std::array<int, 3> slots{10, 20, 30};
  int& r = hyb2::dispatch(2, [&](auto I) -> int& { return slots[decltype(I)::value]; });
  r = 7;
  CHECK(slots[2] == 7);
}

TEST_CASE("a model id out of range is a parameter_error and calls nothing") {
  int calls = 0;
  for (model_id bad : {model_id{3}, model_id{4}, model_id{255}}) {
    CAPTURE(int(bad));
    try {
      hyb2::dispatch(bad, [&](auto) { ++calls; });
      FAIL("no throw");
    } catch (const parameter_error& e) {
      CHECK(e.name() == "model_id");
    }
  }
  CHECK(calls == 0);
  CHECK_THROWS_AS(hyb3::check_id(2), parameter_error);
  CHECK_NOTHROW(hyb3::check_id(1));
  CHECK_FALSE(hyb3::valid_id(2));

  const auto p = params2();
  const auto k = kin_source<2>(5).next();
  CHECK_THROWS_AS(hyb2::initial(p, 3, k), parameter_error);
  hyb2::state s = hyb2::initial(p, k);
  s.model = 9;  // a corrupted record
  CHECK_THROWS_AS(hyb2::evaluate(p, s, k), parameter_error);
  // Reading the record as the wrong law is an error too.
  const hyb2::state t = hyb2::initial(p, 1, k);
  CHECK_THROWS_AS(t.get<0>(), parameter_error);
  CHECK_NOTHROW(t.get<1>());
}

TEST_CASE("validate() checks the params of every law") {
  auto p = params2();
  CHECK_NOTHROW(hyb2::validate(p));
  std::get<2>(p).ks = -1.0;
  try {
    hyb2::validate(p);
    FAIL("no throw");
  } catch (const parameter_error& e) {
    CHECK(e.name() == "ks");
  }
  auto p3 = params3();
  std::get<0>(p3).rpt.alpha = 0.0;
  CHECK_THROWS_AS(hyb3::validate(p3), parameter_error);
}

TEST_CASE("new contacts get the default law, model id 0") {
  const auto p = params2();
  const auto k = kin_source<2>(6).next();
  const auto s = hyb2::initial(p, k);
  CHECK(s.model == 0);
  CHECK(same_state(s.get<0>(), lm_sinh2::initial(std::get<0>(p), k)));
  hyb2::pools pools;
  const auto h = pools.create(p, pair_hash_assignment::new_contact_model(), k);
  CHECK(h.model == 0);
  CHECK(pools.size(0) == 1);
}

TEST_CASE("tagged state: a trivially copyable record that round-trips every law's state") {
  const auto p = params3();
  kin_source<3> src(7);
  const auto k = src.next();
  auto s1 = lm_plain3::initial(std::get<1>(p), k);
  s1.fn = 12.5;
  s1.fs = {1.0, -2.0, 3.0};
  s1.creep_slip = 4e-9;
  s1.sliding = true;
  const auto t = hyb3::state::make<1>(s1);
  CHECK(t.model == 1);
  // A host may memcpy records (raw history buffers, checkpoints).
  hyb3::state copy;
  std::memcpy(&copy, &t, sizeof(t));
  CHECK(copy.model == 1);
  CHECK(same_state(copy.get<1>(), s1));
  hyb3::state u = t;
  u.set<0>(lm_sinh3::initial(std::get<0>(p), k));
  CHECK(u.model == 0);
}

TEST_CASE("pools: bucketed and per-handle paths equal the tagged path; removal by swap") {
  using H = hybrid<lm_sinh2, lm_plain2>;
  const H::params p{std::get<0>(params2()), std::get<1>(params2())};
  const pair_hash_assignment assign({0.3, 5});
  kin_source<2> src(8);
  constexpr std::size_t n = 1000;
  std::vector<contact_kinematics<2>> kin(n);
  std::vector<contact_handle> handle(n);
  std::vector<H::state> tagged(n);
  std::array<std::vector<std::size_t>, 2> owner;  // pool slot -> contact
  H::pools pools;
  for (std::size_t c = 0; c < n; ++c) {
    kin[c] = src.next();
    const model_id id = assign.assign(c, c + 1);
    tagged[c] = H::initial(p, id, kin[c]);
    handle[c] = pools.create(p, id, kin[c]);
    REQUIRE(handle[c].model == id);
    REQUIRE(handle[c].index == owner[id].size());
    owner[id].push_back(c);
  }
  CHECK(pools.size() == n);
  CHECK(pools.size(0) + pools.size(1) == n);
  CHECK(pools.size(0) > 200);  // ~300 expected
  CHECK(pools.size(0) < 400);
  CHECK_THROWS_AS(pools.size(2), parameter_error);

  std::size_t mismatches = 0, visited = 0;
  for (int step = 0; step < 20; ++step) {
    for (auto& k : kin) k = src.next();
    std::vector<H::result> ref(n);
    for (std::size_t c = 0; c < n; ++c) ref[c] = H::evaluate(p, tagged[c], kin[c]);
    // Per handle, in contact order, through dispatch.
    for (std::size_t c = 0; c < n; ++c) {
      const auto r = H::dispatch(handle[c].model, [&](auto I) {
        constexpr std::size_t i = decltype(I)::value;
        return H::common(I, H::law<i>::evaluate(std::get<i>(p),
                                                pools.get<i>()[handle[c].index], kin[c]));
      });
      if (!same_common<H>(r, ref[c])) ++mismatches;
    }
    // Bucketed: every pool in one loop, committing in the sink.
    H::evaluate_pools(
        p, pools, [&](contact_handle h) -> const contact_kinematics<2>& {
          return kin[owner[h.model][h.index]];
        },
        [&](auto I, contact_handle h, const auto& r) {
          constexpr std::size_t i = decltype(I)::value;
          const std::size_t c = owner[i][h.index];
          ++visited;
          if (!same_result<H, i>(r, ref[c])) ++mismatches;
          pools.get<i>()[h.index] = r.next;
        });
    for (std::size_t c = 0; c < n; ++c) tagged[c] = ref[c].next;
  }
  CHECK(visited == 20 * n);
  CHECK(mismatches == 0);
  // The pools hold the same states as the tagged records.
  for (std::size_t c = 0; c < n; ++c) {
    const auto t = pools.tagged(handle[c]);
    REQUIRE(t.model == tagged[c].model);
    if (t.model == 0) {
      REQUIRE(same_state(t.get<0>(), tagged[c].get<0>()));
    } else {
      REQUIRE(same_state(t.get<1>(), tagged[c].get<1>()));
    }
  }

  // Removal moves the last state of the pool into the hole and says where it came from.
  H::pools small;
  for (int v = 0; v < 5; ++v) {
    lm_plain2::state s{};
    s.creep_slip = v;
    small.add<1>(s);
  }
  small.add<0>(lm_sinh2::state{});
  CHECK(small.remove({1, 1}) == 4);
  CHECK(small.get<1>().size() == 4);
  CHECK(small.get<1>()[1].creep_slip == 4.0);
  CHECK(small.get<0>().size() == 1);  // other pools untouched
  CHECK(small.remove({1, 3}) == 3);   // the last one: nothing moves
  CHECK(small.get<1>().size() == 3);
  CHECK_THROWS_AS(small.remove({1, 3}), parameter_error);
  CHECK_THROWS_AS(small.remove({2, 0}), parameter_error);
  CHECK_THROWS_AS(small.tagged({0, 1}), parameter_error);
  const auto h = small.add(H::state::make<0>(lm_sinh2::state{}));
  CHECK(h == contact_handle{0, 1});
  small.clear();
  CHECK(small.size() == 0);
}
