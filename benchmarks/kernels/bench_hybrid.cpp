// Overhead of the hybrid dispatch (hybrid/hybrid.hpp) over direct law calls, on a realistic
// array: 1e5 contacts with random kinematics, 10 % LM / 90 % other law mixed in contact order
// by the pair-hash assignment (theory §4 default 10:90). Every variant evaluates the same
// contacts in the same order from the same (pre-aged) states and writes next states to an
// output array, so the work per iteration is fixed. Counter: contacts per second.
//   direct_mixed      hand-written `if (model == 0) law0 else law1` over per-law arrays
//   dispatch_pools    the same storage through hybrid::dispatch (the SoA host path)
//   tagged            one hybrid::state per contact through hybrid::evaluate (common result)
//   tagged_into       the same through hybrid::evaluate_into (next state written in place)
//   direct_bucketed   each law's array in its own loop, direct calls
//   hybrid_bucketed   the same through hybrid::evaluate_pools
// Laws: LM + flat_joint_model<2, 2> (the paper's hybrid), and two LM variants (a cheap
// second law, where the relative cost of dispatch is largest).
#include <benchmark/benchmark.h>

#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/contact/linear.hpp"
#include "rptdem/contact/material.hpp"
#include "rptdem/core/kinematics_builders.hpp"
#include "rptdem/hybrid/assignment.hpp"
#include "rptdem/hybrid/hybrid.hpp"
#include "rptdem/hybrid/pair_hash.hpp"
#include "rptdem/kinetics/presets.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using namespace rptdem;

constexpr std::size_t n_contacts = 100000;

using lm = linear_model<2>;
using lm_plain = linear_model<2, no_rpt>;
using fj = flat_joint_model<2, 2>;
using lm_fj = hybrid<lm, fj>;
using lm_lm = hybrid<lm, lm_plain>;

template <class Law>
typename Law::params params_of() {
  typename Law::params p;
  if constexpr (requires { Law::elements; }) {  // flat joint
    set_material(p, {.emod = 2e10, .kratio = 2.0, .sigma_c = 2e7, .coh = 4e7, .phi_deg = 30.0,
                     .mu = 0.6});
  } else {
    p.kn = 4e10;
    p.ks = 2e10;
    p.mu = 0.6;
  }
  if constexpr (Law::kinetics::enabled) p.rpt = presets::slate();
  return p;
}

struct kin_source {
  splitmix64 g{1};
  double u(double lo, double hi) { return lo + (hi - lo) * unit_interval(g()); }
  contact_kinematics<2> next() {
    ball<2> b1, b2;
    b1.radius = u(0.8e-3, 1.2e-3);
    b2.radius = u(0.8e-3, 1.2e-3);
    b1.mass = b2.mass = 1e-5;
    const double a = u(0.0, 6.283185307179586);
    b1.position = vec<2>(u(-1.0, 1.0), u(-1.0, 1.0));
    b2.position = b1.position + (b1.radius + b2.radius + u(-1e-6, 1e-7)) *
                                    vec<2>(std::cos(a), std::sin(a));
    b1.velocity = vec<2>(u(-0.1, 0.1), u(-0.1, 0.1));
    b2.velocity = vec<2>(u(-0.1, 0.1), u(-0.1, 0.1));
    b1.spin = u(-5.0, 5.0);
    b2.spin = u(-5.0, 5.0);
    auto k = ball_ball<2>(b1, b2, 1e-6);
    k.kappa = 1e3;
    return k;
  }
};

template <class H>
struct fixture {
  static_assert(H::count == 2, "the direct baselines below are written for two laws");
  using kin_t = contact_kinematics<2>;
  typename H::params p{params_of<typename H::template law<0>>(),
                       params_of<typename H::template law<1>>()};
  std::vector<contact_handle> handle;  // contact order, mixed ids
  std::vector<kin_t> kin;              // contact order
  typename H::pools pools, out;        // per-law states and next states
  std::vector<typename H::state> tagged, tagged_out;
  std::array<std::vector<kin_t>, 2> kin_pool;  // kinematics in pool order (bucketed path)

  fixture() {
    const pair_hash_assignment assign({0.1, 7});
    kin_source src;
    handle.resize(n_contacts);
    kin.resize(n_contacts);
    tagged.resize(n_contacts);
    for (std::size_t c = 0; c < n_contacts; ++c) {
      kin[c] = src.next();
      handle[c] = pools.create(p, assign.assign(c, c + 1), kin[c]);
    }
    // Age the states a few steps (forces build up, some bonds break, some units slide).
    for (int step = 0; step < 8; ++step) {
      for (std::size_t c = 0; c < n_contacts; ++c) {
        const kin_t k = src.next();
        commit(handle[c], k);
      }
    }
    for (std::size_t c = 0; c < n_contacts; ++c) {
      tagged[c] = pools.tagged(handle[c]);
      kin_pool[handle[c].model].push_back(kin[c]);  // pool index order == creation order
    }
    out = pools;
    tagged_out = tagged;
  }

  void commit(contact_handle h, const kin_t& k) {
    H::dispatch(h.model, [&](auto I) {
      constexpr std::size_t i = decltype(I)::value;
      auto& s = pools.template get<i>()[h.index];
      s = H::template law<i>::evaluate(std::get<i>(p), s, k).next;
    });
  }

  static fixture& get() {
    static fixture f;
    return f;
  }
};

