// rptdem/contact/linear.hpp: the PFC-style Linear Model (LM) with RPT creep, 2D and 3D.
//
// Source: theory §2 (Itasca PFC "linear" contact model: linear elastic,
// no-tension, Coulomb-frictional springs with optional viscous dashpots in parallel; the
// Cundall-Strack incremental shear law written in the spec's conventions), with the RPT hook
// of theory §1.6.3-1.6.4 applied to the spring shear force after the Coulomb cap.
//   normal  (2.3): F_n = k_n max(-g_s, 0)  or  F_n <- max(F_n - k_n dd_n, 0)
//   shear   (2.4): F_s <- rot(F_s) - k_s dd_s ;  |F_s| <= mu F_n
//   RPT   (1.6.4): F_s <- (m1/m0) F_s,  m = |F_s|/F_n, exact for any step
//   dashpot (2.5): F^d = -2 beta sqrt(m_c k) dd_dot, modes 0-3
//   energies(2.7): strain, slip, creep, dashpot
// The law is stateless: evaluate() is pure and returns force, moments, next state, events.
#pragma once

#include "rptdem/core/bounds.hpp"
#include "rptdem/core/energy.hpp"
#include "rptdem/core/events.hpp"
#include "rptdem/core/host_contract.hpp"
#include "rptdem/core/kinematics.hpp"
#include "rptdem/core/parameter_error.hpp"
#include "rptdem/core/shear_frame.hpp"
#include "rptdem/core/vec.hpp"
#include "rptdem/kinetics/rpt.hpp"

#include <cmath>
#include <cstdint>

namespace rptdem {

/// Normal force update of the LM (PFC lin_mode).
enum class lin_mode : std::uint8_t { absolute = 0, incremental = 1 };
/// Dashpot mode (PFC dp_mode): 0 full; 1 no-tension normal; 2 slip-cut shear; 3 both.
enum class dashpot_mode : std::uint8_t { full = 0, no_tension = 1, slip_cut = 2, both = 3 };

struct linear_params_base {
  double kn = 0.0;      ///< normal stiffness [N/m] (used when emod == 0)
  double ks = 0.0;      ///< shear stiffness [N/m] (used when emod == 0)
  double emod = 0.0;    ///< effective modulus E* [Pa]; > 0 selects k_n = A E*/L (2.2)
  double kratio = 0.0;  ///< kappa* = k_n/k_s [-] (with emod)
  double mu = 0.0;      ///< Coulomb friction coefficient, upper bound of m [-]
  double gr = 0.0;      ///< reference gap g_r [m]; active while g_c - g_r <= 0
  lin_mode mode = lin_mode::absolute;
  double beta_n = 0.0;  ///< normal critical damping ratio [-]
  double beta_s = 0.0;  ///< shear critical damping ratio [-]
  dashpot_mode dp_mode = dashpot_mode::full;

