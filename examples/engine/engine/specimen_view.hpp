// engine/specimen_view.hpp: the rows of a 2D specimen figure (io/specimen_plot.hpp) from a
// simulation's state: every grain with its displacement from a reference state, and every
// crack event of the run (the tally the crack counts of history.csv come from) drawn at the
// state's geometry.
#pragma once

#include "engine/contact_kinematics.hpp"

#include "io/specimen_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace rptdem::engine {

/// Grain index by id (ids are stable, engine/particles.hpp).
template <class Sim>
std::unordered_map<std::uint64_t, std::uint32_t> index_by_id(const Sim& s) {
  std::unordered_map<std::uint64_t, std::uint32_t> at;
  at.reserve(s.P.size());
  for (std::size_t i = 0; i < s.P.size(); ++i) at.emplace(s.P.id[i], static_cast<std::uint32_t>(i));
  return at;
}

/// Every grain of s, sorted by id, with u = x - x_ref of the grain with its id in `reference`
/// (minimum image along periodic axes); u = 0 when `reference` is empty, NaN for a grain it
/// lacks.
template <class Sim>
std::vector<io::specimen_grain> specimen_grains(const Sim& s,
                                                const std::vector<io::specimen_grain>& reference = {}) {
  static_assert(Sim::dim == 2, "the specimen figure is 2D");
  std::unordered_map<std::uint64_t, std::size_t> ref;
  for (std::size_t k = 0; k < reference.size(); ++k) ref.emplace(reference[k].id, k);
  std::vector<io::specimen_grain> g;
  g.reserve(s.P.size());
  for (std::size_t i = 0; i < s.P.size(); ++i) {
    io::specimen_grain p{s.P.id[i], s.P.x[i][0], s.P.x[i][1], s.P.r[i]};
    if (!reference.empty()) {
      const auto it = ref.find(p.id);
      double u[2] = {std::nan(""), std::nan("")};
      if (it != ref.end()) {
        const auto& q = reference[it->second];
        u[0] = p.x - q.x;
        u[1] = p.y - q.y;
        for (int a = 0; a < 2; ++a)
          if (s.dom.periodic[static_cast<std::size_t>(a)]) {
            const double l = s.dom.hi[a] - s.dom.lo[a];
            u[a] -= l * std::round(u[a] / l);
          }
      }
      p.ux = u[0];
      p.uy = u[1];
    }
    g.push_back(p);
  }
  std::sort(g.begin(), g.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return g;
}

/// Every crack event of s's run, in the order of the tally: a segment across the contact
/// plane of its two grains as they are now (centred at their mid-gap point, perpendicular to
/// the branch, as long as the smaller grain's diameter, a flat joint's width at lambda 1), or
/// at the position recorded at the break, with no length, if a grain is gone.
template <class Sim>
std::vector<io::specimen_crack> specimen_cracks(const Sim& s) {
  static_assert(Sim::dim == 2, "the specimen figure is 2D");
  const auto at = index_by_id(s);
  std::vector<io::specimen_crack> c;
  c.reserve(s.cracks().size());
  for (const auto& e : s.cracks()) {
    io::specimen_crack k{e.position[0], e.position[1], 0.0, 0.0, e.mode, e.count, e.id1, e.id2, e.t_rpt};
    const auto i = at.find(e.id1), j = at.find(e.id2);
    if (i != at.end() && j != at.end()) {
      const std::uint32_t a = i->second, b = j->second;
      const auto xj = (s.P.x[b] + s.dom.shift(nearest_image(s.dom, s.P.x[a], s.P.x[b]))).eval();
      const auto d = (xj - s.P.x[a]).eval();
      const double len = d.norm();
      const auto m = pair_point(s.P, a, b, xj);
      const double half = std::min(s.P.r[a], s.P.r[b]);
      k.x = m[0];
      k.y = m[1];
      if (len > 0.0) {
        k.half_dx = -d[1] / len * half;
        k.half_dy = d[0] / len * half;
      }
    }
    c.push_back(k);
  }
  return c;
}

}  // namespace rptdem::engine
