// engine/install.hpp: installation of the bonded material after genesis (theory §3.9, 4):
// every grain pair with contact gap g_c <= g_i gets a contact; the hybrid assignment
// (rptdem/hybrid/assignment.hpp, exact fraction or pair hash, the share r_LM of law 0 and
// seed from the config) chooses law 0 (the LM of the paper's hybrid) or the bonding law (its
// flat joint). A bond's kind (bonded / gapped / slit with fractions phi_B, phi_G) and
// strengths (normal around the law's means, truncated > 0) are drawn per pair from the pair
// hash, so they do not depend on contact order or thread count; the law makes the bond from
// them through the host contract (rptdem::BondingLaw). A bond replacing a loaded contact
// starts with its force (PFC "initialize force"), so an equilibrated sample stays at rest.
#pragma once

#include "engine/simulation.hpp"

#include "rptdem/core/host_contract.hpp"
#include "rptdem/hybrid/assignment.hpp"
#include "rptdem/hybrid/pair_hash.hpp"

#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

namespace rptdem::engine {

struct install_spec {
  double gap = 0.0;              ///< installation gap g_i [m]
  double lm_fraction = 0.1;      ///< r_LM [-] (theory §4)
  std::uint64_t seed = 1;        ///< seed of the assignment and of the draws
  bool exact_fraction = true;    ///< exact fraction by seeded shuffle, else pair-hash draws
  double phi_bonded = 0.9;       ///< phi_B [-]
  double phi_gapped = 0.0;       ///< phi_G [-]; slit = 1 - phi_B - phi_G
  double sigma_c_sd = 0.0;       ///< standard deviation of sigma_c [Pa] (mean: the law's)
  double coh_sd = 0.0;           ///< standard deviation of c [Pa]
  bool init_force = true;        ///< bonded/slit bonds start with the replaced contact's force

  void validate() const {
    check::non_negative("install.gap", gap, "m");
    check::in_range("install.lm_fraction", lm_fraction, "-", 0.0, 1.0);
    check::in_range("install.phi_bonded", phi_bonded, "-", 0.0, 1.0);
    check::in_range("install.phi_gapped", phi_gapped, "-", 0.0, 1.0 - phi_bonded);
    check::non_negative("install.sigma_c_sd", sigma_c_sd, "Pa");
    check::non_negative("install.coh_sd", coh_sd, "Pa");
  }

  /// The kind of a bond whose pair drew u in [0, 1): bonded below phi_B, then gapped.
  bond_kind kind_of(double u) const {
    return u < phi_bonded ? bond_kind::bonded
                          : (u < phi_bonded + phi_gapped ? bond_kind::gapped : bond_kind::slit);
  }
};

/// A standard normal variate of the unordered pair (i, j) and a stream number (Box-Muller
/// on two pair-hash uniforms).
inline double pair_normal(std::uint64_t i, std::uint64_t j, std::uint64_t seed,
                          std::uint64_t stream) {
  const double u1 = pair_uniform(i, j, mix64(seed + 0x1000 * (stream + 1)));
  const double u2 = pair_uniform(i, j, mix64(seed + 0x1000 * (stream + 1) + 1));
  const double r = std::sqrt(-2.0 * std::log(1.0 - u1));  // 1 - u1 in (0, 1]
  return r * std::cos(2.0 * 3.14159265358979323846 * u2);
}

/// A normal draw truncated at > 0 by redrawing on further streams (bounded: then the mean).
inline double positive_normal(double mean, double sd, std::uint64_t i, std::uint64_t j,
                              std::uint64_t seed, std::uint64_t stream) {
  if (!(sd > 0.0)) return mean;
  for (std::uint64_t k = 0; k < 16; ++k) {
    const double v = mean + sd * pair_normal(i, j, seed, stream * 16 + k);
    if (v > 0.0) return v;
  }
  return mean;
}

/// Pairs within g_i, those left to law 0 (lm) and the bonds by kind.
struct install_report {
  std::size_t candidates = 0, lm = 0, bonded = 0, gapped = 0, slit = 0;

