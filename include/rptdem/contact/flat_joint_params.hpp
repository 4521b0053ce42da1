// rptdem/contact/flat_joint_params.hpp: the material parameters of the flat-joint contact
// model (FJCM) and the per-interface installation values a host hands to initial().
//
// Source: theory §3.2 (radius), 3.3 (stiffness per area k_n = E*/L, k_s = k_n/kappa*),
// 3.6 (strengths, residual mode), 3.7 (friction), 3.9 (types, installation gap), 3.12 (RPT
// scope), Appendix A (FlatJointParams). Stochastic strengths and type fractions are the
// host's business: it draws sigma_c, c and the type per interface from its seeded
// distributions and passes the values in flat_joint_install; the law draws nothing.
#pragma once

#include "rptdem/core/bounds.hpp"
#include "rptdem/core/parameter_error.hpp"
#include "rptdem/core/vec.hpp"

#include <cmath>
#include <cstdint>

namespace rptdem {

/// Microstructural type of an interface at installation (theory §3.9).
enum class fj_interface : std::uint8_t {
  bonded = 0,  ///< every element bonded, stress-free at installation
  slit = 1,    ///< every element unbonded, touching (frictional, no tension)
  gapped = 2,  ///< every element unbonded, open by g_o (must close before carrying load)
};
inline constexpr int fj_interface_count = 3;

/// What happens to the shear force of an element broken in shear (PFC fj_resmode, 3.6).
enum class fj_residual : std::uint8_t {
  zero = 0,      ///< M_r = 0: F_s -> 0, then plain Coulomb friction
  residual = 1,  ///< M_r = 1: |F_s| <= A_e (c_r + mu sigma), c_r kept until the element opens
};
inline constexpr int fj_residual_count = 2;

/// Where RPT acts in a flat joint (theory §3.12).
enum class rpt_scope : std::uint8_t {
  element = 0,  ///< every unbonded compressed element is its own frictional unit (default)
  contact = 1,  ///< one unit per contact: m = |sum F_s| / sum F_n over unbonded elements
};
inline constexpr int rpt_scope_count = 2;

/// Largest Gauss-Legendre rule the 3D partial-opening quadrature tabulates.
inline constexpr int fj_max_quad_points = 32;

/// FJCM parameters shared by 2D and 3D, per material pair. Stiffnesses are per unit area.
struct flat_joint_params_base {
  double kn = 0.0;       ///< normal stiffness per area [Pa/m] (used when emod == 0)
  double ks = 0.0;       ///< shear stiffness per area [Pa/m] (used when emod == 0)
  double emod = 0.0;     ///< effective modulus E* [Pa]; > 0 selects k_n = E*/L (3.3)
  double kratio = 0.0;   ///< kappa* = k_n/k_s [-] (with emod)
  double rmul = 1.0;     ///< radius multiplier lambda: R = lambda r-bar [-] (3.2)
  double radius = 0.0;   ///< set interface radius R [m]; > 0 overrides rmul
  double sigma_c = 0.0;  ///< mean tensile strength [Pa] (used by initial(p, k))
  double coh = 0.0;      ///< mean cohesion c [Pa] (used by initial(p, k))
  double phi_deg = 0.0;  ///< local friction angle phi of the shear strength [deg], [0, 90)
  double mu = 0.0;       ///< Coulomb coefficient of unbonded elements (fj_fric) [-]
  double coh_res = 0.0;  ///< residual cohesion c_r (M_r = 1) [Pa]
  fj_residual res_mode = fj_residual::zero;
  double g_open = 0.0;     ///< initial gap g_o of gapped interfaces [m]
  double g_install = 0.0;  ///< installation gap g_i, used by the deletion rule (3.10) [m]
  /// Gauss-Legendre points per direction for partly open 3D unbonded elements (3.4); 0 =
  /// closed form (exact, fastest) [-]
  int quad_points = 8;
  rpt_scope scope = rpt_scope::element;