  /// Every value within rptdem::bounds (core/bounds.hpp), so that evaluate() is finite for
  /// kinematics within them (docs/linear_model.md, "Bounds").
  void validate_base() const {
    using namespace bounds;
    check::deformability(emod, kratio, kn, ks, "N/m", stiffness_min, stiffness_max);
    check::in_range("mu", mu, "-", 0.0, coefficient_max);
    check::in_range("gr", gr, "m", -length_max, length_max);
    check::enumerator("mode", mode, 2);
    check::in_range("beta_n", beta_n, "-", 0.0, coefficient_max);
    check::in_range("beta_s", beta_s, "-", 0.0, coefficient_max);
    check::enumerator("dp_mode", dp_mode, 4);
  }
};

/// Contact stiffnesses [N/m] for this contact's geometry (deformability method, 2.2).
struct linear_stiffness {
  double kn;
  double ks;
};

template <int Dim>
inline linear_stiffness stiffness_of(const linear_params_base& p,
                                     const contact_kinematics<Dim>& k) {
  if (p.emod != 0.0) {
    const double kn = contact_area<Dim>(k.radius) * p.emod / k.length;
    return {kn, kn / p.kratio};
  }
  return {p.kn, p.ks};
}

/// Per-contact state of the LM, owned by the host. Trivially copyable, fixed size.
template <int Dim>
struct linear_state {
  double fn = 0.0;      ///< spring normal force, compression positive [N]
  /// Spring shear force on piece 2 [N]: 2D a scalar along t = z x n; 3D a global vector.
  std::conditional_t<Dim == 2, double, packed<3>> fs{};
  packed<Dim> normal{};  ///< contact normal of the previous step (3D shear rotation) [-]
  double mu_c = 0.0;     ///< current Coulomb coefficient (ratchets down in variant C) [-]
  double creep_slip = 0.0;  ///< accumulated RPT creep slip [m]
  bool sliding = false;     ///< at the Coulomb limit at the previous step
};

template <int Dim>
struct linear_result {
  vec<Dim> force = vec<Dim>::Zero();  ///< total contact force on piece 2 [N]
  angular<Dim> moment1 = zero_spin<Dim>();  ///< moment on piece 1 about its centre [N m]
  angular<Dim> moment2 = zero_spin<Dim>();  ///< moment on piece 2 about its centre [N m]
  linear_state<Dim> next{};           ///< state to commit
  contact_energy energy{};
  contact_event events = contact_event::none;
  double fn_dashpot = 0.0;            ///< normal dashpot force (in force) [N]
};

template <int Dim, class Kinetics = rpt<sinh_law>>
struct linear_model {
  static_assert(Dim == 2 || Dim == 3, "linear_model: Dim must be 2 or 3");
  static constexpr int dim = Dim;
  using kinetics = Kinetics;
  using state = linear_state<Dim>;
  using result = linear_result<Dim>;
  using kinematics = contact_kinematics<Dim>;

  struct params : linear_params_base {
    typename Kinetics::params rpt{};  ///< RPT parameters (ignored by no_rpt)
    void validate() const {
      validate_base();
      rpt.validate();
    }
  };

  /// State of a contact created now: no force, the current normal, the full Coulomb mu.
  static state initial(const params& p, const kinematics& k) {
    state s{};
    s.normal = pack<Dim>(k.normal);
    s.mu_c = p.mu;
    return s;
  }

  /// Translational stiffnesses for the host's critical time step [N/m].
  static linear_stiffness stiffness(const params& p, const kinematics& k) {
    return stiffness_of<Dim>(p, k);
  }

