// engine/verlet_skin.hpp: when the neighbour list must be rebuilt (theory §5.1 step 3). Pairs
// are listed out to a Verlet skin; the list stays valid until a grain may have moved half the
// skin towards another, or a grain and a wall the whole skin towards each other, since the
// positions recorded at the last rebuild.
#pragma once

#include "engine/particles.hpp"
#include "engine/walls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

namespace rptdem::engine {

template <int Dim>
class verlet_skin {
 public:
  double skin() const { return skin_; }
  /// The cutoff of the next rebuild: the skin, or further while installation asks for it.
  double cutoff() const { return std::max(skin_, extra_); }
  /// Lists the pairs within gap too at the rebuilds until the next call (0: the skin only).
  void reach(double gap) { extra_ = gap; }

  /// No list yet, or the host asked for a rebuild.
  bool stale() const { return !built_ || need_; }
  /// The host changed the geometry: rebuild at the next step.
  void invalidate() { need_ = true; }
  /// The host knows its change left the list valid (e.g. growth within the skin).
  void keep() { need_ = false; }

  /// At the first rebuild: the host's skin, else 0.3 times the smallest radius.
  void choose(double host_skin, const std::vector<double>& radii) {
    if (!(skin_ <= 0.0)) return;
    if (host_skin > 0.0) {
      skin_ = host_skin;
      return;
    }
    double rmin = std::numeric_limits<double>::infinity();
    for (double r : radii) rmin = std::min(rmin, r);
    skin_ = std::isfinite(rmin) ? 0.3 * rmin : 0.0;
  }

  /// The grain centres at the last rebuild [m]; the cycle measures the grains' largest
  /// squared displacement from them while it drifts them (cycle::kick_drift).
  const std::vector<vec<Dim>>& reference() const { return x_ref_; }

  /// Whether grains or walls moved far enough since the last rebuild that a pair may have
  /// come within reach unlisted; moved2 is the largest squared grain displacement [m^2].
  bool used_up(double moved2, std::span<const wall_group<Dim>> groups) const {
    if (need_) return true;
    const double dp = std::sqrt(moved2);
    double dw = 0.0;
    for (std::size_t g = 0; g < groups.size(); ++g)
      dw = std::max(dw, (groups[g].displacement - wall_ref_[g]).norm());
    return 2.0 * dp > skin_ || dp + dw > skin_;
  }

  /// Records the positions of a rebuild.
  void mark(const particles<Dim>& P, std::span<const wall_group<Dim>> groups) {
    x_ref_ = P.x;
    wall_ref_.resize(groups.size());
    for (std::size_t g = 0; g < groups.size(); ++g) wall_ref_[g] = groups[g].displacement;
    built_ = true;
    need_ = false;
  }

  /// The checkpoint fields (engine/checkpoint.hpp), V = verlet_skin or const verlet_skin.
  template <class V, class A>
  static void fields(V& v, A& a) {
    a(v.skin_); a(v.extra_);
    a.flag(v.built_); a.flag(v.need_);
    a.vecs(v.x_ref_); a.vecs(v.wall_ref_);
  }

 private:
  double skin_ = 0.0;   ///< [m]
  double extra_ = 0.0;  ///< cutoff asked for beyond the skin [m]
  bool built_ = false;
  bool need_ = true;
  std::vector<vec<Dim>> x_ref_;     ///< grain centres at the last rebuild [m]
  std::vector<vec<Dim>> wall_ref_;  ///< group displacements at the last rebuild [m]
};

}  // namespace rptdem::engine
