// engine/cycle.hpp: the parts of one DEM step (theory §5.1); simulation::step() runs them in
// order, with the walls' motion (wall_set::move), the neighbour check (verlet_skin) and the
// clocks (run_clock) between them:
//   kick_drift       half kick with the last damped accelerations, then drift
//   evaluate_pairs   every grain-grain contact by its law (pure calls, states committed in
//                    place), energies, forces and breakages tallied
//   evaluate_walls   every grain-wall contact by law 0
//   accumulate       forces and moments per grain in a fixed order, walls serially
//   damp_kick        PFC local damping (5.2) and gravity give the accelerations; second
//                    half kick
// OpenMP: contacts and grains are processed in parallel but every sum has a fixed order
// (per-grain contact lists, fixed reduction blocks), so 1 and N threads give bit-identical
// trajectories.
#pragma once

#include "engine/contact_kinematics.hpp"
#include "engine/contact_set.hpp"
#include "engine/contact_tally.hpp"
#include "engine/particles.hpp"
#include "engine/reduce.hpp"
#include "engine/run_clock.hpp"
#include "engine/wall_set.hpp"

#include "rptdem/core/host_contract.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <vector>

namespace rptdem::engine::cycle {

/// Velocities to n + 1/2 with the last step's damped accelerations, positions to n + 1.
/// Fixed grains move at the velocity the host set.
template <int Dim>
void kick_drift(particles<Dim>& P, double h) {
  const auto n = static_cast<std::int64_t>(P.size());
#pragma omp parallel for schedule(static) if (n >= omp_min_items)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (P.flags[i] & pf_fixed) {
      P.x[i] += h * P.v[i];
      continue;
    }
    P.v[i] += 0.5 * h * P.acc[i];
    P.w[i] += 0.5 * h * P.wacc[i];
    P.x[i] += h * P.v[i];
  }
}

inline double sgn(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

/// PFC local damping per degree of freedom, F_d = -alpha |F| sign(v) (theory §5.2), and
/// gravity g give the accelerations; then the second half kick.
template <int Dim>
void damp_kick(particles<Dim>& P, double h, double alpha, const vec<Dim>& g) {
  const auto n = static_cast<std::int64_t>(P.size());
#pragma omp parallel for schedule(static) if (n >= omp_min_items)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (P.flags[i] & pf_fixed) continue;
    vec<Dim> a;
    for (int d = 0; d < Dim; ++d) {
      const double fi = P.f[i][d];
      a[d] = (fi - alpha * std::fabs(fi) * sgn(P.v[i][d])) / P.mass[i];
    }
    P.acc[i] = a + g;
    if constexpr (Dim == 2) {
      const double mi = P.m[i];
      P.wacc[i] = (mi - alpha * std::fabs(mi) * sgn(P.w[i])) / P.inertia[i];
    } else {
      for (int d = 0; d < 3; ++d) {
        const double mi = P.m[i][d];
        P.wacc[i][d] = (mi - alpha * std::fabs(mi) * sgn(P.w[i][d])) / P.inertia[i];
      }
    }
    P.v[i] += 0.5 * h * P.acc[i];
    P.w[i] += 0.5 * h * P.wacc[i];
  }
}

/// Where a pair's grains are: the grains, the domain and its image shifts.
template <int Dim>
struct pair_geometry {
  const particles<Dim>& P;
  const domain<Dim>& dom;
  const image_shifts<Dim>& shifts;

  /// Grain j of contact k at its image [m].
  vec<Dim> image_of(const pair_contact& k) const { return P.x[k.j] + shifts.of(k.image, dom); }
  /// The mid-gap point of contact k [m].
  vec<Dim> point(const pair_contact& k) const { return pair_point(P, k.i, k.j, image_of(k)); }
};

// The second ball of a contact is anywhere in the particle arrays, and its loads missed the
// cache (17 % of the contact loop in the profile): fetch it, and the contact's law state,
// 8 contacts ahead (16, and the first ball too, gained nothing). Prefetches change no value.
inline constexpr std::size_t prefetch_ahead = 8;
template <int Dim, class Model>
void prefetch_contact(const contact_set<Dim, Model>& cs, const particles<Dim>& P,
                      const pair_contact& k) {
  __builtin_prefetch(&P.x[k.j]);
  __builtin_prefetch(&P.v[k.j]);
  __builtin_prefetch(&P.w[k.j]);
  __builtin_prefetch(&P.r[k.j]);
  __builtin_prefetch(&P.mass[k.j]);
  Model::dispatch(k.h.model, [&](auto I) {
    constexpr std::size_t L = decltype(I)::value;
    __builtin_prefetch(&cs.pools.template get<L>()[k.h.index]);
  });
}