  static result evaluate(const params& p, const state& s, const kinematics& k) {
    result r;
    const vec<Dim>& n = k.normal;
    const double gs = k.gap - p.gr;
    if (gs > 0.0) {  // inactive: carries nothing, forgets its shear history
      r.next = initial(p, k);
      r.next.mu_c = s.mu_c;
      r.next.creep_slip = s.creep_slip;
      r.events = contact_event::separated;
      return r;
    }
    const auto [kn, ks] = stiffness_of<Dim>(p, k);
    const double dt = k.dt;
    const double vn = k.velocity.dot(n);  // opening rate
    const vec<Dim> vs = k.velocity - vn * n;

    // Normal spring (no tension).
    double fn;
    if (p.mode == lin_mode::absolute) {
      fn = kn * (-gs);
    } else {
      fn = s.fn - kn * vn * dt;
      fn = fn > 0.0 ? fn : 0.0;
    }

    // Shear spring: carry the old force into the new plane, add the elastic increment.
    vec<Dim> fs;
    if constexpr (Dim == 2) {
      fs = s.fs * tangent2(n);
    } else {
      const Eigen::Vector3d n_old = unpack<3>(s.normal);
      fs = carry_in_plane(unpack<3>(s.fs), n_old, n, k.spin1, k.spin2, dt);
    }
    const vec<Dim> dus = vs * dt;
    fs -= ks * dus;

    // Coulomb limit with the kinetics' coefficient for this step.
    const double mu = Kinetics::friction(p.rpt, s.mu_c, dus.norm(), dt, k.kappa);
    const double fmax = mu * fn;
    const double fs_trial = fs.norm();
    bool sliding = false;
    if (fs_trial > fmax) {
      sliding = true;
      fs *= fs_trial > 0.0 ? fmax / fs_trial : 0.0;
      r.energy.slip = fmax * (fs_trial - fmax) / ks;
      r.events |= contact_event::slipping;
      if (!s.sliding) r.events |= contact_event::slip_onset;
    }

    // RPT on the spring shear force after the cap (dashpots excluded from m).
    const unit_relaxation rel = Kinetics::relax(p.rpt, fs.norm(), fn, ks, dt, k.kappa);
    if (rel.crept) {
      fs *= rel.factor;
      r.energy.creep = rel.creep_energy;
      r.events |= contact_event::crept;
    }

    // Dashpots (theory §2.5).
    double fnd = 0.0;
    vec<Dim> fsd = vec<Dim>::Zero();
    if (p.beta_n > 0.0 || p.beta_s > 0.0) {
      fnd = -2.0 * p.beta_n * std::sqrt(k.mass * kn) * vn;
      fsd = -2.0 * p.beta_s * std::sqrt(k.mass * ks) * vs;
      const auto mode = static_cast<unsigned>(p.dp_mode);
      if ((mode & 1u) && fn + fnd < 0.0) fnd = -fn;
      if ((mode & 2u) && sliding) fsd.setZero();
      r.energy.dashpot = -(fnd * vn + fsd.dot(vs)) * dt;
    }

    r.force = (fn + fnd) * n + fs + fsd;
    r.moment1 = -moment_of<Dim>(k.branch1, r.force);
    r.moment2 = moment_of<Dim>(k.branch2, r.force);
    r.fn_dashpot = fnd;
    r.energy.strain = 0.5 * (fn * fn / kn + fs.squaredNorm() / ks);

    r.next.fn = fn;
    if constexpr (Dim == 2) {
      r.next.fs = fs.dot(tangent2(n));
    } else {
      r.next.fs = pack<3>(fs);
    }
    r.next.normal = pack<Dim>(n);
    r.next.mu_c = Kinetics::next_mu(p.rpt, s.mu_c, rel);
    r.next.creep_slip = s.creep_slip + rel.creep_slip;
    r.next.sliding = sliding;
    return r;
  }
};

/// The one field list of the LM state, in raw-storage order (core/host_contract.hpp).
template <int Dim>
struct linear_state_fields {
  template <class S, class V>
  static constexpr void fields(S& s, V& v) {
    v(s.fn);
    v(s.fs);  // 2D one value, 3D three
    v(s.normal);
    v(s.mu_c);
    v(s.creep_slip);
    v(s.sliding);  // 0 or 1
  }
};

/// Raw-storage support for hosts that keep N doubles per neighbour (LAMMPS history), and the
/// rule for exchanging pieces 1 and 2.
template <int Dim>
struct linear_state_traits {
  using state = linear_state<Dim>;
  static constexpr int doubles = raw::doubles<linear_state_fields<Dim>, state>();

  static void pack(const state& s, double* out) { raw::pack<linear_state_fields<Dim>>(s, out); }
  static state unpack(const double* in) {
    return raw::unpack<linear_state_fields<Dim>, state>(in);
  }
  /// The state of the same contact with pieces exchanged: n -> -n; the force on the new
  /// piece 2 is the opposite of the old one. In 2D t = z x n flips with n, so the scalar
  /// shear force keeps its value.
  static state swap(const state& s) {
    state t = s;
    for (double& v : t.normal) v = -v;
    if constexpr (Dim == 3) {
      for (double& v : t.fs) v = -v;
    }
    return t;
  }
};

/// The host contract of the LM: no bonds, no life beyond the neighbour list, and an open
/// contact (gap above g_r) with no history may be skipped. Its friction is mu, and mu_c in
/// a state.
template <int Dim, class Kinetics>
struct host_traits<linear_model<Dim, Kinetics>> : linear_state_traits<Dim> {
  using law = linear_model<Dim, Kinetics>;
  static step_stiffness stiffness(const typename law::params& p,
                                  const typename law::kinematics& k) {
    const linear_stiffness s = law::stiffness(p, k);
    return {s.kn, s.ks, 0.0};
  }
  static constexpr bool outlives_neighbours = false;
  static bool keep_alive(const typename law::result&) { return false; }
  static bond_breaks breaks(const typename law::result&) { return {}; }
  static bond_counts bonds(const typename law::state&) { return {}; }
  static constexpr bool skips_when_open = true;
  static double open_gap(const typename law::params& p) { return p.gr; }
  static double friction(const typename law::params& p) { return p.mu; }
  static typename law::params with_friction(typename law::params p, double mu) {
    p.mu = mu;
    return p;
  }
  static typename law::state with_friction(typename law::state s, double mu) {
    s.mu_c = mu;
    return s;
  }
};

}  // namespace rptdem
