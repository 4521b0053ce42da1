// rptdem/hybrid/pair_hash.hpp: the portable randomness behind the hybrid assignment
// (theory §4; docs/hybrid.md): a 64-bit mixer for unordered particle pairs, a fixed
// generator, an unbiased bounded integer and a Fisher-Yates shuffle.
//
// Everything here is specified bit for bit, so an assignment is the same on every compiler,
// standard library, thread count and domain decomposition. That is why std::shuffle,
// std::uniform_int_distribution and std::hash are not used: their results are
// implementation-defined.
//   mixer:     the splitmix64 finaliser (Steele, Lea & Flood 2014, "Fast splittable
//              pseudorandom number generators", OOPSLA; constants of Stafford's "Mix13")
//   generator: splitmix64, a Weyl sequence of step 0x9e3779b97f4a7c15 through that finaliser
//   bounded:   rejection of the 2^64 mod n lowest outputs, then r mod n (exactly uniform)
//   shuffle:   Fisher-Yates / Durstenfeld, from the back
//   uniform:   the top 53 bits scaled by 2^-53, so [0, 1) holds every result exactly
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>

namespace rptdem {

/// The splitmix64 finaliser: a bijection of 64-bit words in which every input bit affects
/// every output bit (full avalanche), so consecutive particle ids give unrelated outputs.
constexpr std::uint64_t mix64(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// splitmix64: a tiny generator with a fixed, documented output sequence for each seed.
/// (Not for cryptography; it passes BigCrush, which is ample for assigning contact laws.)
class splitmix64 {
 public:
  using result_type = std::uint64_t;
  static constexpr std::uint64_t gamma = 0x9e3779b97f4a7c15ULL;  // 2^64 / golden ratio, odd

  constexpr explicit splitmix64(std::uint64_t seed) noexcept : x_(seed) {}
  static constexpr result_type min() noexcept { return 0; }
  static constexpr result_type max() noexcept { return ~result_type{0}; }

  constexpr result_type operator()() noexcept {
    x_ += gamma;
    return mix64(x_);
  }

 private:
  std::uint64_t x_;
};

/// A 64-bit word mapped to a double uniform in [0, 1): the top 53 bits times 2^-53.
constexpr double unit_interval(std::uint64_t bits) noexcept {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

/// The key of an unordered pair (i, j) under a seed: a function of (min, max, seed) only,
/// so hash_pair(i, j, s) == hash_pair(j, i, s). Each word passes through the mixer before the
/// next is folded in, so (a, b) and (b', a') with a ^ b == b' ^ a' do not collide
/// systematically, and nearby ids (a packing numbers neighbours closely) decorrelate.
constexpr std::uint64_t hash_pair(std::uint64_t i, std::uint64_t j, std::uint64_t seed) noexcept {
  const std::uint64_t lo = i < j ? i : j;
  const std::uint64_t hi = i < j ? j : i;
  // The added odd constant keeps zero away from the mixer's fixed point mix64(0) == 0.
  std::uint64_t h = mix64(seed + splitmix64::gamma);
  h = mix64((h ^ lo) + splitmix64::gamma);
  h = mix64((h ^ hi) + splitmix64::gamma);
  return h;
}

/// A double uniform in [0, 1) drawn from the unordered pair (i, j) and a seed.
constexpr double pair_uniform(std::uint64_t i, std::uint64_t j, std::uint64_t seed) noexcept {
  return unit_interval(hash_pair(i, j, seed));
}

/// An integer uniform in [0, n), n >= 1, without the modulo bias of r % n: the lowest
/// 2^64 mod n outputs are rejected, so each residue has exactly floor(2^64 / n) preimages.
/// Precondition: n >= 1 (n == 0 returns 0).
template <class Generator>
constexpr std::uint64_t bounded(Generator& g, std::uint64_t n) noexcept {
  if (n <= 1) return 0;
  const std::uint64_t threshold = (0 - n) % n;  // == 2^64 mod n
  for (;;) {
    const std::uint64_t r = g();
    if (r >= threshold) return r % n;
  }
}

/// Fisher-Yates shuffle: every permutation of v equally likely given a uniform generator;
/// the sequence of swaps is fixed by the generator's outputs alone.
template <class T, class Generator>
constexpr void fisher_yates(std::span<T> v, Generator& g) noexcept {
  for (std::size_t i = v.size(); i > 1; --i) {
    const std::size_t j = static_cast<std::size_t>(bounded(g, i));  // j in [0, i - 1]
    using std::swap;
    swap(v[i - 1], v[j]);
  }
}

}  // namespace rptdem