/// A crack event per break mode of every contact that broke bonds in a block marked in
/// `broke` (blocks of reduce_block contacts), in contact order.
template <int Dim, class Model>
void record_cracks(const contact_set<Dim, Model>& cs, const pair_geometry<Dim>& geo,
                   const std::vector<std::uint8_t>& broke, const run_clock& clock,
                   contact_tally<Dim>& tally) {
  const std::size_t nc = cs.pairs.size();
  for (std::size_t bb = 0; bb < broke.size(); ++bb) {
    if (!broke[bb]) continue;
    const std::size_t lo = bb * reduce_block;
    const std::size_t hi = std::min(nc, lo + reduce_block);
    for (std::size_t c = lo; c < hi; ++c) {
      for (std::uint8_t mode = 0; mode < 2; ++mode) {
        const std::uint8_t cnt = cs.breaks[c][mode];
        if (!cnt) continue;
        crack_event<Dim> e;
        e.t_mech = clock.t_mech();
        e.t_rpt = clock.t_rpt();
        e.position = pack<Dim>(geo.point(cs.pairs[c]));
        e.id1 = geo.P.id[cs.pairs[c].i];
        e.id2 = geo.P.id[cs.pairs[c].j];
        e.mode = static_cast<std::uint8_t>(mode + 1);
        e.count = cnt;
        tally.cracks.push_back(e);
        (mode == 0 ? tally.cracks_tension : tally.cracks_shear) += cnt;
      }
    }
  }
}

/// Evaluates every grain-grain contact. Flattened: the laws' bodies are inlined into the
/// loop, with no call or spill per contact (B/A 0.95, median of 3 rounds of
/// benchmarks/engine/ab_ucmct.sh; bit-identical).
template <int Dim, class Model>
[[gnu::flatten]] void evaluate_pairs(contact_set<Dim, Model>& cs, const pair_geometry<Dim>& geo,
                                     const typename Model::params& params,
                                     const run_clock& clock, contact_tally<Dim>& tally) {
  const particles<Dim>& P = geo.P;
  const std::size_t nc = cs.pairs.size();
  const std::size_t nb = block_count(nc);
  std::vector<std::array<double, 6>> part(nb);
  std::vector<std::uint8_t> broke(nb, 0);
  const auto nbi = static_cast<std::int64_t>(nb);
  const bool periodic = geo.dom.any_periodic();
#pragma omp parallel for schedule(static) if (static_cast<std::int64_t>(nc) >= omp_min_items)
  for (std::int64_t bb = 0; bb < nbi; ++bb) {
    std::array<double, 6> acc{};
    std::uint8_t any_break = 0;
    const std::size_t lo = static_cast<std::size_t>(bb) * reduce_block;
    const std::size_t hi = std::min(nc, lo + reduce_block);
    for (std::size_t c = lo; c < hi; ++c) {
      if (c + prefetch_ahead < nc) prefetch_contact(cs, P, cs.pairs[c + prefetch_ahead]);
      auto& k = cs.pairs[c];
      const vec<Dim> xj = periodic ? geo.image_of(k) : P.x[k.j];
      if (!k.active && Model::skips_when_open(k.h.model)) {
        const double lim = P.r[k.i] + P.r[k.j] + Model::open_gap(params, k.h.model);
        if ((xj - P.x[k.i]).squaredNorm() > lim * lim) {
          cs.force[c].setZero();
          cs.moment1[c] = zero_spin<Dim>();
          cs.moment2[c] = zero_spin<Dim>();
          cs.events[c] = contact_event::separated;
          cs.breaks[c] = {0, 0};
          continue;
        }
      }
      const auto kin = grain_pair(P, k.i, k.j, xj, clock);
      Model::dispatch(k.h.model, [&](auto I) {
        constexpr std::size_t L = decltype(I)::value;
        using law = typename Model::template law<L>;
        auto& st = cs.pools.template get<L>()[k.h.index];
        const auto r = law::evaluate(std::get<L>(params), st, kin);
        st = r.next;
        cs.force[c] = r.force;
        cs.moment1[c] = r.moment1;
        cs.moment2[c] = r.moment2;
        cs.events[c] = r.events;
        using contract = host_traits<law>;
        k.keep = contract::keep_alive(r) ? 1 : 0;
        const bond_breaks br = contract::breaks(r);
        cs.breaks[c] = {br.tension, br.shear};
        any_break |= static_cast<std::uint8_t>(br.tension | br.shear);
        acc[0] += r.energy.strain;
        acc[1] += r.energy.slip;
        acc[2] += r.energy.creep;
        acc[3] += r.energy.dashpot;
      });
      const bool act = !has(cs.events[c], contact_event::separated);
      k.active = act ? 1 : 0;
      if (act) {
        acc[4] += cs.force[c].norm();
        acc[5] += 1.0;
      }
    }
    part[static_cast<std::size_t>(bb)] = acc;
    broke[static_cast<std::size_t>(bb)] = any_break;
  }
  std::array<double, 6> tot{};
  for (const auto& p : part)
    for (std::size_t q = 0; q < 6; ++q) tot[q] += p[q];
  tally.energy.strain = tot[0];
  tally.energy.slip += tot[1];
  tally.energy.creep += tot[2];
  tally.energy.dashpot += tot[3];
  tally.sum_contact_force = tot[4];
  tally.active_contacts = static_cast<std::uint64_t>(tot[5]);
  record_cracks(cs, geo, broke, clock, tally);
}

