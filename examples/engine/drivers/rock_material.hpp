// drivers/rock_material.hpp: the examples' rock: the contact parameters of the LM + flat-joint
// hybrid and of its walls, set in one place for every driver, test and benchmark. It knows
// the laws' params; the engine itself (engine/) knows laws only through the host contract.
#pragma once

#include "rptdem/contact/material.hpp"
#include "rptdem/kinetics/rpt_params.hpp"

#include <concepts>
#include <cstddef>
#include <tuple>
#include <type_traits>

namespace rptdem::engine {

namespace detail {
/// The first of P... derived from Base.
template <class Base, class... P>
struct first_of_kind {};
template <class Base, class P, class... Rest>
struct first_of_kind<Base, P, Rest...>
    : std::conditional_t<std::derived_from<P, Base>, std::type_identity<P>,
                         first_of_kind<Base, Rest...>> {};

template <class Base, class Params>
struct params_of_kind;
template <class Base, class... P>
struct params_of_kind<Base, std::tuple<P...>> : first_of_kind<Base, P...> {
  static_assert((std::size_t{std::derived_from<P, Base>} + ...) == 1,
                "driver: the model needs exactly one law with params of this kind");
};
}  // namespace detail

/// The params of the one law of s's model whose params derive from Base (get by type, so a
/// driver binds the lm.* and fj.* keys whatever the order of its laws).
template <class Base, class Sim>
auto& params_of(Sim& s) {
  return std::get<typename detail::params_of_kind<Base, typename Sim::model::params>::type>(
      s.params);
}

/// The grain-grain LM and FJ materials, the RPT of all laws and the ball-wall friction.
struct rock_material {
  lm_material lm{};
  fj_material fj{};
  double wall_mu = 0.0;  ///< ball-wall friction coefficient [-]
  rpt_params rpt{};
};

/// Sets the LM, FJ and wall params of s from m (found by type, whatever the order of the
/// model's laws); walls take the LM's params with their own friction.
template <class Sim>
void set_rock(Sim& s, const rock_material& m) {
  auto& lm = params_of<linear_params_base>(s);
  set_material(lm, m.lm);
  lm.rpt = m.rpt;
  s.wall_params = lm;
  s.wall_params.mu = m.wall_mu;
  auto& fj = params_of<flat_joint_params_base>(s);
  set_material(fj, m.fj);
  fj.rpt = m.rpt;
}

}  // namespace rptdem::engine
