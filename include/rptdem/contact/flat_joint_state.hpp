// rptdem/contact/flat_joint_state.hpp: the per-contact state of a flat joint, owned by the
// host (theory §3.3), and its raw-storage traits (pack/unpack, i/j swap rule).
//
// In-plane quantities of a 3D interface (element shear forces, the bend rotation) are kept
// as components in the interface frame (s, t = n x s). The frame is carried from step to
// step like a shear vector, so the stored components rotate with the contact for free and
// element identities stay attached to the same patch of material (3.2).
#pragma once

#include "rptdem/contact/flat_joint_geometry.hpp"
#include "rptdem/contact/flat_joint_params.hpp"
#include "rptdem/core/events.hpp"
#include "rptdem/core/host_contract.hpp"
#include "rptdem/core/vec.hpp"

#include <array>
#include <cstdint>
#include <type_traits>

namespace rptdem {

/// One element of a flat-joint interface.
template <int Dim>
struct fj_element_state {
  /// Shear force on piece 2 [N]: 2D a scalar along t = z x n; 3D its (s, t) components.
  std::conditional_t<Dim == 2, double, packed<2>> fs{};
  double fn = 0.0;    ///< normal force of the last step, compression positive [N] (output)
  double mu_c = 0.0;  ///< Coulomb coefficient while unbonded (ratchets in variant C) [-]
  bool bonded = false;
  break_mode mode = break_mode::none;  ///< how it broke (none while bonded or never bonded)
  bool sliding = false;   ///< at its Coulomb limit at the previous step
  bool residual = false;  ///< residual cohesion c_r active (M_r = 1, broken in shear, not yet open)
};

/// The state of one flat-joint contact with Ne elements. Trivially copyable, fixed size.
template <int Dim, int Ne>
struct flat_joint_state {
  std::array<fj_element_state<Dim>, Ne> elem{};
  packed<Dim> normal{};  ///< contact normal of the previous step [-]
  /// Interface axis s of the previous step (3D only) [-]; t = n x s.
  [[no_unique_address]] std::conditional_t<Dim == 3, packed<3>, std::array<double, 0>> s_axis{};
  double radius = 0.0;   ///< interface radius R, fixed at installation [m]
  double gap_ref = 0.0;  ///< g_c0 - g_init: centre gap g_s = g_c - gap_ref (3.4, drift free) [m]
  /// Accumulated relative bend rotation theta_b [rad]: 2D about z; 3D (s, t) components.
  std::conditional_t<Dim == 2, double, packed<2>> theta_b{};
  double theta_t = 0.0;     ///< accumulated relative twist (3D; 0 in 2D) [rad]
  double sigma_c = 0.0;     ///< tensile strength of this interface [Pa]
  double coh = 0.0;         ///< cohesion of this interface [Pa]
  double creep_slip = 0.0;  ///< accumulated RPT creep slip (area-weighted over elements) [m]
  fj_interface type = fj_interface::bonded;  ///< microstructural type at installation

  /// Number of elements still bonded.
  int bonded_count() const {
    int c = 0;
    for (const auto& e : elem) c += e.bonded ? 1 : 0;
    return c;
  }
};

/// The one field list of the flat-joint state, in raw-storage order (core/host_contract.hpp):
/// per element F_s, F_n, mu_c and its flags in one double, then the contact's fields.
struct flat_joint_state_fields {
  static constexpr double flags_of(const auto& e) {
    return static_cast<double>((e.bonded ? 1 : 0) | (static_cast<int>(e.mode) << 1) |
                               (e.sliding ? 8 : 0) | (e.residual ? 16 : 0));
  }
  static constexpr void set_flags(auto& e, double v) {
    const int f = static_cast<int>(v);
    e.bonded = (f & 1) != 0;
    e.mode = static_cast<break_mode>((f >> 1) & 3);
    e.sliding = (f & 8) != 0;
    e.residual = (f & 16) != 0;
  }
  static constexpr double type_of(fj_interface t) {
    return static_cast<double>(static_cast<int>(t));
  }
  static constexpr void set_type(fj_interface& t, double v) {
    t = static_cast<fj_interface>(static_cast<int>(v));
  }

  template <class S, class V>
  static constexpr void fields(S& s, V& v) {
    for (auto& e : s.elem) {
      v(e.fs);  // 2D one value, 3D the (s, t) components
      v(e.fn);
      v(e.mu_c);
      v.coded(e, [](const auto& x) { return flags_of(x); },
              [](auto& x, double f) { set_flags(x, f); });
    }
    v(s.normal);
    v(s.s_axis);  // 3D only (no values in 2D)
    v(s.radius);
    v(s.gap_ref);
    v(s.theta_b);
    v(s.theta_t);
    v(s.sigma_c);
    v(s.coh);
    v(s.creep_slip);
    v.coded(s.type, type_of, set_type);
  }
};

/// Raw-storage support for hosts that keep N doubles per neighbour, and the i/j swap rule.
template <int Dim, int Nr, int Nalpha = 1>
struct flat_joint_state_traits {
  static constexpr int elements = Nr * Nalpha;
  using state = flat_joint_state<Dim, elements>;
  using geometry = fj::layout<Dim, Nr, Nalpha>;
  static constexpr int doubles = raw::doubles<flat_joint_state_fields, state>();

  static void pack(const state& s, double* out) { raw::pack<flat_joint_state_fields>(s, out); }
  static state unpack(const double* in) {
    return raw::unpack<flat_joint_state_fields, state>(in);
  }

  /// The same contact with pieces 1 and 2 exchanged. n -> -n; the frame keeps s and so
  /// t = n x s flips, which mirrors the interface (2D xi -> -xi, 3D theta -> -theta):
  /// elements trade places with their mirror images. The force on the new piece 2 is the
  /// opposite of the old one and the relative rotation changes sign, so in frame components
  /// 2D: F_s and g_s keep their values, theta_b -> -theta_b;
  /// 3D: (F_s, F_t) -> (-F_s, F_t), (b_s, b_t) -> (-b_s, b_t), theta_t is unchanged.
  static state swap(const state& s) {
    state t = s;
    for (double& v : t.normal) v = -v;
    for (int e = 0; e < elements; ++e) {
      auto& d = t.elem[static_cast<std::size_t>(geometry::mirror(e))];
      d = s.elem[static_cast<std::size_t>(e)];
      if constexpr (Dim == 3) d.fs[0] = -d.fs[0];
    }
    if constexpr (Dim == 2) {
      t.theta_b = -s.theta_b;
    } else {
      t.theta_b[0] = -s.theta_b[0];
    }
    return t;
  }
};

}  // namespace rptdem
