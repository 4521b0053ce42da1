// rptdem/contact/flat_joint_state.hpp: the per-contact state of a flat joint, owned by the
// host (physics.md 3.3), and its raw-storage traits (pack/unpack, i/j swap rule).
//
// In-plane quantities of a 3D interface (element shear forces, the bend rotation) are kept
// as components in the interface frame (s, t = n x s). The frame is carried from step to
// step like a shear vector, so the stored components rotate with the contact for free and
// element identities stay attached to the same patch of material (3.2).
#pragma once

#include "rptdem/contact/flat_joint_geometry.hpp"
#include "rptdem/contact/flat_joint_params.hpp"
#include "rptdem/core/events.hpp"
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

/// Raw-storage support for hosts that keep N doubles per neighbour, and the i/j swap rule.
template <int Dim, int Nr, int Nalpha = 1>
struct flat_joint_state_traits {
  static constexpr int elements = Nr * Nalpha;
  using state = flat_joint_state<Dim, elements>;
  using geometry = fj::layout<Dim, Nr, Nalpha>;
  static constexpr int element_doubles = (Dim == 2 ? 1 : 2) + 3;
  static constexpr int contact_doubles = Dim + (Dim == 3 ? 3 : 0) + 2 + (Dim == 2 ? 1 : 2) + 5;
  static constexpr int doubles = elements * element_doubles + contact_doubles;

  static double flags_of(const fj_element_state<Dim>& e) {
    return static_cast<double>((e.bonded ? 1 : 0) | (static_cast<int>(e.mode) << 1) |
                               (e.sliding ? 8 : 0) | (e.residual ? 16 : 0));
  }
  static void set_flags(fj_element_state<Dim>& e, double v) {
    const int f = static_cast<int>(v);
    e.bonded = (f & 1) != 0;
    e.mode = static_cast<break_mode>((f >> 1) & 3);
    e.sliding = (f & 8) != 0;
    e.residual = (f & 16) != 0;
  }

  static void pack(const state& s, double* out) {
    int i = 0;
    for (const auto& e : s.elem) {
      if constexpr (Dim == 2) {
        out[i++] = e.fs;
      } else {
        out[i++] = e.fs[0];
        out[i++] = e.fs[1];
      }
      out[i++] = e.fn;
      out[i++] = e.mu_c;
      out[i++] = flags_of(e);
    }
    for (double v : s.normal) out[i++] = v;
    if constexpr (Dim == 3) {
      for (double v : s.s_axis) out[i++] = v;
    }
    out[i++] = s.radius;
    out[i++] = s.gap_ref;
    if constexpr (Dim == 2) {
      out[i++] = s.theta_b;
    } else {
      out[i++] = s.theta_b[0];
      out[i++] = s.theta_b[1];
    }
    out[i++] = s.theta_t;
    out[i++] = s.sigma_c;
    out[i++] = s.coh;
    out[i++] = s.creep_slip;
    out[i++] = static_cast<double>(static_cast<int>(s.type));
  }

  static state unpack(const double* in) {
    state s{};
    int i = 0;
    for (auto& e : s.elem) {
      if constexpr (Dim == 2) {
        e.fs = in[i++];
      } else {
        e.fs[0] = in[i++];
        e.fs[1] = in[i++];
      }
      e.fn = in[i++];
      e.mu_c = in[i++];
      set_flags(e, in[i++]);
    }
    for (double& v : s.normal) v = in[i++];
    if constexpr (Dim == 3) {
      for (double& v : s.s_axis) v = in[i++];
    }
    s.radius = in[i++];
    s.gap_ref = in[i++];
    if constexpr (Dim == 2) {
      s.theta_b = in[i++];
    } else {
      s.theta_b[0] = in[i++];
      s.theta_b[1] = in[i++];
    }
    s.theta_t = in[i++];
    s.sigma_c = in[i++];
    s.coh = in[i++];
    s.creep_slip = in[i++];
    s.type = static_cast<fj_interface>(static_cast<int>(in[i++]));
    return s;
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
