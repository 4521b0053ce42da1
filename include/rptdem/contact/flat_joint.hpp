// rptdem/contact/flat_joint.hpp: the flat-joint contact model (FJCM) with RPT creep, 2D
// and 3D, after Itasca PFC "flatjoint" (Potyondy 2012) as specified in theory §3.
//
// Source: theory §3.1-3.12 (and 1.6 for the RPT coupling, 2.1 for the kinematics):
//   geometry (3.2):  R = lambda r-bar or set; 2D N_r segments, 3D N_r rings x N_alpha sectors
//   kinematics(3.4): g_s = g_c - g_c0 + g_init; theta_b <- rot(theta_b) + d theta_b;
//                    theta_t += d theta . n;  g(x) = g_s + (theta_b x x).n  (2D g_s - theta_b xi)
//   normal   (3.4):  bonded p = -k_n g; unbonded p = k_n max(-g, 0); F_n^(e) = int p dA,
//                    M_n^(e) = int x x n p dA (flat_joint_quadrature.hpp)
//   shear    (3.5):  F_s^(e) <- rot(F_s^(e)) - k_s A_e (dd_s + d theta_t n x x_e)
//   strength (3.6):  tension -sigma > sigma_c; shear |F_s| > (c + sigma tan phi) A_e;
//                    residual modes M_r = 0 / 1
//   unbonded (3.7):  |F_s| <= mu F_n (+ A_e c_r), open => F_s = 0; RPT after the cap
//   transfer (3.8):  F_c = sum (F_n n + F_s), M_c = sum (M_n + x_e x F_s)
//   RPT     (3.12):  per unbonded compressed element (k_s A_e) or per contact
//   stiffness(3.11): k_n A, k_s A, k_n I, k_s J for the host's critical time step
// The law is stateless: evaluate() is pure and returns force, moments, next state, energies,
// events and the element breakages of the step (the host counts cracks and deletes contacts).
#pragma once

#include "rptdem/contact/flat_joint_geometry.hpp"
#include "rptdem/contact/flat_joint_params.hpp"
#include "rptdem/contact/flat_joint_quadrature.hpp"
#include "rptdem/contact/flat_joint_state.hpp"
#include "rptdem/core/energy.hpp"
#include "rptdem/core/events.hpp"
#include "rptdem/core/kinematics.hpp"
#include "rptdem/core/parameter_error.hpp"
#include "rptdem/core/shear_frame.hpp"
#include "rptdem/core/vec.hpp"
#include "rptdem/kinetics/rpt.hpp"

#include <array>
#include <cmath>

namespace rptdem {

/// One element breakage, as data (theory §3.6 step 3).
template <int Dim>
struct flat_joint_break {
  int element = -1;                      ///< element index (layout of flat_joint_geometry.hpp)
  break_mode mode = break_mode::none;    ///< tension or shear
  vec<Dim> position = vec<Dim>::Zero();  ///< x_c + x_e [m]
  double time = 0.0;                     ///< kinematics.time of the step [s]
};

template <int Dim, int Ne>
struct flat_joint_result {
  vec<Dim> force = vec<Dim>::Zero();          ///< contact force on piece 2 [N]
  angular<Dim> moment1 = zero_spin<Dim>();    ///< moment on piece 1 about its centre [N m]
  angular<Dim> moment2 = zero_spin<Dim>();    ///< moment on piece 2 about its centre [N m]
  angular<Dim> moment_c = zero_spin<Dim>();   ///< interface moment M_c on piece 2 about x_c [N m]
  double fn = 0.0;                            ///< total normal force, compression positive [N]
  flat_joint_state<Dim, Ne> next{};           ///< state to commit
  contact_energy energy{};
  contact_event events = contact_event::none;
  int bonded = 0;                             ///< elements bonded after the step
  int break_count = 0;                        ///< valid entries in breaks
  std::array<flat_joint_break<Dim>, Ne> breaks{};
  /// All elements unbonded, g_c > g_i and every element gap > 0: the host may delete the
  /// contact (a later re-contact is an LM contact, theory §3.10).
  bool deletable = false;
};

/// Stiffnesses of an interface for the host's critical time step (theory §3.11).
struct flat_joint_stiffness {
  double kn;      ///< k_n A [N/m]
  double ks;      ///< k_s A [N/m]
  double kn_rot;  ///< k_n I, bending [N m/rad]
  double ks_rot;  ///< k_s J, twist (0 in 2D) [N m/rad]
};

namespace fj {
/// A unit vector normal to n (the initial interface axis s of a 3D contact).
inline Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& n) {
  const Eigen::Vector3d a =
      std::fabs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return (a - a.dot(n) * n).normalized();
}
}  // namespace fj

