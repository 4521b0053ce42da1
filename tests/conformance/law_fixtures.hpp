// tests/conformance/law_fixtures.hpp: per law, what the conformance suite needs to drive it:
// valid params, a loaded contact, a rigid rotation of a state, a bad parameter and the
// raw-storage size of the LAMMPS history layout. The suite itself knows no law.
#pragma once

#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/contact/linear.hpp"
#include "rptdem/core/host_contract.hpp"
#include "rptdem/kinetics/presets.hpp"

#include "../unit/test_flat_joint_support.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <functional>
#include <random>
#include <string>

namespace rptdem::conformance {

template <class Law>
struct fixture;

/// The LM: kn = 4e10 N/m, ks = 2e10 N/m, mu = 0.6.
template <int Dim, class K>
struct fixture<linear_model<Dim, K>> {
  using law = linear_model<Dim, K>;
  static constexpr int raw_doubles = Dim == 2 ? 7 : 10;  // fn, fs, n, mu_c, creep, sliding
  static typename law::params params() {
    typename law::params p;
    p.kn = 4e10;
    p.ks = 2e10;
    p.mu = 0.6;
    if constexpr (K::enabled) p.rpt = presets::slate();
    return p;
  }
  /// Force for 1 um of overlap [N].
  static double force_scale(const typename law::params& p) { return p.kn * 1e-6; }
  /// A bad value for each of two parameters and the name the error must give.
  static std::vector<std::pair<std::function<void(typename law::params&)>, std::string>> bad() {
    std::vector<std::pair<std::function<void(typename law::params&)>, std::string>> b;
    b.push_back({[](auto& p) { p.mu = -0.1; }, "mu"});
    b.push_back({[](auto& p) { p.kn = 0.0; }, "kn"});
    if constexpr (K::enabled) b.push_back({[](auto& p) { p.rpt.beta = -1.0; }, "rpt.beta"});
    return b;
  }
  /// The state seen in a frame rotated by q (global vectors rotate, scalars stay).
  static typename law::state rotate(const typename law::state& s, const Eigen::Matrix3d& q)
    requires(Dim == 3)
  {
    auto t = s;
    t.fs = pack<3>(q * unpack<3>(s.fs));
    t.normal = pack<3>(q * unpack<3>(s.normal));
    return t;
  }
};

/// The flat joint with the rock-like parameters of the flat-joint unit tests.
template <int Dim, int Nr, int Na, class K>
struct fixture<flat_joint_model<Dim, Nr, Na, K>> {
  using law = flat_joint_model<Dim, Nr, Na, K>;
  // Per element fs (1 or 2), fn, mu_c, flags; per contact n, s (3D), R, g_ref, theta_b
  // (1 or 2), theta_t, sigma_c, c, creep slip, type.
  static constexpr int raw_doubles =
      Nr * Na * (Dim == 2 ? 4 : 5) + (Dim == 2 ? 2 + 2 + 1 + 5 : 3 + 3 + 2 + 2 + 5);
  static typename law::params params() { return fjt::params<law>(); }
  /// Force for 1 um of overlap over an interface of radius 1 mm [N].
  static double force_scale(const typename law::params& p) {
    const double area = Dim == 2 ? 2e-3 * thickness_2d : 3.14159265358979323846 * 1e-6;
    return p.kn * area * 1e-6;
  }
  static std::vector<std::pair<std::function<void(typename law::params&)>, std::string>> bad() {
    std::vector<std::pair<std::function<void(typename law::params&)>, std::string>> b;
    b.push_back({[](auto& p) { p.phi_deg = 95.0; }, "phi_deg"});
    b.push_back({[](auto& p) { p.coh = -1.0; }, "coh"});
    if constexpr (K::enabled) b.push_back({[](auto& p) { p.rpt.alpha = 0.0; }, "rpt.alpha"});
    return b;
  }
  static typename law::state rotate(const typename law::state& s, const Eigen::Matrix3d& q)
    requires(Dim == 3)
  {
    auto t = s;  // element and bend components live in the carried frame (n, s)
    t.normal = pack<3>(q * unpack<3>(s.normal));
    t.s_axis = pack<3>(q * unpack<3>(s.s_axis));
    return t;
  }
};

/// Random loaded kinematics of two pieces of radius 1 mm: overlap up to 1 um (some steps
/// open), relative velocity up to 2 cm/s, spins up to 200 rad/s, kappa 1e6 (strong creep).
template <int Dim>
struct kin_source {
  std::mt19937_64 gen;
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  vec<Dim> normal;
  explicit kin_source(std::uint64_t seed) : gen(seed) {
    for (int d = 0; d < Dim; ++d) normal[d] = u(gen);
    normal.normalize();
  }
  contact_kinematics<Dim> next() {
    contact_kinematics<Dim> k;
    const double r = 1e-3;
    k.normal = normal;
    k.gap = -5e-7 + 6e-7 * u(gen);
    k.branch1 = (r + 0.5 * k.gap) * k.normal;
    k.branch2 = -(r + 0.5 * k.gap) * k.normal;
    for (int d = 0; d < Dim; ++d) k.velocity[d] = 2e-2 * u(gen);
    k.spin1 = spin();
    k.spin2 = spin();
    k.radius = r;
    k.length = 2.0 * r;
    k.mass = 1e-5;
    k.dt = 1e-7;
    k.kappa = 1e6;
    return k;
  }
  angular<Dim> spin() {
    angular<Dim> w = zero_spin<Dim>();
    if constexpr (Dim == 2) {
      w = 200.0 * u(gen);
    } else {
      for (int d = 0; d < 3; ++d) w[d] = 200.0 * u(gen);
    }
    return w;
  }
};

}  // namespace rptdem::conformance
