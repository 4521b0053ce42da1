// engine/cycle.hpp: the parts of one DEM step (theory §5.1); simulation::step() runs them in
// order, with the neighbour check (verlet_skin) and the clocks (run_clock) between them:
//   kick_drift       half kick with the last damped accelerations, then drift; the largest
//                    grain displacement since the last rebuild (the neighbour check)
//   evaluate_walls   every grain-wall contact by law 0
//   evaluate_pairs   every grain-grain contact by its law (pure calls, states committed in
//                    place), energies, forces and breakages per block
//   tally_step       the blocks' sums, cracks and wall loads, serially in a fixed order
//   accumulate       forces and moments per grain in a fixed order; with a kick, PFC local
//                    damping (5.2) and gravity give the accelerations and the second half kick
// OpenMP: a step is one parallel region (two when it rebuilds the neighbour list). The parts
// are team functions: every thread of the region calls them, their loops are shared out by
// `omp for`, and outside a region they run serially. Every sum has a fixed order (per-grain
// contact lists, fixed reduction blocks), so 1 and N threads give bit-identical trajectories.
#pragma once

#include "engine/contact_kinematics.hpp"
#include "engine/contact_set.hpp"
#include "engine/contact_tally.hpp"
#include "engine/particles.hpp"
#include "engine/reduce.hpp"
#include "engine/run_clock.hpp"
#include "engine/wall_set.hpp"

#include "rptdem/core/host_contract.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <vector>

namespace rptdem::engine::cycle {

/// The working memory of a step (no state: every step rewrites it), sized by fit() before
/// its parallel region.
template <int Dim>
struct scratch {
  std::vector<std::array<double, 6>> part;  ///< per block of pairs: 4 energies, sum |F|, active
  std::vector<std::uint8_t> broke;          ///< per block of pairs: a bond broke in it
  std::vector<std::array<double, 4>> wall_energy;  ///< per wall contact [J]
  std::vector<step_stiffness> wall_stiffness;     ///< per wall contact, active ones [N/m]
  std::vector<double> moved;  ///< per thread: largest squared displacement [m^2]

  void fit(std::size_t pairs, std::size_t walls, int threads) {
    part.resize(block_count(pairs));
    broke.resize(block_count(pairs));
    wall_energy.resize(walls);
    wall_stiffness.resize(walls);
    moved.assign(static_cast<std::size_t>(std::max(threads, 1)), 0.0);
  }
};

/// Team function. Velocities to n + 1/2 with the last step's damped accelerations, positions
/// to n + 1; fixed grains move at the velocity the host set. Returns, on every thread, the
/// largest squared displacement of a grain from x_ref (exact in any order).
template <int Dim>
double kick_drift(particles<Dim>& P, double h, const std::vector<vec<Dim>>& x_ref,
                  scratch<Dim>& sc) {
  const auto n = static_cast<std::int64_t>(P.size());
  double m2 = 0.0;
#pragma omp for schedule(static) nowait
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (!(P.flags[i] & pf_fixed)) {
      P.v[i] += 0.5 * h * P.acc[i];
      P.w[i] += 0.5 * h * P.wacc[i];
    }
    P.x[i] += h * P.v[i];
    m2 = std::max(m2, (P.x[i] - x_ref[i]).squaredNorm());
  }
  sc.moved[static_cast<std::size_t>(omp_get_thread_num())] = m2;
#pragma omp barrier
  for (double m : sc.moved) m2 = std::max(m2, m);
  return m2;
}