template <int Dim, int Nr, int Nalpha = 1, class Kinetics = rpt<sinh_law>>
struct flat_joint_model {
  static_assert(Dim == 2 || Dim == 3, "flat_joint_model: Dim must be 2 or 3");
  static_assert(Nr >= 1 && Nalpha >= 1, "flat_joint_model: at least one element");
  static_assert(Dim == 3 || Nalpha == 1, "flat_joint_model: 2D interfaces have Nalpha = 1");
  static constexpr int dim = Dim;
  static constexpr int nr = Nr;
  static constexpr int nalpha = Nalpha;
  static constexpr int elements = Nr * Nalpha;
  using kinetics = Kinetics;
  using geometry = fj::layout<Dim, Nr, Nalpha>;
  using state = flat_joint_state<Dim, elements>;
  using result = flat_joint_result<Dim, elements>;
  using kinematics = contact_kinematics<Dim>;
  using install = flat_joint_install<Dim>;
  using traits = flat_joint_state_traits<Dim, Nr, Nalpha>;

  struct params : flat_joint_params_base {
    typename Kinetics::params rpt{};  ///< RPT parameters (ignored by no_rpt)
    void validate() const {
      validate_base();
      rpt.validate();
    }
  };

  /// Stiffness per unit area [Pa/m] for this contact (3.3: k_n = E*/L, k_s = k_n/kappa*).
  struct area_stiffness {
    double kn;
    double ks;
  };
  static area_stiffness per_area(const params& p, const kinematics& k) {
    if (p.emod != 0.0) {
      const double kn = p.emod / k.length;
      return {kn, kn / p.kratio};
    }
    return {p.kn, p.ks};
  }

  /// Interface radius R = lambda r-bar, or the set radius (3.2) [m].
  static double radius_of(const params& p, const kinematics& k) {
    return p.radius > 0.0 ? p.radius : p.rmul * k.radius;
  }

  /// Translational and rotational stiffnesses for the critical time step (3.11).
  static flat_joint_stiffness stiffness(const params& p, const kinematics& k) {
    const auto [kn, ks] = per_area(p, k);
    const auto m = fj::interface_of<Dim>(radius_of(p, k), thickness_2d);
    return {kn * m.area, ks * m.area, kn * m.i, ks * m.j};
  }

  /// State of an interface installed now (3.9): type, strengths and g_o from `in` (validated,
  /// throws parameter_error), the current gap as reference (bonded and slit interfaces are
  /// stress-free unless in.init_force is set; gapped ones open by g_o).
  static state initial(const params& p, const kinematics& k, const install& in) {
    in.validate();
    state s{};
    const vec<Dim>& n = k.normal;
    s.normal = pack<Dim>(n);
    s.radius = radius_of(p, k);
    s.sigma_c = in.sigma_c;
    s.coh = in.coh;
    s.type = in.type;
    const auto [kn, ks] = per_area(p, k);
    const auto im = fj::interface_of<Dim>(s.radius, thickness_2d);
    const double fn0 = in.init_force.dot(n);
    const vec<Dim> fs0 = in.init_force - fn0 * n;
    double g_init = 0.0;
    const bool gapped = in.type == fj_interface::gapped;
    if (gapped) {
      g_init = in.g_open;
    } else if (im.area > 0.0 && kn > 0.0) {
      g_init = -fn0 / (kn * im.area);  // uniform pressure fn0 / A
    }
    s.gap_ref = k.gap - g_init;
    const auto& L = geometry::get();
    const double share_scale = im.area > 0.0 && !gapped ? 1.0 / im.area : 0.0;
    Eigen::Vector3d sa = Eigen::Vector3d::Zero(), ta = Eigen::Vector3d::Zero();
    if constexpr (Dim == 3) {
      sa = fj::any_perpendicular(n);
      ta = n.cross(sa);
      s.s_axis = pack<3>(sa);
    }
    for (int e = 0; e < elements; ++e) {
      auto& el = s.elem[static_cast<std::size_t>(e)];
      el.bonded = in.type == fj_interface::bonded;
      el.mu_c = p.mu;
      const double share = element_area(L.e[static_cast<std::size_t>(e)], s.radius) * share_scale;
      el.fn = fn0 * share;
      if constexpr (Dim == 2) {
        el.fs = fs0.dot(tangent2(n)) * share;
      } else {
        el.fs = {fs0.dot(sa) * share, fs0.dot(ta) * share};
      }
    }
    return s;
  }

