// engine/law_traits.hpp: what the engine asks of a contact law beyond evaluate(), each with a
// default so any rptdem::HybridMember works: translational and rotational stiffness for the
// time step (physics.md 5.3), whether an unbroken contact must outlive the neighbour list
// (bonded flat joints, physics.md 3.10), broken elements for crack events (5.5), bonded
// element counts for the damage field.
// These read only public members of the law's types, as a LAMMPS pair style could.
#pragma once

#include "rptdem/contact/flat_joint_params.hpp"
#include "rptdem/contact/linear.hpp"
#include "rptdem/core/events.hpp"
#include "rptdem/core/kinematics.hpp"

#include <array>
#include <cstdint>
#include <type_traits>

namespace rptdem::engine {

struct stiffness_sample {
  double kn = 0.0;   ///< translational normal stiffness [N/m]
  double ks = 0.0;   ///< translational shear stiffness [N/m]
  double krot = 0.0; ///< rotational stiffness of the contact itself [N m/rad]
};

template <class Law>
struct law_traits {
  using params = typename Law::params;
  using state = typename Law::state;
  using result = typename Law::result;
  static constexpr int dim = Law::dim;

  static stiffness_sample stiffness(const params& p, const contact_kinematics<dim>& k) {
    stiffness_sample s;
    if constexpr (requires { Law::stiffness(p, k); }) {
      const auto st = Law::stiffness(p, k);
      s.kn = st.kn;
      s.ks = st.ks;
      if constexpr (requires { st.kn_rot; st.ks_rot; }) s.krot = st.kn_rot + st.ks_rot;
    }
    return s;
  }

  /// True if, after this result, the contact must be kept even when its pieces leave the
  /// neighbour cutoff: a flat joint lives until the law declares it deletable (3.10). Laws
  /// without that notion (the LM) are dropped with the neighbour pair.
  static bool keep(const result& r) {
    if constexpr (requires { r.deletable; }) return !r.deletable;
    else return false;
  }

  /// Bonded elements that broke during this evaluate, by mode: {tension, shear}.
  static std::array<std::uint8_t, 2> breaks(const result& r) {
    std::array<std::uint8_t, 2> b{};
    if constexpr (requires { r.break_count; r.breaks; }) {
      for (int k = 0; k < r.break_count; ++k) {
        const auto m = r.breaks[static_cast<std::size_t>(k)].mode;
        if (m == break_mode::tension) ++b[0];
        else if (m == break_mode::shear) ++b[1];
      }
    }
    return b;
  }

  /// {elements bonded now, elements bonded at installation}, for the damage field.
  static std::array<int, 2> bonds(const state& s) {
    if constexpr (requires { s.bonded_count(); s.type; s.elem; }) {
      const int n = s.type == fj_interface::bonded ? static_cast<int>(s.elem.size()) : 0;
      return {s.bonded_count(), n};
    } else {
      return {0, 0};
    }
  }

  /// LM contacts that are open and hold no history give zero force and an unchanged state:
  /// the engine may skip their evaluation (LAMMPS does the same for pairs beyond contact).
  static constexpr bool skip_when_open = std::is_base_of_v<linear_params_base, params>;
  static double open_gap(const params& p) {
    if constexpr (skip_when_open) return p.gr;
    else return 0.0;
  }
};

}  // namespace rptdem::engine
