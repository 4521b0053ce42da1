// Hybrid assignment policies (theory §4): the pair-hash draw and the exact fraction by
// seeded shuffle, against binomial statistics, published generator outputs and invariances.
#include <doctest/doctest.h>

#include "rptdem/hybrid/assignment.hpp"
#include "rptdem/hybrid/pair_hash.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <vector>

using namespace rptdem;

namespace {

// Pairs as a packing numbers them: each grain touches neighbours with nearby ids, the
// worst case for a weak hash. 20 000 grains x 5 neighbours on a 141-wide grid = 1e5 pairs.
std::vector<particle_pair> packing_pairs(std::uint64_t first = 0) {
  std::vector<particle_pair> v;
  constexpr std::uint64_t w = 141;
  for (std::uint64_t i = first; i < first + 20000; ++i) {
    for (std::uint64_t d : {std::uint64_t{1}, std::uint64_t{2}, w - 1, w, w + 1}) {
      v.push_back({i, i + d});
    }
  }
  return v;
}

// The test's own permutation of a list (order of discovery by some host).
template <class T>
void permute(std::vector<T>& v, std::uint64_t seed) {
  splitmix64 g(seed);
  fisher_yates(std::span<T>(v), g);
}

double sigma_binomial(double n, double p) { return std::sqrt(n * p * (1.0 - p)); }

}  // namespace

TEST_CASE("splitmix64 reproduces the published reference outputs") {
  // Rosetta Code "Pseudo-random numbers/Splitmix64", seed 1234567, and the seed-0 output
  // 0xe220a8397b1dcdaf of Vigna's splitmix64.c.
  splitmix64 g(1234567);
  const std::array<std::uint64_t, 5> want = {6457827717110365317ULL, 3203168211198807973ULL,
                                             9817491932198370423ULL, 4593380528125082431ULL,
                                             16408922859458223821ULL};
  for (std::uint64_t w : want) CHECK(g() == w);
  splitmix64 z(0);
  CHECK(z() == 0xe220a8397b1dcdafULL);
}

TEST_CASE("unit_interval maps 64-bit words into [0, 1) exactly") {
  CHECK(unit_interval(0) == 0.0);
  CHECK(unit_interval(~std::uint64_t{0}) < 1.0);
  CHECK(unit_interval(~std::uint64_t{0}) == 1.0 - 0x1.0p-53);
  CHECK(unit_interval(std::uint64_t{1} << 63) == 0.5);
}

TEST_CASE("hash_pair is symmetric and depends on the seed") {
  for (std::uint64_t i : {0ULL, 1ULL, 7ULL, 123456789ULL, ~0ULL}) {
    for (std::uint64_t j : {0ULL, 2ULL, 99ULL, 1ULL << 40}) {
      CHECK(hash_pair(i, j, 5) == hash_pair(j, i, 5));
      CHECK(hash_pair(i, j, 5) != hash_pair(i, j, 6));
    }
  }
  // (a, b) and (a ^ k, b ^ k) must not collide systematically (a hash folding a ^ b would),
  // unless they are the same unordered pair.
  std::size_t collisions = 0, compared = 0;
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const std::uint64_t a = i ^ 3, b = (i + 1) ^ 3;
    if (std::min(a, b) == i && std::max(a, b) == i + 1) continue;
    ++compared;
    if (hash_pair(i, i + 1, 0) == hash_pair(a, b, 0)) ++collisions;
  }
  CHECK(compared == 750);
  CHECK(collisions == 0);
}

TEST_CASE("pair-hash draw: realised LM fraction within 3 sigma of the binomial") {
  const auto pairs = packing_pairs();
  const double n = static_cast<double>(pairs.size());
  REQUIRE(pairs.size() == 100000);
  for (double p : {0.05, 0.10, 0.30, 0.50, 0.90}) {
    for (std::uint64_t seed : {0ULL, 1ULL, 42ULL, 0x8000000000000005ULL}) {
      const pair_hash_assignment a({p, seed});
      std::size_t lm = 0;
      for (const auto& q : pairs) lm += a.assign(q.i, q.j) == default_model_id ? 1 : 0;
      CAPTURE(p);
      CAPTURE(seed);
      CHECK(std::fabs(static_cast<double>(lm) - n * p) <= 3.0 * sigma_binomial(n, p));
    }
  }
}

TEST_CASE("pair-hash draw: fraction 0 gives no LM, fraction 1 only LM") {
  const auto pairs = packing_pairs();
  const pair_hash_assignment none({0.0, 9}), all({1.0, 9});
  for (const auto& q : pairs) {
    REQUIRE(none.assign(q.i, q.j) == alternate_model_id);
    REQUIRE(all.assign(q.i, q.j) == default_model_id);
  }
}