  /// A bonded interface with the params' mean strengths (the ContactLaw overload).
  static state initial(const params& p, const kinematics& k) {
    return initial(p, k, default_install<Dim>(p, fj_interface::bonded));
  }

  static result evaluate(const params& p, const state& s, const kinematics& k) {
    result r;
    r.next = s;
    const step_frame f = frame_of(p, s, k, r.next);
    element_sums sum{};
    for (int e = 0; e < elements; ++e) element_step(p, s, k, f, e, r, sum);
    if (p.scope != rpt_scope::element) relax_contact(p, k, f, sum.unit, r);
    resultants(k, f, sum, r);
    activity(p, k, sum, r);
    return r;
  }

 private:
  using element_geometry = typename geometry::element;
  using element_result = std::conditional_t<Dim == 2, fj::resultant2, fj::resultant3>;

  /// What every element of the step shares (3.4): stiffness per area, the interface frame,
  /// the gap field g(x) = g_s + w.x and the relative shear displacement increment.
  struct step_frame {
    double kn = 0.0, ks = 0.0;  ///< stiffness per area [Pa/m]
    double radius = 0.0;        ///< R [m]
    double area = 0.0;          ///< interface area [m^2]
    double gs = 0.0;            ///< centre gap g_s, drift free [m]
    double theta = 0.0;         ///< 2D: bending rotation theta_b [rad]
    double ws = 0.0, wt = 0.0;  ///< 3D: gap slopes along s and t [-]
    double du_s = 0.0, du_t = 0.0;  ///< shear increment along s, t (2D: t) [m]
    double dtw = 0.0;               ///< 3D: twist increment d theta . n [rad]
    Eigen::Vector3d sa = Eigen::Vector3d::Zero(), ta = Eigen::Vector3d::Zero();  ///< 3D s, t
  };

  /// The frame of the step from the previous one and the kinematics; writes the rotations,
  /// s axis and normal of the next state.
  static step_frame frame_of(const params& p, const state& s, const kinematics& k, state& next) {
    step_frame f;
    const vec<Dim>& n = k.normal;
    const auto [kn, ks] = per_area(p, k);
    f.kn = kn;
    f.ks = ks;
    f.radius = s.radius;
    f.gs = k.gap - s.gap_ref;  // (3.4)
    const double dt = k.dt;
    if constexpr (Dim == 2) {
      f.theta = s.theta_b + (k.spin2 - k.spin1) * dt;
      f.du_t = k.velocity.dot(tangent2(n)) * dt;
      next.theta_b = f.theta;
    } else {
      Eigen::Vector3d sa =
          carry_in_plane(unpack<3>(s.s_axis), unpack<3>(s.normal), n, k.spin1, k.spin2, dt);
      sa -= sa.dot(n) * n;
      const double sn = sa.norm();
      f.sa = sn > 0.0 ? Eigen::Vector3d(sa / sn) : fj::any_perpendicular(n);
      f.ta = n.cross(f.sa);
      const Eigen::Vector3d dth = (k.spin2 - k.spin1) * dt;
      f.dtw = dth.dot(n);
      const Eigen::Vector3d dthb = dth - f.dtw * n;
      const double bs = s.theta_b[0] + dthb.dot(f.sa);
      const double bt = s.theta_b[1] + dthb.dot(f.ta);
      f.ws = -bt;  // (theta_b x x).n = b_s x_t - b_t x_s
      f.wt = bs;
      const Eigen::Vector3d du = k.velocity * dt;
      f.du_s = du.dot(f.sa);
      f.du_t = du.dot(f.ta);
      next.theta_b = {bs, bt};
      next.theta_t = s.theta_t + f.dtw;
      next.s_axis = pack<3>(f.sa);
    }
    next.normal = pack<Dim>(n);
    f.area = fj::interface_of<Dim>(f.radius, thickness_2d).area;
    return f;
  }

