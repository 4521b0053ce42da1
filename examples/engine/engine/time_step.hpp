// engine/time_step.hpp: the critical time step of theory §5.3: per grain, the translational
// and rotational stiffness of every listed contact (they can load before the next neighbour
// check) summed, dt_crit = min over grains of sqrt(m / k_tran) and sqrt(I / k_rot).
#pragma once

#include "engine/contact_set.hpp"
#include "engine/particles.hpp"

#include "rptdem/core/kinematics_builders.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace rptdem::engine {

/// dt_crit over the contacts of cs, with pair_kin(c) and wall_kin(wall contact) their
/// kinematics; +inf when nothing is stiff. A grain without contacts counts as touching its
/// own twin through law 0.
template <int Dim, class Model, class PairKin, class WallKin>
double critical_step(const particles<Dim>& P, const contact_set<Dim, Model>& cs,
                     const typename Model::params& params,
                     const typename Model::template law<0>::params& wall_params,
                     PairKin&& pair_kin, WallKin&& wall_kin) {
  using kin_t = contact_kinematics<Dim>;
  using wall_law = typename Model::template law<0>;
  const std::size_t n = P.size();
  std::vector<double> kt(n, 0.0), kr(n, 0.0);
  for (std::size_t c = 0; c < cs.pairs.size(); ++c) {
    const auto& k = cs.pairs[c];
    const kin_t kin = pair_kin(c);
    const step_stiffness s = Model::stiffness(params, k.h.model, kin);
    kt[k.i] += s.kn + s.ks;
    kt[k.j] += s.kn + s.ks;
    kr[k.i] += s.ks * kin.branch1.squaredNorm() + s.krot;
    kr[k.j] += s.ks * kin.branch2.squaredNorm() + s.krot;
  }
  for (const auto& k : cs.walls) {
    const kin_t kin = wall_kin(k);
    const auto s = host_traits<wall_law>::stiffness(wall_params, kin);
    kt[k.ball] += s.kn + s.ks;
    kr[k.ball] += s.ks * kin.branch1.squaredNorm() + s.krot;
  }
  double crit = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    double ktr = kt[i], krt = kr[i];
    if (!(ktr > 0.0)) {  // a free grain: as if it had one contact with its own twin
      ball<Dim> b{P.x[i], vec<Dim>::Zero(), zero_spin<Dim>(), P.r[i], P.mass[i]};
      ball<Dim> b2 = b;
      b2.position[0] += 2.0 * P.r[i];
      const kin_t kin = ball_ball<Dim>(b, b2, 0.0);
      const auto s = Model::stiffness(params, default_model_id, kin);
      ktr = s.kn + s.ks;
      krt = s.ks * P.r[i] * P.r[i];
    }
    if (ktr > 0.0) crit = std::min(crit, std::sqrt(P.mass[i] / ktr));
    if (krt > 0.0) crit = std::min(crit, std::sqrt(P.inertia[i] / krt));
  }
  return crit;
}

}  // namespace rptdem::engine