inline double sgn(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

/// The second half of a step: PFC local damping per degree of freedom,
/// F_d = -alpha |F| sign(v) (theory §5.2), and gravity g give the accelerations, then the
/// second half kick.
template <int Dim>
struct kick {
  double h = 0.0;      ///< [s]
  double alpha = 0.0;  ///< [-]
  vec<Dim> g = vec<Dim>::Zero();  ///< [m/s^2]
};

/// The damped kick of grain i, whose unbalanced force and moment are P.f[i], P.m[i].
template <int Dim>
void damp_kick(particles<Dim>& P, std::size_t i, const kick<Dim>& k) {
  if (P.flags[i] & pf_fixed) return;
  vec<Dim> a;
  for (int d = 0; d < Dim; ++d) {
    const double fi = P.f[i][d];
    a[d] = (fi - k.alpha * std::fabs(fi) * sgn(P.v[i][d])) / P.mass[i];
  }
  P.acc[i] = a + k.g;
  if constexpr (Dim == 2) {
    const double mi = P.m[i];
    P.wacc[i] = (mi - k.alpha * std::fabs(mi) * sgn(P.w[i])) / P.inertia[i];
  } else {
    for (int d = 0; d < 3; ++d) {
      const double mi = P.m[i][d];
      P.wacc[i][d] = (mi - k.alpha * std::fabs(mi) * sgn(P.w[i][d])) / P.inertia[i];
    }
  }
  P.v[i] += 0.5 * k.h * P.acc[i];
  P.w[i] += 0.5 * k.h * P.wacc[i];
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

/// Team function: evaluates every grain-grain contact, its energies and breakages into the
/// blocks of sc (no barrier at the end). Flattened: the laws' bodies are inlined into the
/// loop, with no call or spill per contact (B/A 0.95, median of 3 rounds of
/// benchmarks/engine/ab_ucmct.sh; bit-identical).
template <int Dim, class Model>
[[gnu::flatten]] void evaluate_pairs(contact_set<Dim, Model>& cs, const pair_geometry<Dim>& geo,
                                     const typename Model::params& params,
                                     const run_clock& clock, scratch<Dim>& sc) {
  const particles<Dim>& P = geo.P;
  const std::size_t nc = cs.pairs.size();
  const auto nbi = static_cast<std::int64_t>(block_count(nc));
  const bool periodic = geo.dom.any_periodic();
#pragma omp for schedule(static) nowait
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
    sc.part[static_cast<std::size_t>(bb)] = acc;
    sc.broke[static_cast<std::size_t>(bb)] = any_break;
  }
}

/// Kinematics of a grain-wall contact.
template <int Dim>
contact_kinematics<Dim> wall_kinematics(const particles<Dim>& P, const wall_set<Dim>& ws,
                                        const wall_contact& k, const run_clock& clock) {
  const wall<Dim>& w = ws.walls()[k.wall];
  return grain_wall(P, k.ball, w, ws.velocity_of(w), clock);
}

/// Team function: evaluates every grain-wall contact by law 0 with the walls' params, its
/// energies and (active ones) its stiffness for the servos into sc (no barrier at the end).
template <int Dim, class Model>
void evaluate_walls(contact_set<Dim, Model>& cs, const particles<Dim>& P, const wall_set<Dim>& ws,
                    const typename Model::template law<0>::params& wall_params,
                    const run_clock& clock, scratch<Dim>& sc) {
  using wall_law = typename Model::template law<0>;
  const auto nw = static_cast<std::int64_t>(cs.walls.size());
#pragma omp for schedule(static) nowait
  for (std::int64_t cc = 0; cc < nw; ++cc) {
    const auto c = static_cast<std::size_t>(cc);
    auto& k = cs.walls[c];
    const auto kin = wall_kinematics(P, ws, k, clock);
    const auto r = wall_law::evaluate(wall_params, cs.wall_states[c], kin);
    cs.wall_states[c] = r.next;
    cs.wall_force[c] = r.force;
    cs.wall_moment[c] = r.moment1;
    k.active = has(r.events, contact_event::separated) ? 0 : 1;
    sc.wall_energy[c] = {r.energy.strain, r.energy.slip, r.energy.creep, r.energy.dashpot};
    sc.wall_stiffness[c] =
        k.active ? host_traits<wall_law>::stiffness(wall_params, kin) : step_stiffness{};
  }
}

/// After both evaluations, serially: the pair blocks' sums and the wall contacts' in contact
/// order into the tally, the cracks, and the wall groups' loads (force, and the stiffness of
/// the active contacts for the servos, theory §5.4). Reads no velocity, so it may run beside
/// accumulate's kick.
template <int Dim, class Model>
void tally_step(const contact_set<Dim, Model>& cs, const pair_geometry<Dim>& geo,
                wall_set<Dim>& ws, const scratch<Dim>& sc, const run_clock& clock,
                contact_tally<Dim>& tally) {
  std::array<double, 6> tot{};
  for (const auto& p : sc.part)
    for (std::size_t q = 0; q < 6; ++q) tot[q] += p[q];
  tally.energy.strain = tot[0];
  tally.energy.slip += tot[1];
  tally.energy.creep += tot[2];
  tally.energy.dashpot += tot[3];
  tally.sum_contact_force = tot[4];
  tally.active_contacts = static_cast<std::uint64_t>(tot[5]);
  record_cracks(cs, geo, sc.broke, clock, tally);
  for (const auto& e : sc.wall_energy) {
    tally.energy.strain += e[0];
    tally.energy.slip += e[1];
    tally.energy.creep += e[2];
    tally.energy.dashpot += e[3];
  }
  ws.clear_loads();
  for (std::size_t c = 0; c < cs.walls.size(); ++c) {
    const auto& k = cs.walls[c];
    const wall<Dim>& w = ws.walls()[k.wall];
    auto& g = ws.groups()[w.group];
    g.force += cs.wall_force[c];
    if (k.active) {
      const step_stiffness& s = sc.wall_stiffness[c];
      const vec<Dim> nn = w.normal;
      for (int a = 0; a < Dim; ++a) g.stiffness[a] += s.kn * nn[a] * nn[a] + s.ks * (1.0 - nn[a] * nn[a]);
      ++g.contacts;
    }
  }
  for (std::size_t c = 0; c < cs.walls.size(); ++c)
    tally.sum_contact_force += cs.walls[c].active ? cs.wall_force[c].norm() : 0.0;
  for (const auto& k : cs.walls) tally.active_contacts += k.active;
}

/// Team function: sums the contacts' forces and moments per grain, with the host's external
/// force, over its contact list and then its wall contacts, in contact order; then, unless k
/// is null (a force evaluation alone), the damped kick of the grain (damp_kick).
template <int Dim, class Model>
void accumulate(const contact_set<Dim, Model>& cs, particles<Dim>& P, const kick<Dim>* k) {
  const auto n = static_cast<std::int64_t>(P.size());
#pragma omp for schedule(static) nowait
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
    for (std::uint32_t c = cs.wall_start[i]; c < cs.wall_start[i + 1]; ++c) {
      f -= cs.wall_force[c];
      m += cs.wall_moment[c];
    }
    P.f[i] = f;
    P.m[i] = m;
    if (k) damp_kick(P, i, *k);
  }
}

}  // namespace rptdem::engine::cycle