  /// What the element pass leaves for the contact-scope RPT, the resultants and deletion.
  struct element_sums {
    double fn = 0.0, px = 0.0, py = 0.0;  ///< sum F_n [N], sum P (3D: P_s, P_t) [N m]
    double strain_n = 0.0;                ///< normal strain energy [J]
    std::array<bool, elements> unit{};    ///< unbonded, compressed: joins the contact unit
    bool any_closed = false;              ///< some element centroid gap <= 0
    int bonded = 0;                       ///< elements bonded after the step
  };

  /// One element in the step: trial force, centroid and gap, its slip increment.
  struct element_trial {
    double f1 = 0.0, f2 = 0.0;  ///< shear force in frame components (2D: f1) [N]
    double du_mag = 0.0;        ///< |shear increment| [m]
    double x1 = 0.0, x2 = 0.0;  ///< centroid (2D: xi; 3D: x_s, x_t) [m]
    double gap = 0.0;           ///< gap at the centroid [m]
  };

  /// Trial shear force (3.5) and the centroid gap of element ge with shear stiffness kse.
  static element_trial trial_of(const step_frame& f, const element_geometry& ge,
                                const fj_element_state<Dim>& es, double kse) {
    element_trial t;
    if constexpr (Dim == 2) {
      t.x1 = ge.xc * f.radius;
      t.f1 = es.fs - kse * f.du_t;
      t.du_mag = std::fabs(f.du_t);
      t.gap = f.gs - f.theta * t.x1;
    } else {
      t.x1 = ge.x_s * f.radius;
      t.x2 = ge.x_t * f.radius;
      const double d1 = f.du_s - f.dtw * t.x2, d2 = f.du_t + f.dtw * t.x1;  // + d theta_t n x x_e
      t.f1 = es.fs[0] - kse * d1;
      t.f2 = es.fs[1] - kse * d2;
      t.du_mag = fj::norm2(d1, d2);
      t.gap = f.gs + f.ws * t.x1 + f.wt * t.x2;
    }
    return t;
  }

  /// Element e of the step: its trial, its bonded or unbonded update, and the sums.
  static void element_step(const params& p, const state& s, const kinematics& k,
                           const step_frame& f, int e, result& r, element_sums& sum) {
    const auto ue = static_cast<std::size_t>(e);
    const auto& ge = geometry::get().e[ue];
    const auto& es = s.elem[ue];
    auto& en = r.next.elem[ue];
    const double kse = f.ks * element_area(ge, f.radius);
    element_trial t = trial_of(f, ge, es, kse);
    if (!(t.gap > 0.0)) sum.any_closed = true;
    const element_result res = es.bonded ? bonded_step(p, s, k, f, e, t, en, r, sum.bonded)
                                         : unbonded_step(p, k, f, e, es, t, en, r, sum.unit[ue]);
    en.fn = res.fn;
    if constexpr (Dim == 2) {
      en.fs = t.f1;
      sum.px += res.px;
    } else {
      en.fs = {t.f1, t.f2};
      sum.px += res.ps;
      sum.py += res.pt;
    }
    sum.fn += res.fn;
    sum.strain_n += res.energy;
  }

  /// A bonded element (3.6): the strength checks on the trial force. A broken element is
  /// unbonded from here on (no tension) and its breakage is recorded in r.
  static element_result bonded_step(const params& p, const state& s, const kinematics& k,
                                    const step_frame& f, int e, element_trial& t,
                                    fj_element_state<Dim>& en, result& r, int& bonded) {
    const auto& ge = geometry::get().e[static_cast<std::size_t>(e)];
    en.sliding = false;
    const break_mode mode = strength_check(p, s, f.kn, element_area(ge, f.radius), t, en);
    if (mode == break_mode::none) {
      ++bonded;
      return bonded_element(ge, f);
    }
    en.bonded = false;
    en.mode = mode;
    const element_result res = unbonded_element(ge, f, p.quad_points);
    if (!(res.fn > 0.0)) {
      t.f1 = t.f2 = 0.0;
      en.residual = false;
    } else if (en.residual) {
      // The residual limit is the unbonded one with c_r, on the normal force the element
      // now carries: one pressure for the cap and the force (3D quadrature included).
      fj_element_state<Dim> broken = s.elem[static_cast<std::size_t>(e)];
      broken.residual = true;
      const double ae = element_area(ge, f.radius);
      coulomb_cap(p, k, ae, f.ks * ae, res.fn, broken, t, en, r);
    }
    auto& b = r.breaks[static_cast<std::size_t>(r.break_count++)];
    b.element = e;
    b.mode = mode;
    b.position = k.point + in_plane(t.x1, t.x2, k.normal, f.sa);
    b.time = k.time;
    r.events |= contact_event::bond_broke;
    return res;
  }

