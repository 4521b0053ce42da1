// engine/cell_grid.hpp: neighbour pairs by a cell grid with a Verlet skin (docs/engine.md).
// Pairs (i < j) with gap < cutoff are listed sorted by (i, j) whatever the thread count:
// a count pass and a fill pass write disjoint slices, and each slice is sorted by j.
// Periodic axes are supported (image codes), so the engine can run the LAMMPS benchmark
// packing exactly as LAMMPS does.
#pragma once

#include "engine/reduce.hpp"
#include "rptdem/core/vec.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace rptdem::engine {

/// The simulation box: bounds and, per axis, periodicity. Non-periodic bounds are only used
/// for periodic wrapping and output; walls do the confining.
template <int Dim>
struct domain {
  vec<Dim> lo = vec<Dim>::Zero();
  vec<Dim> hi = vec<Dim>::Zero();
  std::array<bool, Dim> periodic{};

  bool any_periodic() const {
    for (bool p : periodic) if (p) return true;
    return false;
  }
  /// Shift vector of image code c (per axis offset o in {-1, 0, 1}, code = sum (o+1) 3^a).
  vec<Dim> shift(std::uint8_t c) const {
    vec<Dim> s = vec<Dim>::Zero();
    int code = c;
    for (int a = 0; a < Dim; ++a) {
      const int o = code % 3 - 1;
      code /= 3;
      s[a] = o * (hi[a] - lo[a]);
    }
    return s;
  }
  static constexpr std::uint8_t no_shift = Dim == 2 ? 4 : 13;  // all offsets 0
  /// Wrap a point into the box along periodic axes.
  void wrap(vec<Dim>& x) const {
    for (int a = 0; a < Dim; ++a) {
      if (!periodic[static_cast<std::size_t>(a)]) continue;
      const double l = hi[a] - lo[a];
      while (x[a] < lo[a]) x[a] += l;
      while (x[a] >= hi[a]) x[a] -= l;
    }
  }
};

struct neighbour_pair {
  std::uint32_t i, j;
  std::uint8_t image;  ///< domain image code of j as seen from i
};