  /// Values computed from the fields above, filled by validate() so that evaluate() need
  /// not recompute them (std::tan alone cost 5 % of a UCMCT step). Each records the field it
  /// came from; an accessor whose field has changed since (or was never validated) computes
  /// the value afresh, so a result never depends on whether or when validate() ran.
  struct derived_values {
    double phi_deg = 0.0;  ///< the angle tan_phi belongs to [deg]
    double tan_phi = 0.0;  ///< tan(phi_deg) [-]
  };
  /// Filled by validate(), which stays const: the values are a function of the fields.
  mutable derived_values derived{};

  /// Every value within rptdem::bounds (core/bounds.hpp), so that evaluate() is finite for
  /// kinematics within them (docs/flat_joint.md, "Bounds").
  void validate_base() const {
    using namespace bounds;
    check::deformability(emod, kratio, kn, ks, "Pa/m", area_stiffness_min, area_stiffness_max);
    check::non_negative("radius", radius, "m");
    if (radius == 0.0) {
      check::positive("rmul", rmul, "-");
      check::in_range("rmul", rmul, "-", ratio_min, ratio_max);
    } else {
      check::in_range("radius", radius, "m", length_min, length_max);
    }
    check::in_range("sigma_c", sigma_c, "Pa", 0.0, stress_max);
    check::in_range("coh", coh, "Pa", 0.0, stress_max);
    check::finite("phi_deg", phi_deg, "deg");
    if (!(phi_deg >= 0.0 && phi_deg < 90.0))
      throw parameter_error("phi_deg", phi_deg, "deg", "must lie in [0, 90)");
    check::in_range("mu", mu, "-", 0.0, coefficient_max);
    check::in_range("coh_res", coh_res, "Pa", 0.0, stress_max);
    check::enumerator("res_mode", res_mode, fj_residual_count);
    check::in_range("g_open", g_open, "m", 0.0, length_max);
    check::in_range("g_install", g_install, "m", 0.0, length_max);
    if (quad_points < 0 || quad_points > fj_max_quad_points)
      throw parameter_error("quad_points", quad_points, "-", "must lie in [0, 32]");
    check::enumerator("scope", scope, rpt_scope_count);
    derived = {phi_deg, tan_of_deg(phi_deg)};
  }

  /// tan(phi), the pressure sensitivity of the element shear strength (theory §3.6).
  double tan_phi() const {
    return derived.phi_deg == phi_deg ? derived.tan_phi : tan_of_deg(phi_deg);
  }

  /// tan of an angle in degrees, the one definition of tan_phi.
  static double tan_of_deg(double deg) {
    return std::tan(deg * (3.14159265358979323846 / 180.0));
  }
};

/// The values one interface is installed with (theory §3.9). The host fills them from its
/// seeded draws; default_install() gives the params' means.
template <int Dim>
struct flat_joint_install {
  fj_interface type = fj_interface::bonded;
  double sigma_c = 0.0;  ///< tensile strength of this interface [Pa]
  double coh = 0.0;      ///< cohesion of this interface [Pa]
  double g_open = 0.0;   ///< initial opening of a gapped interface [m]
  /// Force on piece 2 already carried at installation (PFC "initialize force", e.g. the LM
  /// force being replaced), spread over the interface as a uniform pressure and uniform
  /// shear stress; zero means stress-free [N].
  vec<Dim> init_force = vec<Dim>::Zero();

  void validate() const {
    using namespace bounds;
    check::enumerator("install.type", type, fj_interface_count);
    check::in_range("install.sigma_c", sigma_c, "Pa", 0.0, stress_max);
    check::in_range("install.coh", coh, "Pa", 0.0, stress_max);
    check::in_range("install.g_open", g_open, "m", 0.0, length_max);
    for (int d = 0; d < Dim; ++d)
      check::in_range("install.init_force", init_force[d], "N", -force_max, force_max);
  }
};

/// Installation values with the params' mean strengths and g_o.
template <int Dim>
inline flat_joint_install<Dim> default_install(const flat_joint_params_base& p,
                                               fj_interface type = fj_interface::bonded) {
  flat_joint_install<Dim> in;
  in.type = type;
  in.sigma_c = p.sigma_c;
  in.coh = p.coh;
  in.g_open = p.g_open;
  return in;
}

}  // namespace rptdem