TEST_CASE("pair-hash draw: uniform variates, uncorrelated between neighbours and seeds") {
  const auto pairs = packing_pairs();
  const double n = static_cast<double>(pairs.size());
  const pair_hash_assignment a({0.3, 11}), b({0.3, 12});
  // Mean of U[0,1) draws: 1/2 with standard error sqrt(1/12 / n).
  double sum = 0.0;
  for (const auto& q : pairs) {
    const double u = a.draw(q.i, q.j);
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    sum += u;
  }
  CHECK(std::fabs(sum / n - 0.5) <= 3.0 * std::sqrt(1.0 / 12.0 / n));
  // Two seeds agree on a pair with probability p^2 + (1-p)^2 if independent.
  const double q_agree = 0.3 * 0.3 + 0.7 * 0.7;
  std::size_t agree = 0;
  for (const auto& q : pairs) agree += a.assign(q.i, q.j) == b.assign(q.i, q.j) ? 1 : 0;
  CHECK(std::fabs(static_cast<double>(agree) - n * q_agree) <= 3.0 * sigma_binomial(n, q_agree));
  // Pairs sharing a grain and with consecutive ids, (i, i+1) and (i+1, i+2), are both LM
  // with probability p^2 if independent.
  std::size_t both = 0;
  const std::uint64_t m = 100000;
  for (std::uint64_t i = 0; i < m; ++i) {
    both += (a.assign(i, i + 1) == default_model_id && a.assign(i + 1, i + 2) == default_model_id) ? 1 : 0;
  }
  const double md = static_cast<double>(m);
  CHECK(std::fabs(static_cast<double>(both) - md * 0.09) <= 3.0 * sigma_binomial(md, 0.09));
}

TEST_CASE("pair-hash draw: identical for any contact order, swapped (i, j) and split lists") {
  auto pairs = packing_pairs(1000000);
  const pair_hash_assignment a({0.1, 2024});
  std::map<std::pair<std::uint64_t, std::uint64_t>, model_id> reference;
  for (const auto& q : pairs) reference[{q.i, q.j}] = a.assign(q.i, q.j);
  // Another host: finds the contacts in another order, with pieces the other way round,
  // split across two "ranks" each with its own policy object.
  permute(pairs, 77);
  const pair_hash_assignment rank0({0.1, 2024}), rank1({0.1, 2024});
  std::size_t mismatches = 0;
  for (std::size_t c = 0; c < pairs.size(); ++c) {
    const auto& q = pairs[c];
    const auto& policy = c % 2 == 0 ? rank0 : rank1;
    if (policy.assign(q.j, q.i) != reference.at({q.i, q.j})) ++mismatches;
  }
  CHECK(mismatches == 0);
}

TEST_CASE("contacts created after genesis get model id 0 (the LM slot)") {
  CHECK(pair_hash_assignment::new_contact_model() == 0);
  CHECK(exact_fraction_assignment::new_contact_model() == 0);
  CHECK(default_model_id == 0);
}

TEST_CASE("fraction outside [0, 1] is a parameter_error naming fraction") {
  for (double bad : {-0.01, 1.01, std::nan(""), static_cast<double>(INFINITY)}) {
    CAPTURE(bad);
    try {
      pair_hash_assignment a({bad, 0});
      FAIL("no throw");
    } catch (const parameter_error& e) {
      CHECK(e.name() == "fraction");
    }
    CHECK_THROWS_AS(exact_fraction_assignment({bad, 0}), parameter_error);
  }
  CHECK_NOTHROW(pair_hash_assignment({0.0, 0}));
  CHECK_NOTHROW(exact_fraction_assignment({1.0, 0}));
}

TEST_CASE("bounded() is uniform on [0, n)") {
  // Chi-square with 5 degrees of freedom; the 0.999 quantile is 20.52.
  splitmix64 g(3);
  constexpr std::uint64_t n = 6;
  constexpr int draws = 600000;
  std::array<int, n> hist{};
  for (int k = 0; k < draws; ++k) {
    const std::uint64_t r = bounded(g, n);
    REQUIRE(r < n);
    ++hist[r];
  }
  const double e = static_cast<double>(draws) / n;
  double chi2 = 0.0;
  for (int h : hist) chi2 += (h - e) * (h - e) / e;
  CHECK(chi2 < 20.52);
  CHECK(bounded(g, 1) == 0);
  // A bound just above 2^63 rejects almost half the words; results must stay below it.
  const std::uint64_t big = (std::uint64_t{1} << 63) + 12345;
  for (int k = 0; k < 1000; ++k) REQUIRE(bounded(g, big) < big);
}

TEST_CASE("fisher_yates makes all 24 permutations of 4 items equally likely") {
  // Chi-square with 23 degrees of freedom; the 0.999 quantile is 49.73. The classic
  // "swap with any position" bug (4^4 = 256 equally likely paths onto 24 permutations) is
  // far outside it.
  splitmix64 g(8);
  std::map<std::array<int, 4>, int> hist;
  constexpr int shuffles = 240000;
  for (int k = 0; k < shuffles; ++k) {
    std::array<int, 4> v = {0, 1, 2, 3};
    fisher_yates(std::span<int>(v), g);
    ++hist[v];
  }
  CHECK(hist.size() == 24);
  const double e = shuffles / 24.0;
  double chi2 = 0.0;
  for (const auto& [perm, h] : hist) chi2 += (h - e) * (h - e) / e;
  CHECK(chi2 < 49.73);
}