  /// Strength of a bonded element of area ae (3.6 steps 1-2): tension -sigma > sigma_c, or
  /// shear |F_s| > (c + sigma tan phi) A_e, which drops the shear force (M_r = 0) or marks
  /// the element residual; bonded_step then caps it at mu F_n + A_e c_r (M_r = 1).
  static break_mode strength_check(const params& p, const state& s, double kn, double ae,
                                   element_trial& t, fj_element_state<Dim>& en) {
    const double sigma = -kn * t.gap;  // mean element pressure = F_n/A_e (fj_sigma)
    if (-sigma > s.sigma_c) {
      t.f1 = t.f2 = 0.0;
      return break_mode::tension;
    }
    const double fs_mag = fj::norm2(t.f1, t.f2);
    if (!(fs_mag > (s.coh + sigma * p.tan_phi()) * ae)) return break_mode::none;
    if (p.res_mode == fj_residual::residual) {
      en.residual = true;
    } else {
      t.f1 = t.f2 = 0.0;
    }
    return break_mode::shear;
  }

  /// An unbonded element (3.7): open, it carries nothing; closed, the Coulomb cap, then RPT
  /// on its own (element scope) or as part of the contact's unit (3.12).
  static element_result unbonded_step(const params& p, const kinematics& k, const step_frame& f,
                                      int e, const fj_element_state<Dim>& es, element_trial& t,
                                      fj_element_state<Dim>& en, result& r, bool& in_unit) {
    const auto& ge = geometry::get().e[static_cast<std::size_t>(e)];
    const element_result res = unbonded_element(ge, f, p.quad_points);
    if (!(res.fn > 0.0)) {
      t.f1 = t.f2 = 0.0;
      en.residual = false;
      en.sliding = false;
      return res;
    }
    const double ae = element_area(ge, f.radius);
    const double kse = f.ks * ae;
    coulomb_cap(p, k, ae, kse, res.fn, es, t, en, r);
    if (p.scope == rpt_scope::element) {
      relax_element(p, k, f, ae, kse, res.fn, es, t, en, r);
    } else {
      in_unit = true;
    }
    return res;
  }

  /// |F_s| <= mu F_n (+ A_e c_r for a residual element) with the kinetics' mu of the step.
  static void coulomb_cap(const params& p, const kinematics& k, double ae, double kse, double fn,
                          const fj_element_state<Dim>& es, element_trial& t,
                          fj_element_state<Dim>& en, result& r) {
    const double mu = Kinetics::friction(p.rpt, es.mu_c, t.du_mag, k.dt, k.kappa);
    const double fmax = mu * fn + (es.residual ? ae * p.coh_res : 0.0);
    const double ft = fj::norm2(t.f1, t.f2);
    en.sliding = ft > fmax;
    if (!en.sliding) return;
    const double c = fmax / ft;
    t.f1 *= c;
    t.f2 *= c;
    r.energy.slip += fmax * (ft - fmax) / kse;
    r.events |= contact_event::slipping;
    if (!es.sliding) r.events |= contact_event::slip_onset;
  }

  /// RPT of one element as its own frictional unit (3.12, element scope).
  static void relax_element(const params& p, const kinematics& k, const step_frame& f,
                            double ae, double kse, double fn, const fj_element_state<Dim>& es,
                            element_trial& t, fj_element_state<Dim>& en, result& r) {
    const unit_relaxation rel = Kinetics::relax(p.rpt, fj::norm2(t.f1, t.f2), fn, kse, k.dt, k.kappa);
    if (rel.crept) {
      t.f1 *= rel.factor;
      t.f2 *= rel.factor;
      r.energy.creep += rel.creep_energy;
      r.next.creep_slip += f.area > 0.0 ? rel.creep_slip * ae / f.area : 0.0;
      r.events |= contact_event::crept;
    }
    en.mu_c = Kinetics::next_mu(p.rpt, es.mu_c, rel);
  }

