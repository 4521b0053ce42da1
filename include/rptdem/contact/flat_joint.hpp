// rptdem/contact/flat_joint.hpp: the flat-joint contact model (FJCM) with RPT creep, 2D
// and 3D, after Itasca PFC "flatjoint" (Potyondy 2012) as specified in physics.md 3.
//
// Source: physics.md 3.1-3.12 (and 1.6 for the RPT coupling, 2.1 for the kinematics):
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

/// One element breakage, as data (physics.md 3.6 step 3).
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
  /// contact (a later re-contact is an LM contact, physics.md 3.10).
  bool deletable = false;
};

/// Stiffnesses of an interface for the host's critical time step (physics.md 3.11).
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
    const auto& L = geometry::get();
    const vec<Dim>& n = k.normal;
    const auto [kn, ks] = per_area(p, k);
    const double R = s.radius;
    const double dt = k.dt;
    const double gs = k.gap - s.gap_ref;  // centre gap, drift free (3.4)

    // Interface frame, rotation increments and the gap field g(x) = g_s + w.x.
    [[maybe_unused]] Eigen::Vector3d sa, ta;
    [[maybe_unused]] double theta = 0.0, du_t = 0.0;               // 2D
    [[maybe_unused]] double ws = 0.0, wt = 0.0, du_s = 0.0, dtw = 0.0;  // 3D
    if constexpr (Dim == 2) {
      theta = s.theta_b + (k.spin2 - k.spin1) * dt;
      du_t = k.velocity.dot(tangent2(n)) * dt;
      r.next.theta_b = theta;
    } else {
      sa = carry_in_plane(unpack<3>(s.s_axis), unpack<3>(s.normal), n, k.spin1, k.spin2, dt);
      sa -= sa.dot(n) * n;
      const double sn = sa.norm();
      sa = sn > 0.0 ? Eigen::Vector3d(sa / sn) : fj::any_perpendicular(n);
      ta = n.cross(sa);
      const Eigen::Vector3d dth = (k.spin2 - k.spin1) * dt;
      dtw = dth.dot(n);
      const Eigen::Vector3d dthb = dth - dtw * n;
      const double bs = s.theta_b[0] + dthb.dot(sa);
      const double bt = s.theta_b[1] + dthb.dot(ta);
      ws = -bt;  // (theta_b x x).n = b_s x_t - b_t x_s
      wt = bs;
      const Eigen::Vector3d du = k.velocity * dt;
      du_s = du.dot(sa);
      du_t = du.dot(ta);
      r.next.theta_b = {bs, bt};
      r.next.theta_t = s.theta_t + dtw;
      r.next.s_axis = pack<3>(sa);
    }
    r.next.normal = pack<Dim>(n);

    const bool by_element = p.scope == rpt_scope::element;
    const double area_total = fj::interface_of<Dim>(R, thickness_2d).area;
    double tan_phi = -1.0;  // computed on first use
    double fn_sum = 0.0, px_sum = 0.0, py_sum = 0.0, strain_n = 0.0;
    std::array<bool, elements> unit{};  // unbonded, compressed: joins the contact-scope unit
    bool any_closed = false;            // some element centroid gap <= 0
    int bonded = 0;

    for (int e = 0; e < elements; ++e) {
      const auto ue = static_cast<std::size_t>(e);
      const auto& ge = L.e[ue];
      const auto& es = s.elem[ue];
      auto& en = r.next.elem[ue];
      const double ae = element_area(ge, R);
      const double kse = ks * ae;

      // Trial shear force (3.5) in frame components.
      double f1, f2 = 0.0, du_mag;
      double x1, x2 = 0.0;  // centroid (2D: xi; 3D: x_s, x_t) [m]
      if constexpr (Dim == 2) {
        x1 = ge.xc * R;
        f1 = es.fs - kse * du_t;
        du_mag = std::fabs(du_t);
      } else {
        x1 = ge.x_s * R;
        x2 = ge.x_t * R;
        const double d1 = du_s - dtw * x2, d2 = du_t + dtw * x1;  // + d theta_t n x x_e
        f1 = es.fs[0] - kse * d1;
        f2 = es.fs[1] - kse * d2;
        du_mag = fj::norm2(d1, d2);
      }
      const double gap_e = Dim == 2 ? gs - theta * x1 : gs + ws * x1 + wt * x2;
      if (!(gap_e > 0.0)) any_closed = true;

      auto res = es.bonded ? bonded_element(ge, R, gs, theta, ws, wt, kn)
                           : unbonded_element(ge, R, gs, theta, ws, wt, kn, p.quad_points);
      bool crept = false;
      if (es.bonded) {
        en.sliding = false;
        const double sigma = -kn * gap_e;  // mean element pressure = F_n/A_e (fj_sigma)
        break_mode mode = break_mode::none;
        if (-sigma > s.sigma_c) {  // 3.6 step 1: tension
          mode = break_mode::tension;
          f1 = f2 = 0.0;
        } else {  // 3.6 step 2: shear, tau_c = c + sigma tan phi
          if (tan_phi < 0.0) tan_phi = p.tan_phi();
          const double fs_mag = fj::norm2(f1, f2);
          if (fs_mag > (s.coh + sigma * tan_phi) * ae) {
            mode = break_mode::shear;
            if (p.res_mode == fj_residual::residual) {
              const double cap = ae * (p.coh_res + p.mu * std::max(sigma, 0.0));
              if (fs_mag > cap) {
                const double f = cap / fs_mag;
                f1 *= f;
                f2 *= f;
              }
              en.residual = true;
            } else {
              f1 = f2 = 0.0;
            }
          }
        }
        if (mode != break_mode::none) {  // now unbonded: no tension from here on
          en.bonded = false;
          en.mode = mode;
          res = unbonded_element(ge, R, gs, theta, ws, wt, kn, p.quad_points);
          if (!(res.fn > 0.0)) {
            f1 = f2 = 0.0;
            en.residual = false;
          }
          auto& b = r.breaks[static_cast<std::size_t>(r.break_count++)];
          b.element = e;
          b.mode = mode;
          b.position = k.point + in_plane(x1, x2, n, sa);
          b.time = k.time;
          r.events |= contact_event::bond_broke;
        } else {
          ++bonded;
        }
      } else if (!(res.fn > 0.0)) {  // 3.7: an open element carries nothing
        f1 = f2 = 0.0;
        en.residual = false;
        en.sliding = false;
      } else {  // 3.7: Coulomb, then RPT
        const double mu = Kinetics::friction(p.rpt, es.mu_c, du_mag, dt, k.kappa);
        const double fmax = mu * res.fn + (es.residual ? ae * p.coh_res : 0.0);
        const double ft = fj::norm2(f1, f2);
        en.sliding = ft > fmax;
        if (en.sliding) {
          const double f = fmax / ft;
          f1 *= f;
          f2 *= f;
          r.energy.slip += fmax * (ft - fmax) / kse;
          r.events |= contact_event::slipping;
          if (!es.sliding) r.events |= contact_event::slip_onset;
        }
        if (by_element) {
          const unit_relaxation rel = Kinetics::relax(p.rpt, fj::norm2(f1, f2), res.fn, kse, dt, k.kappa);
          if (rel.crept) {
            f1 *= rel.factor;
            f2 *= rel.factor;
            r.energy.creep += rel.creep_energy;
            r.next.creep_slip += area_total > 0.0 ? rel.creep_slip * ae / area_total : 0.0;
            crept = true;
          }
          en.mu_c = Kinetics::next_mu(p.rpt, es.mu_c, rel);
        } else {
          unit[ue] = true;
        }
      }
      if (crept) r.events |= contact_event::crept;
      en.fn = res.fn;
      if constexpr (Dim == 2) {
        en.fs = f1;
        px_sum += res.px;
      } else {
        en.fs = {f1, f2};
        px_sum += res.ps;
        py_sum += res.pt;
      }
      fn_sum += res.fn;
      strain_n += res.energy;
    }

    // RPT per contact (3.12): one unit of stiffness sum k_s A_e, m = |sum F_s| / sum F_n.
    if (!by_element) {
      double fn_u = 0.0, ks_u = 0.0, s1 = 0.0, s2 = 0.0;
      bool any = false;
      for (int e = 0; e < elements; ++e) {
        const auto ue = static_cast<std::size_t>(e);
        if (!unit[ue]) continue;
        any = true;
        const auto& en = r.next.elem[ue];
        fn_u += en.fn;
        ks_u += ks * element_area(L.e[ue], R);
        s1 += fs_component(en, 0);
        s2 += fs_component(en, 1);
      }
      if (any) {
        const unit_relaxation rel = Kinetics::relax(p.rpt, fj::norm2(s1, s2), fn_u, ks_u, dt, k.kappa);
        if (rel.crept) {
          const double f = rel.factor;
          for (int e = 0; e < elements; ++e) {
            const auto ue = static_cast<std::size_t>(e);
            if (!unit[ue]) continue;
            auto& en = r.next.elem[ue];
            const double kse = ks * element_area(L.e[ue], R);
            const double f2 = fs_component(en, 0) * fs_component(en, 0) +
                              fs_component(en, 1) * fs_component(en, 1);
            r.energy.creep += 0.5 * f2 * (1.0 - f * f) / kse;
            scale_fs(en, f);
          }
          r.next.creep_slip += rel.creep_slip;
          r.events |= contact_event::crept;
        }
        for (auto& en : r.next.elem) en.mu_c = Kinetics::next_mu(p.rpt, en.mu_c, rel);
      }
    }

    // Resultants (3.8) and energies.
    double fs1 = 0.0, fs2 = 0.0, twist = 0.0, strain_s = 0.0;
    for (int e = 0; e < elements; ++e) {
      const auto ue = static_cast<std::size_t>(e);
      const auto& en = r.next.elem[ue];
      const double a = fs_component(en, 0), b = fs_component(en, 1);
      fs1 += a;
      fs2 += b;
      const double kse = ks * element_area(L.e[ue], R);
      if (kse > 0.0) strain_s += 0.5 * (a * a + b * b) / kse;
      if constexpr (Dim == 3) twist += (L.e[ue].x_s * b - L.e[ue].x_t * a) * R;  // x_e x F_s
    }
    if constexpr (Dim == 2) {
      r.force = fn_sum * n + fs1 * tangent2(n);
      r.moment_c = -px_sum;  // x x n = -xi z
    } else {
      r.force = fn_sum * n + fs1 * sa + fs2 * ta;
      r.moment_c = py_sum * sa - px_sum * ta + twist * n;  // x x n = x_t s - x_s t
    }
    r.moment2 = moment_of<Dim>(k.branch2, r.force) + r.moment_c;
    r.moment1 = -(moment_of<Dim>(k.branch1, r.force) + r.moment_c);
    r.fn = fn_sum;
    r.energy.strain = strain_n + strain_s;
    r.bonded = bonded;
    if (bonded == 0) {
      bool carries = false;
      for (const auto& en : r.next.elem) carries = carries || en.fn > 0.0;
      if (!carries) r.events |= contact_event::separated;
      r.deletable = k.gap > p.g_install && !any_closed;
    }
    return r;
  }

 private:
  using element_geometry = typename geometry::element;
  using element_result = std::conditional_t<Dim == 2, fj::resultant2, fj::resultant3>;

  static double element_area(const element_geometry& g, double radius) {
    if constexpr (Dim == 2) {
      return g.area * radius * thickness_2d;
    } else {
      return g.area * radius * radius;
    }
  }

  static element_result bonded_element(const element_geometry& g, double radius, double gs,
                                       double theta, double ws, double wt, double kn) {
    if constexpr (Dim == 2) {
      return fj::bonded_segment(g.a * radius, g.b * radius, gs, theta, kn, thickness_2d);
    } else {
      return fj::bonded_sector(g, radius, gs, ws, wt, kn);
    }
  }

  static element_result unbonded_element(const element_geometry& g, double radius, double gs,
                                         double theta, double ws, double wt, double kn, int nq) {
    if constexpr (Dim == 2) {
      return fj::unbonded_segment(g.a * radius, g.b * radius, gs, theta, kn, thickness_2d);
    } else {
      return fj::unbonded_sector(g, radius, gs, ws, wt, kn, nq);
    }
  }

  static double fs_component(const fj_element_state<Dim>& e, int i) {
    if constexpr (Dim == 2) {
      return i == 0 ? e.fs : 0.0;
    } else {
      return e.fs[static_cast<std::size_t>(i)];
    }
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
};

}  // namespace rptdem