  void count(bond_kind k) {
    (k == bond_kind::bonded ? bonded : (k == bond_kind::gapped ? gapped : slit))++;
  }
};

/// Installs the bonded material: the pairs the assignment gives law 0 keep their law-0
/// contact; the others become bonds of law B (by default the assignment's other law), which
/// must be a rptdem::BondingLaw.
template <std::size_t B = alternate_model_id, class Sim>
install_report install_hybrid(Sim& s, const install_spec& spec) {
  spec.validate();
  using model = typename Sim::model;
  using bond_law = typename model::template law<B>;
  static_assert(BondingLaw<bond_law>, "install_hybrid: law B must be a rptdem::BondingLaw");
  using contract = host_traits<bond_law>;
  // The candidates (g_c <= g_i), for the assignment policy.
  s.rebuild_within(spec.gap);
  s.compute_forces();  // law-0 forces to hand over
  std::vector<particle_pair> cand;
  std::vector<std::size_t> where;
  const auto contacts = s.contacts();
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    if (s.pair_kinematics(c).gap <= spec.gap) {
      cand.push_back({s.P.id[contacts[c].i], s.P.id[contacts[c].j]});
      where.push_back(c);
    }
  }
  assignment_params ap{spec.lm_fraction, spec.seed};
  std::vector<model_id> law(cand.size());
  if (spec.exact_fraction) {
    exact_fraction_assignment(ap).assign(std::span<const particle_pair>(cand), std::span<model_id>(law));
  } else {
    pair_hash_assignment a(ap);
    for (std::size_t k = 0; k < cand.size(); ++k) law[k] = a.assign(cand[k].i, cand[k].j);
  }
  // Per contact index: the assigned law (the install() callback sees contact indices).
  std::vector<model_id> by_contact(contacts.size(), default_model_id);
  for (std::size_t k = 0; k < cand.size(); ++k) by_contact[where[k]] = law[k] == default_model_id ? default_model_id : static_cast<model_id>(B);
  std::vector<vec<Sim::dim>> force(contacts.size());
  for (std::size_t c = 0; c < contacts.size(); ++c) force[c] = s.contact_force(c);

  install_report rep;
  rep.candidates = cand.size();
  const auto& bp = std::get<B>(s.params);
  const bond_install<Sim::dim> mean = contract::bond_defaults(bp);
  for (auto m : law) rep.lm += m == default_model_id ? 1 : 0;
  auto assign = [&](std::size_t c) { return by_contact[c]; };
  auto make = [&](auto I, std::size_t c, const auto& kin) {
    constexpr std::size_t L = decltype(I)::value;
    if constexpr (L == B) {
      const auto& k = s.contacts()[c];  // the list install() rebuilt
      const std::uint64_t id1 = s.P.id[k.i], id2 = s.P.id[k.j];
      bond_install<Sim::dim> bond = mean;
      bond.kind = spec.kind_of(pair_uniform(id1, id2, mix64(spec.seed ^ 0x7479706573ull)));  // "types"
      bond.tensile_strength = positive_normal(mean.tensile_strength, spec.sigma_c_sd, id1, id2, spec.seed, 1);
      bond.cohesion = positive_normal(mean.cohesion, spec.coh_sd, id1, id2, spec.seed, 2);
      if (spec.init_force && bond.kind != bond_kind::gapped) bond.force = force[c];
      rep.count(bond.kind);
      return contract::bond(bp, kin, bond);
    } else {
      return model::template law<L>::initial(std::get<L>(s.params), kin);
    }
  };
  // install() rebuilds from the same positions with the same cutoff: the same contact list.
  const std::size_t n_before = contacts.size();
  s.install(spec.gap, assign, make);
  if (s.contacts().size() != n_before) throw std::logic_error("engine: contact list changed during installation");
  return rep;
}

}  // namespace rptdem::engine