  /// RPT per contact (3.12): one unit of stiffness sum k_s A_e, m = |sum F_s| / sum F_n.
  static void relax_contact(const params& p, const kinematics& k, const step_frame& f,
                            const std::array<bool, elements>& unit, result& r) {
    const auto& L = geometry::get();
    double fn_u = 0.0, ks_u = 0.0, s1 = 0.0, s2 = 0.0;
    bool any = false;
    for (int e = 0; e < elements; ++e) {
      const auto ue = static_cast<std::size_t>(e);
      if (!unit[ue]) continue;
      any = true;
      const auto& en = r.next.elem[ue];
      fn_u += en.fn;
      ks_u += f.ks * element_area(L.e[ue], f.radius);
      s1 += fs_component(en, 0);
      s2 += fs_component(en, 1);
    }
    if (!any) return;
    const unit_relaxation rel = Kinetics::relax(p.rpt, fj::norm2(s1, s2), fn_u, ks_u, k.dt, k.kappa);
    if (rel.crept) {
      for (int e = 0; e < elements; ++e) {
        const auto ue = static_cast<std::size_t>(e);
        if (!unit[ue]) continue;
        auto& en = r.next.elem[ue];
        const double kse = f.ks * element_area(L.e[ue], f.radius);
        r.energy.creep += 0.5 * fs_squared(en) * (1.0 - rel.factor * rel.factor) / kse;
        scale_fs(en, rel.factor);
      }
      r.next.creep_slip += rel.creep_slip;
      r.events |= contact_event::crept;
    }
    for (auto& en : r.next.elem) en.mu_c = Kinetics::next_mu(p.rpt, en.mu_c, rel);
  }

  /// Resultants (3.8): F_c = sum (F_n n + F_s), M_c = sum (M_n + x_e x F_s); strain energy.
  static void resultants(const kinematics& k, const step_frame& f, const element_sums& sum,
                         result& r) {
    const auto& L = geometry::get();
    const vec<Dim>& n = k.normal;
    double fs1 = 0.0, fs2 = 0.0, twist = 0.0, strain_s = 0.0;
    for (int e = 0; e < elements; ++e) {
      const auto ue = static_cast<std::size_t>(e);
      const auto& en = r.next.elem[ue];
      const double a = fs_component(en, 0), b = fs_component(en, 1);
      fs1 += a;
      fs2 += b;
      const double kse = f.ks * element_area(L.e[ue], f.radius);
      if (kse > 0.0) strain_s += 0.5 * (a * a + b * b) / kse;
      if constexpr (Dim == 3) twist += (L.e[ue].x_s * b - L.e[ue].x_t * a) * f.radius;
    }
    if constexpr (Dim == 2) {
      r.force = sum.fn * n + fs1 * tangent2(n);
      r.moment_c = -sum.px;  // x x n = -xi z
    } else {
      r.force = sum.fn * n + fs1 * f.sa + fs2 * f.ta;
      r.moment_c = sum.py * f.sa - sum.px * f.ta + twist * n;  // x x n = x_t s - x_s t
    }
    r.moment2 = moment_of<Dim>(k.branch2, r.force) + r.moment_c;
    r.moment1 = -(moment_of<Dim>(k.branch1, r.force) + r.moment_c);
    r.fn = sum.fn;
    r.energy.strain = sum.strain_n + strain_s;
  }

  /// Bonded count, separation, and whether the host may delete the contact (3.10).
  static void activity(const params& p, const kinematics& k, const element_sums& sum,
                       result& r) {
    r.bonded = sum.bonded;
    if (sum.bonded != 0) return;
    bool carries = false;
    for (const auto& en : r.next.elem) carries = carries || en.fn > 0.0;
    if (!carries) r.events |= contact_event::separated;
    r.deletable = k.gap > p.g_install && !sum.any_closed;
  }

  static double element_area(const element_geometry& g, double radius) {
    if constexpr (Dim == 2) {
      return g.area * radius * thickness_2d;
    } else {
      return g.area * radius * radius;
    }
  }

  static element_result bonded_element(const element_geometry& g, const step_frame& f) {
    if constexpr (Dim == 2) {
      return fj::bonded_segment(g.a * f.radius, g.b * f.radius, f.gs, f.theta, f.kn,
                                thickness_2d);
    } else {
      return fj::bonded_sector(g, f.radius, f.gs, f.ws, f.wt, f.kn);
    }
  }

