// engine/contact_set.hpp: the persistent contacts of a simulation with their laws' states
// (rptdem::hybrid pools): grain-grain contacts sorted by (i, j), grain-wall contacts sorted by
// (ball, wall) and of law 0, what their last evaluation left, and the per-grain contact lists
// the force sums run over. At each rebuild the neighbour pairs are merged in: a listed pair
// keeps its state, a contact its law keeps alive (a bond) stays beyond the list, and one its
// law let go restarts as a new contact of law 0 (theory §3.10, §4).
// Which contacts exist, their order and where their states live change only through the
// member functions; the cycle (engine/cycle.hpp) writes states, flags and results in place.
#pragma once

#include "engine/cell_grid.hpp"

#include "rptdem/core/host_contract.hpp"
#include "rptdem/hybrid/hybrid.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace rptdem::engine {

/// A grain-grain contact: the pair (i < j), where its state lives, the periodic image of j.
struct pair_contact {
  std::uint32_t i = 0, j = 0;
  contact_handle h{};
  std::uint8_t image = 0;
  std::uint8_t active = 0;  ///< carried force at the last evaluation
  std::uint8_t keep = 0;    ///< its law wants it kept beyond the neighbour list (bonds)

  /// The checkpoint fields (engine/checkpoint.hpp), K = pair_contact or const pair_contact.
  template <class K, class A>
  static void fields(K& k, A& a) {
    a(k.i); a(k.j); a(k.h.model); a(k.h.index); a(k.image); a(k.active); a(k.keep);
  }
};

struct wall_contact {
  std::uint32_t ball = 0, wall = 0;
  std::uint8_t active = 0;

  /// The checkpoint fields (engine/checkpoint.hpp), K = wall_contact or const wall_contact.
  template <class K, class A>
  static void fields(K& k, A& a) {
    a(k.ball); a(k.wall); a(k.active);
  }
};

template <int Dim, class Model>
struct contact_set {
  using model = Model;
  using wall_law = typename model::template law<0>;
  using vec_t = vec<Dim>;
  using ang_t = angular<Dim>;
  using kin_t = contact_kinematics<Dim>;

  std::vector<pair_contact> pairs;
  typename model::pools pools;  ///< the pairs' states (pair_contact::h)
  std::vector<wall_contact> walls;
  std::vector<typename wall_law::state> wall_states;

  // The last evaluation, per contact: force on piece 2 [N], moments on the pieces [N m],
  // events, bonds broken (tension, shear).
  std::vector<vec_t> force;
  std::vector<ang_t> moment1, moment2;
  std::vector<contact_event> events;
  std::vector<std::array<std::uint8_t, 2>> breaks;
  std::vector<vec_t> wall_force;
  std::vector<ang_t> wall_moment;

  /// Per-grain contact lists: grain i's are csr[csr_start[i] .. csr_start[i + 1]), each a
  /// contact index, with the piece2 bit where the grain is piece 2.
  std::vector<std::uint32_t> csr_start, csr;
  static constexpr std::uint32_t piece2 = 0x80000000u;
  /// Grain i's wall contacts are walls[wall_start[i] .. wall_start[i + 1]) (they are sorted
  /// by grain). Derived from walls: not stored in a checkpoint.
  std::vector<std::uint32_t> wall_start;

  /// Merges the pairs a rebuild found (sorted by (i, j)). A new pair gets law 0's initial
  /// state at kin_of(i, j, image); a kept contact missing from the list gets image_of(i, j).
  template <class KinOf, class ImageOf>
  void merge(const std::vector<neighbour_pair>& found, const typename model::params& params,
             KinOf&& kin_of, ImageOf&& image_of) {
    std::vector<pair_contact> out;
    out.reserve(found.size() + pairs.size() / 8);
    typename model::pools np;
    model::for_each_law([&](auto I) {
      constexpr std::size_t L = decltype(I)::value;
      np.template get<L>().reserve(L == 0 ? found.size() : pools.template get<L>().size());
    });
    auto key = [](std::uint32_t i, std::uint32_t j) {
      return (static_cast<std::uint64_t>(i) << 32) | j;
    };
    std::size_t a = 0, b = 0;
    while (a < found.size() || b < pairs.size()) {
      const std::uint64_t ka = a < found.size() ? key(found[a].i, found[a].j) : ~0ull;
      const std::uint64_t kb = b < pairs.size() ? key(pairs[b].i, pairs[b].j) : ~0ull;
      if (ka == kb && (!model::outlives_neighbours(pairs[b].h.model) || pairs[b].keep)) {
        pair_contact k = pairs[b];
        k.image = found[a].image;
        k.h = move_state(k.h, np);
        out.push_back(k);
        ++a;
        ++b;
      } else if (ka == kb) {
        // A contact its law let go (a deletable flat joint, theory §3.10) whose pieces are
        // still near: the pair restarts as a new contact of law 0.
        ++b;
      } else if (ka < kb) {
        pair_contact k;
        k.i = found[a].i;
        k.j = found[a].j;
        k.image = found[a].image;
        k.h = np.create(params, default_model_id, kin_of(k.i, k.j, k.image));
        out.push_back(k);
        ++a;
      } else {
        const pair_contact& old = pairs[b];
        if (old.keep) {
          pair_contact k = old;
          k.image = image_of(k.i, k.j);
          k.h = move_state(k.h, np);
          out.push_back(k);
        }
        ++b;
      }
    }
    pairs = std::move(out);
    pools = std::move(np);
  }

