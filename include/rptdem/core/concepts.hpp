// rptdem/core/concepts.hpp: what a contact law, a rate law and a kinetics policy provide.
// A new law is one header plus one instantiation of the conformance tests.
#pragma once

#include "rptdem/core/kinematics.hpp"
#include "rptdem/kinetics/rate_laws.hpp"
#include "rptdem/kinetics/rpt_params.hpp"

#include <concepts>
#include <type_traits>

namespace rptdem {

/// A rate law: forward, inverse and the exact one-step relaxation (kinetics/rate_laws.hpp).
template <class L>
concept RateLaw = requires(const rpt_params& p, double x) {
  { L::rate(p, x) } -> std::convertible_to<double>;
  { L::inverse(p, x) } -> std::convertible_to<double>;
  { L::relax(p, x, x) } -> std::convertible_to<double>;
  { L::drop(p, x, x) } -> std::convertible_to<double>;
  { L::step(p, x, x) } -> std::same_as<relax_step>;
};

/// A kinetics policy of a frictional unit (kinetics/rpt.hpp).
template <class K>
concept Kinetics = requires(const typename K::params& p, double x) {
  { K::enabled } -> std::convertible_to<bool>;
  { K::friction(p, x, x, x, x) } -> std::convertible_to<double>;
  K::relax(p, x, x, x, x, x);
  p.validate();
};

/// A contact law: a stateless type with params, state and result, whose evaluate() is pure.
template <class L>
concept ContactLaw = requires(const typename L::params& p, const typename L::state& s,
                              const contact_kinematics<L::dim>& k) {
  requires std::is_trivially_copyable_v<typename L::state>;
  { L::initial(p, k) } -> std::same_as<typename L::state>;
  { L::evaluate(p, s, k) } -> std::same_as<typename L::result>;
  { L::evaluate(p, s, k).next } -> std::convertible_to<typename L::state>;
  L::evaluate(p, s, k).force;
  L::evaluate(p, s, k).events;
  p.validate();
};

}  // namespace rptdem
