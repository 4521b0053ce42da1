// engine/wall_set.hpp: the walls of a simulation and the rigid groups that move them
// (engine/walls.hpp, theory §5.4): every wall belongs to one group; each step the groups take
// their servo velocities from the last forces and carry their walls along.
#pragma once

#include "engine/walls.hpp"

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rptdem::engine {

template <int Dim>
class wall_set {
 public:
  std::uint32_t add_group(std::string name) {
    wall_group<Dim> g;
    g.name = std::move(name);
    groups_.push_back(g);
    return static_cast<std::uint32_t>(groups_.size() - 1);
  }
  std::uint32_t add_wall(wall<Dim> w) {
    if (w.group >= groups_.size()) throw std::invalid_argument("engine: wall group does not exist");
    walls_.push_back(std::move(w));
    return static_cast<std::uint32_t>(walls_.size() - 1);
  }

  std::span<wall<Dim>> walls() { return walls_; }
  std::span<const wall<Dim>> walls() const { return walls_; }
  std::span<wall_group<Dim>> groups() { return groups_; }
  std::span<const wall_group<Dim>> groups() const { return groups_; }
  /// Group g; throws std::out_of_range for a group that does not exist.
  wall_group<Dim>& group(std::size_t g) { return groups_.at(g); }
  const wall_group<Dim>& group(std::size_t g) const { return groups_.at(g); }
  /// The velocity wall w moves at (its group's) [m/s].
  const vec<Dim>& velocity_of(const wall<Dim>& w) const { return groups_[w.group].velocity; }

  /// Step 2 of the cycle: servo velocities from the last step's forces, then every group and
  /// its walls move by h times that velocity.
  void move(double h) {
    for (auto& g : groups_) {
      g.update_velocity(h);
      g.displacement += h * g.velocity;
    }
    for (auto& w : walls_) w.origin += h * groups_[w.group].velocity;
  }

  /// Clears what the contacts add to the groups each step: force, stiffness, contact count.
  void clear_loads() {
    for (auto& g : groups_) {
      g.force.setZero();
      g.stiffness.setZero();
      g.contacts = 0;
    }
  }

  /// The checkpoint fields (engine/checkpoint.hpp), W = wall_set or const wall_set: the
  /// walls' origins and the groups' drive and motion.
  template <class W, class A>
  static void fields(W& ws, A& a) {
    a.count(ws.walls_.size() * Dim, "wall coordinate");  // the walls' origins, flat
    for (auto& wl : ws.walls_)
      for (int k = 0; k < Dim; ++k) a(wl.origin[k]);
    a.count(ws.groups_.size(), "wall group");
    for (auto& g : ws.groups_) {
      for (auto& x : g.axis) a.record(x);
      for (int k = 0; k < Dim; ++k) {
        a(g.velocity[k]); a(g.displacement[k]); a(g.force[k]); a(g.stiffness[k]);
      }
      a(g.contacts);
    }
  }

 private:
  std::vector<wall<Dim>> walls_;
  std::vector<wall_group<Dim>> groups_;
};

}  // namespace rptdem::engine