  /// The grain-wall contacts of a rebuild: grain i and wall w are in contact where
  /// near(i, w); a new contact starts in the state fresh(contact), an old one keeps its own.
  template <class Near, class Fresh>
  void merge_walls(std::uint32_t grains, std::uint32_t wall_count, Near&& near, Fresh&& fresh) {
    std::vector<wall_contact> out;
    std::vector<typename wall_law::state> st;
    std::size_t b = 0;  // old contacts are sorted by (ball, wall)
    for (std::uint32_t i = 0; i < grains; ++i) {
      for (std::uint32_t w = 0; w < wall_count; ++w) {
        const bool in = near(i, w);
        while (b < walls.size() && (walls[b].ball < i || (walls[b].ball == i && walls[b].wall < w)))
          ++b;
        const bool had = b < walls.size() && walls[b].ball == i && walls[b].wall == w;
        if (!in) continue;
        wall_contact k{i, w, had ? walls[b].active : std::uint8_t{0}};
        out.push_back(k);
        if (had) st.push_back(wall_states[b]);
        else st.push_back(fresh(k));
      }
    }
    walls = std::move(out);
    wall_states = std::move(st);
  }

  /// The per-grain lists of the current pairs, in contact order, and of the wall contacts.
  void build_lists(std::size_t grains) {
    build_wall_lists(grains);
    csr_start.assign(grains + 1, 0);
    for (const auto& k : pairs) {
      ++csr_start[k.i + 1];
      ++csr_start[k.j + 1];
    }
    for (std::size_t i = 0; i < grains; ++i) csr_start[i + 1] += csr_start[i];
    csr.resize(csr_start[grains]);
    std::vector<std::uint32_t> fill(csr_start.begin(), csr_start.end() - 1);
    for (std::uint32_t c = 0; c < pairs.size(); ++c) {
      csr[fill[pairs[c].i]++] = c;
      csr[fill[pairs[c].j]++] = c | piece2;
    }
  }

  void build_wall_lists(std::size_t grains) {
    wall_start.assign(grains + 1, 0);
    for (const auto& k : walls) ++wall_start[k.ball + 1];
    for (std::size_t i = 0; i < grains; ++i) wall_start[i + 1] += wall_start[i];
  }

  /// Result slots for every contact (new contacts start with none).
  void fit_results() {
    force.resize(pairs.size(), vec_t::Zero());
    moment1.resize(pairs.size(), zero_spin<Dim>());
    moment2.resize(pairs.size(), zero_spin<Dim>());
    events.resize(pairs.size(), contact_event::none);
    breaks.resize(pairs.size(), {0, 0});
    wall_force.resize(walls.size(), vec_t::Zero());
    wall_moment.resize(walls.size(), zero_spin<Dim>());
  }

  /// Per grain, the force the grains with removed[i] != 0 exerted on it at the last step.
  std::vector<vec_t> forces_from(const std::vector<std::uint8_t>& removed,
                                 std::size_t grains) const {
    std::vector<vec_t> carried(grains, vec_t::Zero());
    for (std::size_t c = 0; c < pairs.size(); ++c) {
      const auto& k = pairs[c];
      if (removed[k.i] && !removed[k.j]) carried[k.j] += force[c];
      if (removed[k.j] && !removed[k.i]) carried[k.i] -= force[c];
    }
    return carried;
  }