TEST_CASE("exact fraction: exactly round(p N) pairs get the LM") {
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{1000},
                        std::size_t{100001}}) {
    std::vector<particle_pair> pairs;
    for (std::size_t c = 0; c < n; ++c) pairs.push_back({3 * c + 1, 3 * c + 5});
    for (double p : {0.0, 0.05, 0.10, 0.30, 0.50, 1.0}) {
      const exact_fraction_assignment a({p, 17});
      const auto ids = a.assign(pairs);
      REQUIRE(ids.size() == n);
      const auto lm = static_cast<std::size_t>(std::count(ids.begin(), ids.end(), default_model_id));
      const auto fj = static_cast<std::size_t>(std::count(ids.begin(), ids.end(), alternate_model_id));
      CAPTURE(n);
      CAPTURE(p);
      CHECK(lm + fj == n);
      CHECK(static_cast<double>(lm) == std::round(p * static_cast<double>(n)));
    }
  }
  // Halves round away from zero: 0.5 * 7 = 3.5 -> 4.
  CHECK(exact_fraction_assignment({0.5, 0}).default_count(7) == 4);
}

TEST_CASE("exact fraction: independent of candidate order and of (i, j) orientation") {
  auto pairs = packing_pairs();
  const exact_fraction_assignment a({0.1, 99});
  const auto ids = a.assign(pairs);
  std::map<std::pair<std::uint64_t, std::uint64_t>, model_id> reference;
  for (std::size_t c = 0; c < pairs.size(); ++c) reference[{pairs[c].i, pairs[c].j}] = ids[c];
  for (std::uint64_t order_seed : {1ULL, 2ULL}) {
    auto other = pairs;
    permute(other, order_seed);
    for (std::size_t c = 0; c < other.size(); c += 2) std::swap(other[c].i, other[c].j);
    const auto ids2 = a.assign(other);
    std::size_t mismatches = 0;
    for (std::size_t c = 0; c < other.size(); ++c) {
      const auto lo = std::min(other[c].i, other[c].j), hi = std::max(other[c].i, other[c].j);
      if (ids2[c] != reference.at({lo, hi})) ++mismatches;
    }
    CHECK(mismatches == 0);
  }
  // A different seed chooses a different set (same size).
  const auto ids3 = exact_fraction_assignment({0.1, 100}).assign(pairs);
  CHECK(std::count(ids3.begin(), ids3.end(), default_model_id) ==
        std::count(ids.begin(), ids.end(), default_model_id));
  std::size_t differ = 0;
  for (std::size_t c = 0; c < ids.size(); ++c) differ += ids[c] != ids3[c] ? 1 : 0;
  // Two independent k-subsets of N differ on 2 (k - X) pairs, X hypergeometric with mean
  // k^2/N and variance k (k/N) (1 - k/N) (N - k)/(N - 1).
  const double n = static_cast<double>(ids.size());
  const double k = 0.1 * n;
  const double mean = 2.0 * (k - k * k / n);
  const double sd = 2.0 * std::sqrt(k * (k / n) * (1.0 - k / n) * (n - k) / (n - 1.0));
  CHECK(std::fabs(static_cast<double>(differ) - mean) <= 3.0 * sd);
}

TEST_CASE("exact fraction: every pair is equally likely to be an LM across seeds") {
  // 10 candidates, 3 LM each time: P(pair c is LM) = 0.3 for every c if the shuffle is fair.
  std::vector<particle_pair> pairs;
  for (std::uint64_t c = 0; c < 10; ++c) pairs.push_back({c, c + 1});
  constexpr int seeds = 20000;
  std::array<int, 10> lm{};
  for (int s = 0; s < seeds; ++s) {
    const auto ids = exact_fraction_assignment({0.3, static_cast<std::uint64_t>(s)}).assign(pairs);
    for (std::size_t c = 0; c < 10; ++c) lm[c] += ids[c] == default_model_id ? 1 : 0;
  }
  for (int h : lm) CHECK(std::fabs(h - 0.3 * seeds) <= 4.0 * sigma_binomial(seeds, 0.3));
}

TEST_CASE("exact fraction: duplicate pairs and a short output are parameter errors") {
  const exact_fraction_assignment a({0.5, 1});
  const std::vector<particle_pair> dup = {{1, 2}, {3, 4}, {2, 1}};
  CHECK_THROWS_AS(a.assign(dup), parameter_error);
  const std::vector<particle_pair> ok = {{1, 2}, {3, 4}};
  std::array<model_id, 1> out{};
  CHECK_THROWS_AS(a.assign(ok, std::span<model_id>(out)), parameter_error);
}
