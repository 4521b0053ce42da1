// engine/reduce.hpp: sums whose result does not depend on the thread count. The index range
// is cut into fixed blocks (independent of threads); each block is summed in order, then the
// block sums are added in block order. Max/min are exact in any order and need no blocks.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rptdem::engine {

/// Small enough that the contact loop of a 10k-grain sample has about a hundred blocks to
/// share between threads (with 1024, 27 blocks split 14:13, a 7 % imbalance on 2 threads).
inline constexpr std::size_t reduce_block = 256;

/// Steps of fewer grains and contacts than this run on one thread: OpenMP's fork/join costs
/// more than their loops do (engine/thread_team.hpp). Results do not depend on it (every sum
/// has a fixed order); tests lower it to exercise the threaded paths on small samples.
inline std::int64_t omp_min_items = 4096;

inline std::size_t block_count(std::size_t n) { return (n + reduce_block - 1) / reduce_block; }

/// Sum of N quantities f(i, acc) over i in [0, n), deterministic, on up to `threads` threads.
/// f adds its terms into acc.
template <std::size_t N, class F>
std::array<double, N> fixed_order_sum(std::size_t n, int threads, F&& f) {
  const std::size_t nb = block_count(n);
  std::vector<std::array<double, N>> part(nb);
  const auto nbi = static_cast<std::int64_t>(nb);
#pragma omp parallel for schedule(static) num_threads(threads) \
    if (threads > 1 && static_cast<std::int64_t>(n) >= omp_min_items)
  for (std::int64_t b = 0; b < nbi; ++b) {
    std::array<double, N> acc{};
    const std::size_t lo = static_cast<std::size_t>(b) * reduce_block;
    const std::size_t hi = lo + reduce_block < n ? lo + reduce_block : n;
    for (std::size_t i = lo; i < hi; ++i) f(i, acc);
    part[static_cast<std::size_t>(b)] = acc;
  }
  std::array<double, N> total{};
  for (const auto& p : part)
    for (std::size_t k = 0; k < N; ++k) total[k] += p[k];
  return total;
}

}  // namespace rptdem::engine
