// engine/material.hpp: one rock's contact parameters for the engine's hybrid (law 0 the LM,
// law 1 the flat joint) and its walls, set in one place for every driver, test and benchmark.
#pragma once

#include "rptdem/contact/material.hpp"
#include "rptdem/kinetics/rpt_params.hpp"

#include <tuple>

namespace rptdem::engine {

/// The grain-grain LM and FJ materials, the RPT of all laws and the ball-wall friction.
struct rock_material {
  lm_material lm{};
  fj_material fj{};
  double wall_mu = 0.0;  ///< ball-wall friction coefficient [-]
  rpt_params rpt{};
};

/// Sets the LM (law 0), FJ (law 1) and wall params of s from m; walls take the LM's params
/// with their own friction.
template <class Sim>
void set_rock(Sim& s, const rock_material& m) {
  auto& lm = std::get<0>(s.params);
  set_material(lm, m.lm);
  lm.rpt = m.rpt;
  s.wall_params = lm;
  s.wall_params.mu = m.wall_mu;
  auto& fj = std::get<1>(s.params);
  set_material(fj, m.fj);
  fj.rpt = m.rpt;
}

}  // namespace rptdem::engine
