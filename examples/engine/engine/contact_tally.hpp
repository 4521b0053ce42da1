// engine/contact_tally.hpp: what the contacts add up to over a run: bond breakages (theory
// §5.5), energies (§2.7), the force and count of the contacts of the last step, and the
// neighbour rebuilds.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace rptdem::engine {

/// A bonded element breakage (theory §5.5).
template <int Dim>
struct crack_event {
  double t_mech = 0.0, t_rpt = 0.0;
  std::array<double, Dim> position{};
  std::uint64_t id1 = 0, id2 = 0;
  std::uint8_t mode = 0;   ///< 1 tension, 2 shear (rptdem::break_mode)
  std::uint8_t count = 0;  ///< elements of this mode that broke at once

  /// The checkpoint fields (engine/checkpoint.hpp), E = crack_event or const crack_event.
  template <class E, class A>
  static void fields(E& e, A& a) {
    a(e.t_mech); a(e.t_rpt); a(e.position); a(e.id1); a(e.id2); a(e.mode); a(e.count);
  }
};

/// Energies summed over contacts (theory §2.7): strain is a value, the others totals.
struct energy_totals {
  double strain = 0.0, slip = 0.0, creep = 0.0, dashpot = 0.0;
};

template <int Dim>
struct contact_tally {
  std::uint64_t cracks_tension = 0, cracks_shear = 0;
  std::vector<crack_event<Dim>> cracks;  ///< all crack events of the run
  energy_totals energy{};
  double sum_contact_force = 0.0;  ///< sum |F_c| over active contacts, last step [N]
  std::uint64_t active_contacts = 0;
  std::uint64_t rebuilds = 0;

  /// The checkpoint fields (engine/checkpoint.hpp), T = contact_tally or const contact_tally.
  template <class T, class A>
  static void fields(T& t, A& a) {
    a(t.cracks_tension); a(t.cracks_shear); a.records(t.cracks);
    a(t.energy.strain); a(t.energy.slip); a(t.energy.creep); a(t.energy.dashpot);
    a(t.sum_contact_force); a(t.active_contacts); a(t.rebuilds);
  }
};

}  // namespace rptdem::engine