/// All pairs with D - R_i - R_j < cutoff, sorted by (i, j), on up to `threads` threads.
template <int Dim>
std::vector<neighbour_pair> find_pairs(const std::vector<vec<Dim>>& x, const std::vector<double>& r,
                                       const domain<Dim>& dom, double cutoff, int threads) {
  const std::size_t n = x.size();
  std::vector<neighbour_pair> out;
  if (n < 2) return out;
  double rmax = 0.0;
  for (double ri : r) rmax = std::max(rmax, ri);
  const double cell = 2.0 * rmax + cutoff;
  vec<Dim> lo, hi;
  std::array<int, Dim> nc{};
  for (int a = 0; a < Dim; ++a) {
    const auto au = static_cast<std::size_t>(a);
    if (dom.periodic[au]) {
      lo[a] = dom.lo[a];
      hi[a] = dom.hi[a];
      nc[au] = static_cast<int>(std::floor((hi[a] - lo[a]) / cell));
      if (nc[au] < 3) throw std::invalid_argument("engine: periodic box shorter than 3 cells");
    } else {
      lo[a] = x[0][a];
      hi[a] = x[0][a];
      for (const auto& p : x) { lo[a] = std::min(lo[a], p[a]); hi[a] = std::max(hi[a], p[a]); }
      nc[au] = std::max(1, static_cast<int>(std::floor((hi[a] - lo[a]) / cell)) + 1);
    }
  }
  // Cell sizes: periodic axes divide the box exactly; open axes use `cell`.
  vec<Dim> cs;
  for (int a = 0; a < Dim; ++a) {
    const auto au = static_cast<std::size_t>(a);
    cs[a] = dom.periodic[au] ? (hi[a] - lo[a]) / nc[au] : cell;
  }
  auto cell_coord = [&](const vec<Dim>& p, int a) {
    const auto au = static_cast<std::size_t>(a);
    int c = static_cast<int>(std::floor((p[a] - lo[a]) / cs[a]));
    return std::clamp(c, 0, nc[au] - 1);
  };
  std::size_t ncell = 1;
  for (int a = 0; a < Dim; ++a) ncell *= static_cast<std::size_t>(nc[static_cast<std::size_t>(a)]);
  std::vector<std::uint32_t> cell_of(n);
  std::vector<std::uint32_t> start(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t c = 0, stride = 1;
    for (int a = 0; a < Dim; ++a) {
      c += static_cast<std::size_t>(cell_coord(x[i], a)) * stride;
      stride *= static_cast<std::size_t>(nc[static_cast<std::size_t>(a)]);
    }
    cell_of[i] = static_cast<std::uint32_t>(c);
    ++start[c + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  std::vector<std::uint32_t> members(n);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) members[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }

  // Visit the neighbours j > i of particle i; f(j, image) for each pair within cutoff.
  auto visit = [&](std::size_t i, auto&& f) {
    std::array<int, Dim> ci{};
    {
      std::size_t c = cell_of[i];
      for (int a = 0; a < Dim; ++a) {
        const auto au = static_cast<std::size_t>(a);
        ci[au] = static_cast<int>(c % static_cast<std::size_t>(nc[au]));
        c /= static_cast<std::size_t>(nc[au]);
      }
    }
    constexpr int nnb = Dim == 2 ? 9 : 27;
    for (int k = 0; k < nnb; ++k) {
      int kk = k;
      std::size_t c = 0, stride = 1;
      int image = 0, istride = 1;
      bool ok = true;
      for (int a = 0; a < Dim; ++a) {
        const auto au = static_cast<std::size_t>(a);
        const int o = kk % 3 - 1;
        kk /= 3;
        int cc = ci[au] + o;
        int img = 0;
        if (cc < 0 || cc >= nc[au]) {
          if (!dom.periodic[au]) { ok = false; break; }
          img = cc < 0 ? -1 : 1;
          cc -= img * nc[au];
        }
        // With a single open-axis cell every offset other than 0 is out of range (above).
        c += static_cast<std::size_t>(cc) * stride;
        stride *= static_cast<std::size_t>(nc[au]);
        image += (img + 1) * istride;
        istride *= 3;
      }
      if (!ok) continue;
      const vec<Dim> sh = dom.shift(static_cast<std::uint8_t>(image));
      for (std::uint32_t m = start[c]; m < start[c + 1]; ++m) {
        const std::uint32_t j = members[m];
        if (j <= i) continue;
        const vec<Dim> d = x[j] + sh - x[i];
        const double lim = r[i] + r[j] + cutoff;
        if (d.squaredNorm() < lim * lim) f(j, static_cast<std::uint8_t>(image));
      }
    }
  };

  std::vector<std::uint32_t> count(n + 1, 0);
  const auto ni = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads) \
    if (threads > 1 && ni >= omp_min_items)
  for (std::int64_t ii = 0; ii < ni; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    std::uint32_t k = 0;
    visit(i, [&](std::uint32_t, std::uint8_t) { ++k; });
    count[i + 1] = k;
  }
  for (std::size_t i = 0; i < n; ++i) count[i + 1] += count[i];
  out.resize(count[n]);
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads) \
    if (threads > 1 && ni >= omp_min_items)
  for (std::int64_t ii = 0; ii < ni; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    std::uint32_t k = count[i];
    visit(i, [&](std::uint32_t j, std::uint8_t img) {
      out[k++] = neighbour_pair{static_cast<std::uint32_t>(i), j, img};
    });
    std::sort(out.begin() + count[i], out.begin() + count[i + 1],
              [](const neighbour_pair& a, const neighbour_pair& b) { return a.j < b.j; });
  }
  return out;
}

}  // namespace rptdem::engine