  static element_result unbonded_element(const element_geometry& g, const step_frame& f,
                                         int nq) {
    if constexpr (Dim == 2) {
      return fj::unbonded_segment(g.a * f.radius, g.b * f.radius, f.gs, f.theta, f.kn,
                                  thickness_2d);
    } else {
      return fj::unbonded_sector(g, f.radius, f.gs, f.ws, f.wt, f.kn, nq);
    }
  }

  static double fs_component(const fj_element_state<Dim>& e, int i) {
    if constexpr (Dim == 2) {
      return i == 0 ? e.fs : 0.0;
    } else {
      return e.fs[static_cast<std::size_t>(i)];
    }
  }
  static double fs_squared(const fj_element_state<Dim>& e) {
    return fs_component(e, 0) * fs_component(e, 0) + fs_component(e, 1) * fs_component(e, 1);
  }
  static void scale_fs(fj_element_state<Dim>& e, double f) {
    if constexpr (Dim == 2) {
      e.fs *= f;
    } else {
      e.fs[0] *= f;
      e.fs[1] *= f;
    }
  }

  /// Global offset of an in-plane point with frame components (x1, x2).
  static vec<Dim> in_plane(double x1, double x2, const vec<Dim>& n, const Eigen::Vector3d& sa) {
    if constexpr (Dim == 2) {
      (void)x2;
      (void)sa;
      return x1 * tangent2(n);
    } else {
      return x1 * sa + x2 * n.cross(sa);
    }
  }
};

/// The host contract of the flat joint: bonded elements break by mode, and an installed
/// contact lives beyond the neighbour list until the law declares it deletable (theory §3.10).
/// Its friction is mu (unbonded elements), and each element's mu_c in a state; a bond is
/// an interface installed by initial(p, k, install) with the host's type, strengths and force.
template <int Dim, int Nr, int Nalpha, class Kinetics>
struct host_traits<flat_joint_model<Dim, Nr, Nalpha, Kinetics>>
    : flat_joint_state_traits<Dim, Nr, Nalpha> {
  using law = flat_joint_model<Dim, Nr, Nalpha, Kinetics>;
  static step_stiffness stiffness(const typename law::params& p,
                                  const typename law::kinematics& k) {
    const flat_joint_stiffness s = law::stiffness(p, k);
    return {s.kn, s.ks, s.kn_rot + s.ks_rot};
  }
  static constexpr bool outlives_neighbours = true;
  static bool keep_alive(const typename law::result& r) { return !r.deletable; }
  static bond_breaks breaks(const typename law::result& r) {
    bond_breaks b;
    for (int i = 0; i < r.break_count; ++i) {
      const break_mode m = r.breaks[static_cast<std::size_t>(i)].mode;
      if (m == break_mode::tension) ++b.tension;
      else if (m == break_mode::shear) ++b.shear;
    }
    return b;
  }
  static bond_counts bonds(const typename law::state& s) {
    return {s.bonded_count(), s.type == fj_interface::bonded ? law::elements : 0};
  }
  static constexpr bool skips_when_open = false;
  static double open_gap(const typename law::params&) { return 0.0; }
  static double friction(const typename law::params& p) { return p.mu; }
  static typename law::params with_friction(typename law::params p, double mu) {
    p.mu = mu;
    return p;
  }
  static typename law::state with_friction(typename law::state s, double mu) {
    for (auto& e : s.elem) e.mu_c = mu;
    return s;
  }
  static bond_install<Dim> bond_defaults(const typename law::params& p) {
    return {bond_kind::bonded, p.sigma_c, p.coh, vec<Dim>::Zero()};
  }
  static typename law::state bond(const typename law::params& p,
                                  const typename law::kinematics& k, const bond_install<Dim>& b) {
    auto in = default_install<Dim>(p, interface_of(b.kind));
    in.sigma_c = b.tensile_strength;
    in.coh = b.cohesion;
    in.init_force = b.force;
    return law::initial(p, k, in);
  }
  /// The interface type of a bond kind: the same numbers, so a bad kind stays a bad type
  /// that flat_joint_install::validate() rejects by name.
  static fj_interface interface_of(bond_kind kind) {
    static_assert(int(bond_kind::bonded) == int(fj_interface::bonded) &&
                  int(bond_kind::slit) == int(fj_interface::slit) &&
                  int(bond_kind::gapped) == int(fj_interface::gapped));
    return static_cast<fj_interface>(kind);
  }
};

}  // namespace rptdem
