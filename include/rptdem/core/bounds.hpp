// rptdem/core/bounds.hpp: the ranges within which every law gives finite results.
//
// The laws' validate() rejects parameters outside these ranges (naming the parameter, its
// value and unit), and check_kinematics() (core/kinematics_check.hpp) rejects kinematics
// outside them. Within both, every law's evaluate() returns finite forces, moments, energies
// and states, step after step from its own states (tests/fuzz asserts it over random
// parameters and kinematics). The ranges are wide: they stop well short of what the
// kernels' products can hold in a double (forces k A g, energies F^2 / k, flat-joint moments
// k R^4 theta) and exclude zero where a law divides by a value (radii, lengths,
// stiffnesses). docs/embedding.md lists them for hosts.
#pragma once

namespace rptdem::bounds {

// Parameters (validate()).
inline constexpr double stiffness_min = 1e-6;   ///< LM kn, ks [N/m]
inline constexpr double stiffness_max = 1e20;   ///< LM kn, ks [N/m]
inline constexpr double area_stiffness_min = 1e-3;  ///< FJ kn, ks per area [Pa/m]
inline constexpr double area_stiffness_max = 1e25;  ///< FJ kn, ks per area [Pa/m]
inline constexpr double modulus_min = 1e-3;     ///< effective modulus E* [Pa]
inline constexpr double modulus_max = 1e15;     ///< effective modulus E* [Pa]
inline constexpr double ratio_min = 1e-3;       ///< kratio k_n/k_s, FJ radius multiplier [-]
inline constexpr double ratio_max = 1e3;        ///< kratio k_n/k_s, FJ radius multiplier [-]
inline constexpr double coefficient_max = 1e3;  ///< mu, damping ratios, mu_floor [-]
inline constexpr double stress_max = 1e15;      ///< strengths, cohesions [Pa]
inline constexpr double force_max = 1e30;       ///< installation forces, fn_min [N]
inline constexpr double rate_max = 1e30;        ///< RPT alpha [m/s]
inline constexpr double sensitivity_max = 1e30;  ///< RPT beta [-]

// Lengths, in parameters and kinematics.
inline constexpr double length_min = 1e-9;  ///< radius, length (> 0), FJ set radius if set [m]
inline constexpr double length_max = 1e3;   ///< radii, lengths, |gap|, |branch|, |v| dt, gaps [m]

// Kinematics (check_kinematics()).
inline constexpr double position_max = 1e6;   ///< |x_c| [m]
inline constexpr double speed_max = 1e8;      ///< |v| [m/s]
inline constexpr double spin_max = 1e12;      ///< |omega| [rad/s]
inline constexpr double rotation_max = 1e3;   ///< |omega| dt per step [rad]
inline constexpr double dt_max = 1e3;         ///< time step [s]
inline constexpr double mass_max = 1e30;      ///< effective mass [kg]
inline constexpr double kappa_max = 1e30;     ///< RPT time scale [-]
inline constexpr double normal_tolerance = 1e-6;  ///< | |n| - 1 | [-]

}  // namespace rptdem::bounds
