// rptdem/hybrid/assignment.hpp: which contact law of a two-law hybrid each grain pair gets
// at genesis (theory §4, steps 1-3). Law 0 is the default law: contacts created after
// genesis get it, and so does a share `fraction` of the genesis pairs; law 1 gets the rest.
// (In the paper's hybrid law 0 is the LM, law 1 the bonded FJCM and fraction is r_LM.)
//
// Two deterministic, seeded policies, both functions of the unordered pair ids and the seed
// only, never of the order in which a host finds its contacts:
//  * pair_hash_assignment: an independent draw per pair, u = pair_uniform(i, j, seed) in
//    [0, 1), law 0 iff u < fraction. Local: any thread or MPI rank computes the same answer
//    for a pair without talking to anyone. The realised share is binomial around fraction.
//  * exact_fraction_assignment (theory §4 step 2): the candidate pairs, sorted by
//    (min id, max id), are shuffled by a seeded Fisher-Yates; the first round(fraction N) get
//    law 0. Exact share, but needs the whole candidate list in one place (genesis).
// Contacts created after genesis get law 0 (PFC's default slot; step 3).
#pragma once

#include "rptdem/core/parameter_error.hpp"
#include "rptdem/hybrid/pair_hash.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace rptdem {

/// Index of a law in a hybrid<Laws...> (the position of the law in the list).
using model_id = std::uint8_t;

/// Slot of the default law, also given to every contact created after genesis.
inline constexpr model_id default_model_id = 0;
/// Slot of the other law of a two-law assignment.
inline constexpr model_id alternate_model_id = 1;

/// A candidate contact: the ids of its two pieces (order irrelevant).
struct particle_pair {
  std::uint64_t i = 0;  ///< id of one piece [-]
  std::uint64_t j = 0;  ///< id of the other piece [-]
};

struct assignment_params {
  double fraction = 0.1;   ///< share of genesis pairs given law 0 [-] (the paper's r_LM, 10:90)
  std::uint64_t seed = 0;  ///< seed of the draw or shuffle [-]

  void validate() const { check::in_range("fraction", fraction, "-", 0.0, 1.0); }
};

/// Independent per-pair draw through the pair hash. Stateless apart from its parameters, so
/// it may be shared by threads.
class pair_hash_assignment {
 public:
  explicit pair_hash_assignment(const assignment_params& p) : p_(p) { p_.validate(); }

  /// The pair's uniform variate in [0, 1); symmetric in (i, j).
  double draw(std::uint64_t id_i, std::uint64_t id_j) const noexcept {
    return pair_uniform(id_i, id_j, p_.seed);
  }

  /// The law of the genesis contact between pieces id_i and id_j.
  model_id assign(std::uint64_t id_i, std::uint64_t id_j) const noexcept {
    return draw(id_i, id_j) < p_.fraction ? default_model_id : alternate_model_id;
  }

  /// The law of a contact created after genesis (theory §4 step 3).
  static constexpr model_id new_contact_model() noexcept { return default_model_id; }

  const assignment_params& params() const noexcept { return p_; }

 private:
  assignment_params p_;
};

/// Exactly round(fraction N) of N candidate pairs get law 0, chosen by a seeded shuffle of
/// the candidates sorted by (min id, max id).
class exact_fraction_assignment {
 public:
  explicit exact_fraction_assignment(const assignment_params& p) : p_(p) { p_.validate(); }

  /// Number of law-0 contacts among n candidates: round(fraction n), halves away from zero.
  std::size_t default_count(std::size_t n) const noexcept {
    return static_cast<std::size_t>(std::llround(p_.fraction * static_cast<double>(n)));
  }

  /// Writes the law of candidates[c] into out[c]. The result for a pair does not depend on
  /// the order of the candidates, nor on the order of i and j within a pair.
  /// Throws parameter_error if out is shorter than candidates, or if an unordered pair occurs
  /// twice (its two copies could not be told apart, so the answer would depend on order).
  void assign(std::span<const particle_pair> candidates, std::span<model_id> out) const {
    const std::size_t n = candidates.size();
    if (out.size() < n) {
      throw parameter_error("out.size", static_cast<double>(out.size()), "-",
                            "must be >= the number of candidates");
    }
    struct keyed {
      std::uint64_t lo, hi;
      std::size_t at;  // position in the caller's list
    };
    std::vector<keyed> keys(n);
    for (std::size_t c = 0; c < n; ++c) {
      const auto [i, j] = candidates[c];
      keys[c] = {std::min(i, j), std::max(i, j), c};
    }
    // Canonical order: the shuffle then acts on the same list whatever the input order.
    std::sort(keys.begin(), keys.end(), [](const keyed& a, const keyed& b) {
      return a.lo != b.lo ? a.lo < b.lo : a.hi < b.hi;
    });
    std::size_t duplicates = 0;
    for (std::size_t c = 1; c < n; ++c) {
      if (keys[c].lo == keys[c - 1].lo && keys[c].hi == keys[c - 1].hi) ++duplicates;
    }
    if (duplicates != 0) {
      throw parameter_error("candidates (duplicate pairs)", static_cast<double>(duplicates), "-",
                            "each unordered pair must occur once");
    }
    std::vector<std::size_t> order(n);
    for (std::size_t c = 0; c < n; ++c) order[c] = c;
    splitmix64 g(p_.seed);
    fisher_yates(std::span<std::size_t>(order), g);
    const std::size_t n_default = default_count(n);
    for (std::size_t t = 0; t < n; ++t) {
      out[keys[order[t]].at] = t < n_default ? default_model_id : alternate_model_id;
    }
  }

  std::vector<model_id> assign(std::span<const particle_pair> candidates) const {
    std::vector<model_id> out(candidates.size());
    assign(candidates, std::span<model_id>(out));
    return out;
  }

  /// The law of a contact created after genesis (theory §4 step 3).
  static constexpr model_id new_contact_model() noexcept { return default_model_id; }

  const assignment_params& params() const noexcept { return p_; }

 private:
  assignment_params p_;
};

}  // namespace rptdem