/// Times body(sum) over the benchmark's iterations, then reports the counters; sum is a
/// checksum of the forces that keeps the work observable.
template <class F, class Body>
void run(benchmark::State& st, F& f, Body&& body) {
  double sum = 0.0;
  for (auto _ : st) {
    body(sum);
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(sum);
  benchmark::DoNotOptimize(f);
  st.counters["contacts_per_s"] = benchmark::Counter(
      static_cast<double>(n_contacts), benchmark::Counter::kIsIterationInvariantRate);
  st.counters["lm_fraction"] = static_cast<double>(f.pools.size(0)) / n_contacts;
}

/// One direct law call: the next state goes to out, the force's x component is returned.
template <class Law, class S, class K>
double step_into(const typename Law::params& p, const S& s, const K& k, S& out) {
  const auto r = Law::evaluate(p, s, k);
  out = r.next;
  return r.force[0];
}

template <class H>
void bm_direct_mixed(benchmark::State& st) {
  auto& f = fixture<H>::get();
  using L0 = typename H::template law<0>;
  using L1 = typename H::template law<1>;
  const auto& p0 = std::get<0>(f.p);
  const auto& p1 = std::get<1>(f.p);
  const auto& s0 = f.pools.template get<0>();
  const auto& s1 = f.pools.template get<1>();
  auto& o0 = f.out.template get<0>();
  auto& o1 = f.out.template get<1>();
  run(st, f, [&](double& sum) {
    for (std::size_t c = 0; c < n_contacts; ++c) {
      const contact_handle h = f.handle[c];
      const std::size_t i = h.index;
      sum += h.model == 0 ? step_into<L0>(p0, s0[i], f.kin[c], o0[i])
                          : step_into<L1>(p1, s1[i], f.kin[c], o1[i]);
    }
  });
}

template <class H>
void bm_dispatch_pools(benchmark::State& st) {
  auto& f = fixture<H>::get();
  run(st, f, [&](double& sum) {
    for (std::size_t c = 0; c < n_contacts; ++c) {
      const contact_handle h = f.handle[c];
      sum += H::dispatch(h.model, [&](auto I) {
        constexpr std::size_t i = decltype(I)::value;
        return step_into<typename H::template law<i>>(std::get<i>(f.p),
                                                      f.pools.template get<i>()[h.index],
                                                      f.kin[c], f.out.template get<i>()[h.index]);
      });
    }
  });
}

template <class H>
void bm_tagged(benchmark::State& st) {
  auto& f = fixture<H>::get();
  run(st, f, [&](double& sum) {
    for (std::size_t c = 0; c < n_contacts; ++c) {
      const auto r = H::evaluate(f.p, f.tagged[c], f.kin[c]);
      f.tagged_out[c] = r.next;
      sum += r.force[0];
    }
  });
}

template <class H>
void bm_tagged_into(benchmark::State& st) {
  auto& f = fixture<H>::get();
  run(st, f, [&](double& sum) {
    for (std::size_t c = 0; c < n_contacts; ++c)
      sum += H::evaluate_into(f.p, f.tagged[c], f.kin[c], f.tagged_out[c]).force[0];
  });
}

template <class H>
void bm_direct_bucketed(benchmark::State& st) {
  auto& f = fixture<H>::get();
  using L0 = typename H::template law<0>;
  using L1 = typename H::template law<1>;
  const auto& s0 = f.pools.template get<0>();
  const auto& s1 = f.pools.template get<1>();
  auto& o0 = f.out.template get<0>();
  auto& o1 = f.out.template get<1>();
  run(st, f, [&](double& sum) {
    for (std::size_t c = 0; c < s0.size(); ++c)
      sum += step_into<L0>(std::get<0>(f.p), s0[c], f.kin_pool[0][c], o0[c]);
    for (std::size_t c = 0; c < s1.size(); ++c)
      sum += step_into<L1>(std::get<1>(f.p), s1[c], f.kin_pool[1][c], o1[c]);
  });
}

template <class H>
void bm_hybrid_bucketed(benchmark::State& st) {
  auto& f = fixture<H>::get();
  run(st, f, [&](double& sum) {
    H::evaluate_pools(
        f.p, f.pools,
        [&](contact_handle h) -> const contact_kinematics<2>& {
          return f.kin_pool[h.model][h.index];
        },
        [&](auto I, contact_handle h, const auto& r) {
          f.out.template get<decltype(I)::value>()[h.index] = r.next;
          sum += r.force[0];
        });
  });
}

}  // namespace

BENCHMARK_TEMPLATE(bm_direct_mixed, lm_fj)->Name("hybrid/lm_fj2/direct_mixed");
BENCHMARK_TEMPLATE(bm_dispatch_pools, lm_fj)->Name("hybrid/lm_fj2/dispatch_pools");
BENCHMARK_TEMPLATE(bm_tagged, lm_fj)->Name("hybrid/lm_fj2/tagged");
BENCHMARK_TEMPLATE(bm_tagged_into, lm_fj)->Name("hybrid/lm_fj2/tagged_into");
BENCHMARK_TEMPLATE(bm_direct_bucketed, lm_fj)->Name("hybrid/lm_fj2/direct_bucketed");
BENCHMARK_TEMPLATE(bm_hybrid_bucketed, lm_fj)->Name("hybrid/lm_fj2/hybrid_bucketed");
BENCHMARK_TEMPLATE(bm_direct_mixed, lm_lm)->Name("hybrid/lm_lm/direct_mixed");
BENCHMARK_TEMPLATE(bm_dispatch_pools, lm_lm)->Name("hybrid/lm_lm/dispatch_pools");
BENCHMARK_TEMPLATE(bm_tagged, lm_lm)->Name("hybrid/lm_lm/tagged");
BENCHMARK_TEMPLATE(bm_tagged_into, lm_lm)->Name("hybrid/lm_lm/tagged_into");
BENCHMARK_TEMPLATE(bm_direct_bucketed, lm_lm)->Name("hybrid/lm_lm/direct_bucketed");
BENCHMARK_TEMPLATE(bm_hybrid_bucketed, lm_lm)->Name("hybrid/lm_lm/hybrid_bucketed");