  /// Drops the contacts of removed grains and renumbers the others by map (old -> new grain
  /// index, -1 removed, order preserving: the contacts stay sorted).
  void renumber(const std::vector<std::int64_t>& map) {
    std::vector<std::uint8_t> kept(pairs.size());
    typename model::pools np;
    for (std::size_t c = 0; c < pairs.size(); ++c) {
      auto& k = pairs[c];
      kept[c] = map[k.i] >= 0 && map[k.j] >= 0 ? 1 : 0;
      if (!kept[c]) continue;
      k.i = static_cast<std::uint32_t>(map[k.i]);
      k.j = static_cast<std::uint32_t>(map[k.j]);
      k.h = move_state(k.h, np);
    }
    pools = std::move(np);
    keep_rows(pairs, kept);
    keep_rows(force, kept);
    keep_rows(moment1, kept);
    keep_rows(moment2, kept);
    keep_rows(events, kept);
    keep_rows(breaks, kept);
    std::vector<std::uint8_t> wkept(walls.size());
    for (std::size_t c = 0; c < walls.size(); ++c) {
      wkept[c] = map[walls[c].ball] >= 0 ? 1 : 0;
      if (wkept[c]) walls[c].ball = static_cast<std::uint32_t>(map[walls[c].ball]);
    }
    keep_rows(walls, wkept);
    keep_rows(wall_states, wkept);
    keep_rows(wall_force, wkept);
    keep_rows(wall_moment, wkept);
  }

  /// Installation (theory §3.9, §4): each pair with gap <= gap_max at kin_of(c) becomes a
  /// contact of the law assign(c), its state made by make(I, c, kinematics); an old state of
  /// law 0 assigned law 0 is kept. Returns the number of pairs within gap_max.
  template <class KinOf, class Assign, class Make>
  std::size_t install(double gap_max, KinOf&& kin_of, Assign&& assign, Make&& make) {
    std::size_t installed = 0;
    typename model::pools np;
    for (std::size_t c = 0; c < pairs.size(); ++c) {
      auto& k = pairs[c];
      const kin_t kin = kin_of(c);
      if (kin.gap > gap_max) {
        k.h = move_state(k.h, np);
        continue;
      }
      const model_id m = assign(c);
      model::check_id(m);
      if (m == default_model_id && k.h.model == default_model_id) {
        k.h = move_state(k.h, np);
      } else {
        k.h = model::dispatch(m, [&](auto I) {
          constexpr std::size_t L = decltype(I)::value;
          return np.template add<L>(make(I, c, kin));
        });
        k.keep = model::outlives_neighbours(m) ? 1 : 0;
        k.active = 1;  // evaluate at the next step whatever the gap
      }
      ++installed;
    }
    pools = std::move(np);
    return installed;
  }

  /// Bonds of contact c now and at installation (host contract).
  bond_counts bonds(std::size_t c) const {
    const contact_handle h = pairs[c].h;
    return model::dispatch(h.model, [&](auto I) {
      constexpr std::size_t L = decltype(I)::value;
      return model::template contract<L>::bonds(pools.template get<L>()[h.index]);
    });
  }

  std::array<std::size_t, model::count> per_law() const {
    std::array<std::size_t, model::count> n{};
    for (const auto& k : pairs) ++n[k.h.model];
    return n;
  }

  /// Every pair state of law L gets the friction mu[L] (host contract); wall states keep theirs.
  void set_friction(const std::array<double, model::count>& mu) {
    model::for_each_law([&](auto I) {
      constexpr std::size_t L = decltype(I)::value;
      for (auto& st : pools.template get<L>())
        st = model::template contract<L>::with_friction(st, mu[L]);
    });
  }

  /// The checkpoint fields of the contacts and their states (engine/checkpoint.hpp).
  template <class S, class A>
  static void fields(S& cs, A& a) {
    a.records(cs.pairs);
    model::for_each_law([&](auto I) {
      constexpr std::size_t L = decltype(I)::value;
      a.template states<typename model::template law<L>>(cs.pools.template get<L>());
    });
    a.records(cs.walls);
    a.template states<wall_law>(cs.wall_states);
  }
  /// The checkpoint fields of the last results and the per-grain lists.
  template <class S, class A>
  static void result_fields(S& cs, A& a) {
    a.vecs(cs.force); a.vecs(cs.moment1); a.vecs(cs.moment2); a(cs.events); a(cs.breaks);
    a.vecs(cs.wall_force); a.vecs(cs.wall_moment);
    a(cs.csr_start); a(cs.csr);
  }

 private:
  contact_handle move_state(contact_handle h, typename model::pools& to) const {
    return model::dispatch(h.model, [&](auto I) {
      constexpr std::size_t L = decltype(I)::value;
      return to.template add<L>(pools.template get<L>()[h.index]);
    });
  }

  template <class T>
  static void keep_rows(std::vector<T>& v, const std::vector<std::uint8_t>& keep) {
    std::size_t n = 0;
    for (std::size_t r = 0; r < v.size(); ++r)
      if (keep[r]) v[n++] = v[r];
    v.resize(n);
  }
};

}  // namespace rptdem::engine