/// Kinematics of a grain-wall contact.
template <int Dim>
contact_kinematics<Dim> wall_kinematics(const particles<Dim>& P, const wall_set<Dim>& ws,
                                        const wall_contact& k, const run_clock& clock) {
  const wall<Dim>& w = ws.walls()[k.wall];
  return grain_wall(P, k.ball, w, ws.velocity_of(w), clock);
}

/// Evaluates every grain-wall contact by law 0 with the walls' params.
template <int Dim, class Model>
void evaluate_walls(contact_set<Dim, Model>& cs, const particles<Dim>& P, const wall_set<Dim>& ws,
                    const typename Model::template law<0>::params& wall_params,
                    const run_clock& clock, contact_tally<Dim>& tally) {
  using wall_law = typename Model::template law<0>;
  const auto nw = static_cast<std::int64_t>(cs.walls.size());
  std::vector<std::array<double, 4>> en(cs.walls.size());
#pragma omp parallel for schedule(static) if (nw >= omp_min_items)
  for (std::int64_t cc = 0; cc < nw; ++cc) {
    const auto c = static_cast<std::size_t>(cc);
    auto& k = cs.walls[c];
    const auto kin = wall_kinematics(P, ws, k, clock);
    const auto r = wall_law::evaluate(wall_params, cs.wall_states[c], kin);
    cs.wall_states[c] = r.next;
    cs.wall_force[c] = r.force;
    cs.wall_moment[c] = r.moment1;
    k.active = has(r.events, contact_event::separated) ? 0 : 1;
    en[c] = {r.energy.strain, r.energy.slip, r.energy.creep, r.energy.dashpot};
  }
  for (const auto& e : en) {
    tally.energy.strain += e[0];
    tally.energy.slip += e[1];
    tally.energy.creep += e[2];
    tally.energy.dashpot += e[3];
  }
}

/// Sums the contacts' forces and moments per grain (with the host's external forces) over
/// the per-grain lists, then the wall contacts serially, into the grains and the wall
/// groups (force, and the stiffness of the active contacts for the servos, theory §5.4).
template <int Dim, class Model>
void accumulate(const contact_set<Dim, Model>& cs, particles<Dim>& P, wall_set<Dim>& ws,
                const typename Model::template law<0>::params& wall_params,
                const run_clock& clock, contact_tally<Dim>& tally) {
  using wall_law = typename Model::template law<0>;
  const auto n = static_cast<std::int64_t>(P.size());
#pragma omp parallel for schedule(static) if (n >= omp_min_items)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    vec<Dim> f = P.f_ext[i];
    angular<Dim> m = zero_spin<Dim>();
    for (std::uint32_t e = cs.csr_start[i]; e < cs.csr_start[i + 1]; ++e) {
      const std::uint32_t v = cs.csr[e];
      const std::uint32_t c = v & ~cs.piece2;
      if (v & cs.piece2) {
        f += cs.force[c];
        m += cs.moment2[c];
      } else {
        f -= cs.force[c];
        m += cs.moment1[c];
      }
    }
    P.f[i] = f;
    P.m[i] = m;
  }
  // Walls: few contacts, summed serially in contact order.
  ws.clear_loads();
  for (std::size_t c = 0; c < cs.walls.size(); ++c) {
    const auto& k = cs.walls[c];
    P.f[k.ball] -= cs.wall_force[c];
    P.m[k.ball] += cs.wall_moment[c];
    const wall<Dim>& w = ws.walls()[k.wall];
    auto& g = ws.groups()[w.group];
    g.force += cs.wall_force[c];
    if (k.active) {
      const auto s = host_traits<wall_law>::stiffness(wall_params, wall_kinematics(P, ws, k, clock));
      const vec<Dim> nn = w.normal;
      for (int a = 0; a < Dim; ++a) g.stiffness[a] += s.kn * nn[a] * nn[a] + s.ks * (1.0 - nn[a] * nn[a]);
      ++g.contacts;
    }
  }
  for (std::size_t c = 0; c < cs.walls.size(); ++c)
    tally.sum_contact_force += cs.walls[c].active ? cs.wall_force[c].norm() : 0.0;
  for (const auto& k : cs.walls) tally.active_contacts += k.active;
}

}  // namespace rptdem::engine::cycle
