// engine/simulation.hpp: the DEM host loop (theory §5.1) over grains, walls and
// persistent contacts carrying each law's state, with a hybrid set of laws
// (rptdem::hybrid<Laws...>; law 0 is the default law: new contacts and all ball-wall
// contacts). The engine asks the laws only through the host contract
// (rptdem/core/host_contract.hpp).
//
// Cycle (5.1): half kick + drift; walls move (servo from the last forces, 5.4); neighbour
// list rebuilt when the Verlet skin is used up; every contact evaluated (pure law calls,
// states committed in place); forces summed per grain in a fixed order; PFC local damping
// (5.2); second half kick; clocks t_mech, t_RPT = kappa t_mech (1.6.8).
// OpenMP: contacts and grains are processed in parallel but every sum has a fixed order
// (per-grain contact lists, fixed reduction blocks), so 1 and N threads give bit-identical
// trajectories.
#pragma once

#include "engine/cell_grid.hpp"
#include "engine/particles.hpp"
#include "engine/reduce.hpp"
#include "engine/walls.hpp"

#include "rptdem/core/host_contract.hpp"
#include "rptdem/core/kinematics_builders.hpp"
#include "rptdem/hybrid/hybrid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace rptdem::engine {

/// Host settings (theory §5.1-5.3).
template <int Dim>
struct host_settings {
  double local_damping = 0.7;   ///< alpha_d of PFC local damping, per DOF [-] (5.2)
  double dt_safety = 0.8;       ///< f_s: dt = f_s dt_crit [-] (5.3)
  double dt_fixed = 0.0;        ///< > 0: use this time step instead [s]
  double skin = 0.0;            ///< Verlet skin [m]; 0 = 0.3 * smallest radius at first build
  double density = 2700.0;      ///< grain density [kg/m^3]
  double density_scale = 1.0;   ///< mass scaling for quasi-static runs [-] (5.3)
  double lab_map = 1.0;         ///< calibrated t_lab / t_RPT [-] (1.6.8)
  vec<Dim> gravity = vec<Dim>::Zero();  ///< [m/s^2]

  void validate() const {
    check::in_range("host.local_damping", local_damping, "-", 0.0, 1.0);
    check::in_range("host.dt_safety", dt_safety, "-", 1e-6, 1.0);
    check::non_negative("host.dt_fixed", dt_fixed, "s");
    check::non_negative("host.skin", skin, "m");
    check::positive("host.density", density, "kg/m^3");
    check::positive("host.density_scale", density_scale, "-");
    check::positive("host.lab_map", lab_map, "-");
  }
};

/// A grain-grain contact: the pair (i < j), where its state lives, the periodic image of j.
struct pair_contact {
  std::uint32_t i = 0, j = 0;
  contact_handle h{};
  std::uint8_t image = 0;
  std::uint8_t active = 0;  ///< carried force at the last evaluation
  std::uint8_t keep = 0;    ///< its law wants it kept beyond the neighbour list (bonds)
};

struct wall_contact {
  std::uint32_t ball = 0, wall = 0;
  std::uint8_t active = 0;
};

/// A bonded element breakage (theory §5.5).
template <int Dim>
struct crack_event {
  double t_mech = 0.0, t_rpt = 0.0;
  std::array<double, Dim> position{};
  std::uint64_t id1 = 0, id2 = 0;
  std::uint8_t mode = 0;   ///< 1 tension, 2 shear (rptdem::break_mode)
  std::uint8_t count = 0;  ///< elements of this mode that broke at once
};

/// Energies summed over contacts (theory §2.7): strain is a value, the others totals.
struct energy_totals {
  double strain = 0.0, slip = 0.0, creep = 0.0, dashpot = 0.0;
};

template <int Dim, class... Laws>
class simulation {
  static_assert((HostLaw<Laws> && ...), "engine: every law must satisfy rptdem::HostLaw");

 public:
  static constexpr int dim = Dim;
  using model = hybrid<Laws...>;
  using wall_law = typename model::template law<0>;
  using vec_t = vec<Dim>;
  using ang_t = angular<Dim>;
  using kin_t = contact_kinematics<Dim>;

  host_settings<Dim> settings;
  particles<Dim> P;
  domain<Dim> dom;
  std::vector<wall<Dim>> walls;
  std::vector<wall_group<Dim>> groups;
  typename model::params params{};           ///< grain-grain params, one per law
  typename wall_law::params wall_params{};   ///< ball-wall LM params

  // Clocks and counters.
  std::uint64_t step_count = 0;
  double t_mech = 0.0;  ///< mechanical time [s]
  double t_rpt = 0.0;   ///< RPT time, the paper's t_DEM [s]
  double dt = 0.0;      ///< current time step [s]
  std::uint64_t cracks_tension = 0, cracks_shear = 0;
  std::vector<crack_event<Dim>> cracks;  ///< all crack events of the run
  energy_totals energy{};
  double sum_contact_force = 0.0;  ///< sum |F_c| over active contacts, last step [N]
  std::uint64_t active_contacts = 0;
  std::uint64_t rebuilds = 0;

  // Contacts.
  std::vector<pair_contact> contacts;
  typename model::pools pools;
  std::vector<wall_contact> wcontacts;
  std::vector<typename wall_law::state> wstates;

  simulation() = default;

  double t_lab() const { return t_rpt * settings.lab_map; }
  /// Bonds broken so far, both modes (the crack count of the outputs).
  std::uint64_t broken_bonds() const { return cracks_tension + cracks_shear; }

  /// The RPT time scale kappa = dt_RPT / dt_DEM in force [-] (theory §1.6.5). The
  /// simulation owns the RPT clock: every kinematics it builds carries this kappa.
  double kappa() const { return kappa_; }
  /// Sets kappa for the following steps; throws parameter_error unless kappa >= 0
  /// (0: the steps run without RPT).
  void set_kappa(double k) {
    check::non_negative("kappa", k, "-");
    kappa_ = k;
  }

  /// Validates settings and law params.
  void prepare() {
    settings.validate();
    model::validate(params);
    wall_params.validate();
  }

  std::uint32_t add_particle(const vec_t& x, double r) {
    P.add(x, r, settings.density * settings.density_scale, next_id_++);
    need_rebuild_ = true;
    return static_cast<std::uint32_t>(P.size() - 1);
  }
  void set_radius(std::size_t i, double r) {
    P.set_radius(i, r, settings.density * settings.density_scale);
    need_rebuild_ = true;
  }
  std::uint32_t add_group(std::string name) {
    wall_group<Dim> g;
    g.name = std::move(name);
    groups.push_back(g);
    return static_cast<std::uint32_t>(groups.size() - 1);
  }
  std::uint32_t add_wall(wall<Dim> w) {
    if (w.group >= groups.size()) throw std::invalid_argument("engine: wall group does not exist");
    walls.push_back(std::move(w));
    need_rebuild_ = true;
    return static_cast<std::uint32_t>(walls.size() - 1);
  }
  /// Forces a neighbour rebuild at the next step (after the host changed geometry).
  void invalidate() { need_rebuild_ = true; }

  /// Removes the grains with remove[i] != 0 and their contacts (tunnel excavation). Returns,
  /// per remaining grain, the force the removed grains exerted on it at the last step, so a
  /// host can replace them by boundary forces it releases in stages.
  std::vector<vec_t> remove_particles(const std::vector<std::uint8_t>& remove) {
    std::vector<vec_t> carried(P.size(), vec_t::Zero());
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      const auto& k = contacts[c];
      if (remove[k.i] && !remove[k.j]) carried[k.j] += cf_[c];
      if (remove[k.j] && !remove[k.i]) carried[k.i] -= cf_[c];
    }
    std::vector<std::uint8_t> keep(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) keep[i] = remove[i] ? 0 : 1;
    const auto map = P.compact(keep);
    std::vector<vec_t> out;
    out.reserve(P.size());
    for (std::size_t i = 0; i < map.size(); ++i)
      if (map[i] >= 0) out.push_back(carried[i]);
    // Drop the contacts of removed grains, renumber the others (order is preserved).
    std::vector<pair_contact> kept;
    typename model::pools np;
    std::vector<vec_t> nf;
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      auto k = contacts[c];
      if (map[k.i] < 0 || map[k.j] < 0) continue;
      k.i = static_cast<std::uint32_t>(map[k.i]);
      k.j = static_cast<std::uint32_t>(map[k.j]);
      k.h = move_state(k.h, np);
      kept.push_back(k);
      nf.push_back(cf_[c]);
    }
    contacts = std::move(kept);
    pools = std::move(np);
    std::vector<wall_contact> wk;
    std::vector<typename wall_law::state> ws;
    for (std::size_t c = 0; c < wcontacts.size(); ++c) {
      auto k = wcontacts[c];
      if (map[k.ball] < 0) continue;
      k.ball = static_cast<std::uint32_t>(map[k.ball]);
      wk.push_back(k);
      ws.push_back(wstates[c]);
    }
    wcontacts = std::move(wk);
    wstates = std::move(ws);
    need_rebuild_ = true;
    return out;
  }

  // ---------------------------------------------------------------------------------------
  // The cycle.

  void step() {
    if (contacts_built_ == false || need_rebuild_) rebuild();
    if (!(dt > 0.0)) update_time_step();
    const double h = dt;
    const auto n = static_cast<std::int64_t>(P.size());

    // 1. half kick and drift (velocities at n + 1/2, positions at n + 1).
#pragma omp parallel for schedule(static) if (n >= omp_min_items)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (P.flags[i] & pf_fixed) {
        P.x[i] += h * P.v[i];
        continue;
      }
      P.v[i] += 0.5 * h * P.acc[i];
      P.w[i] += 0.5 * h * P.wacc[i];
      P.x[i] += h * P.v[i];
    }

    // 2. walls: servo velocities from the last forces, then move.
    for (auto& g : groups) {
      g.update_velocity(h);
      g.displacement += h * g.velocity;
    }
    for (auto& w : walls) w.origin += h * groups[w.group].velocity;

    // 3. neighbour list.
    if (skin_used_up()) rebuild();

    t_mech += h;
    t_rpt += kappa_ * h;

    // 4-6. contact forces, sums, damping, second half kick.
    compute_forces();
    const double ad = settings.local_damping;
    const vec_t g = settings.gravity;
#pragma omp parallel for schedule(static) if (n >= omp_min_items)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (P.flags[i] & pf_fixed) continue;
      vec_t a;
      for (int d = 0; d < Dim; ++d) {
        const double fi = P.f[i][d];
        a[d] = (fi - ad * std::fabs(fi) * sgn(P.v[i][d])) / P.mass[i];
      }
      P.acc[i] = a + g;
      if constexpr (Dim == 2) {
        const double mi = P.m[i];
        P.wacc[i] = (mi - ad * std::fabs(mi) * sgn(P.w[i])) / P.inertia[i];
      } else {
        for (int d = 0; d < 3; ++d) {
          const double mi = P.m[i][d];
          P.wacc[i][d] = (mi - ad * std::fabs(mi) * sgn(P.w[i][d])) / P.inertia[i];
        }
      }
      P.v[i] += 0.5 * h * P.acc[i];
      P.w[i] += 0.5 * h * P.wacc[i];
    }
    ++step_count;
    if (settings.dt_fixed <= 0.0 && dt_every > 0 && step_count % dt_every == 0) update_time_step();
  }

  void run(std::uint64_t steps) {
    for (std::uint64_t s = 0; s < steps; ++s) step();
  }

  /// Evaluates every contact at the current positions and velocities and sums the forces
  /// (steps 4-6 of 5.1 without the kick); usable on its own to refresh forces after setup.
  /// Note: this is a law evaluation, so incremental states advance by v dt (zero at rest).
  void compute_forces() {
    if (!contacts_built_ || need_rebuild_) rebuild();
    evaluate_pairs();
    evaluate_walls();
    accumulate();
  }

  // ---------------------------------------------------------------------------------------
  // Measurements the protocol and the tests need (more in measure.hpp).

  double kinetic_energy() const {
    const auto s = fixed_order_sum<1>(P.size(), [&](std::size_t i, std::array<double, 1>& a) {
      double e = 0.5 * P.mass[i] * P.v[i].squaredNorm();
      if constexpr (Dim == 2) e += 0.5 * P.inertia[i] * P.w[i] * P.w[i];
      else e += 0.5 * P.inertia[i] * P.w[i].squaredNorm();
      a[0] += e;
    });
    return s[0];
  }

  /// R_u = mean |sum F_b| / mean |F_c| (theory §5.6); 0 when no contact carries force.
  double unbalanced_ratio() const {
    if (active_contacts == 0 || P.size() == 0) return 0.0;
    const auto s = fixed_order_sum<1>(P.size(), [&](std::size_t i, std::array<double, 1>& a) {
      if (!(P.flags[i] & pf_fixed)) a[0] += P.f[i].norm();
    });
    const double mean_f = s[0] / static_cast<double>(P.size());
    const double mean_c = sum_contact_force / static_cast<double>(active_contacts);
    return mean_c > 0.0 ? mean_f / mean_c : 0.0;
  }

  /// Contact force on piece 2 of contact c at the last evaluation [N].
  const vec_t& contact_force(std::size_t c) const { return cf_[c]; }
  /// Contact point of contact c (recomputed from the current positions) [m].
  vec_t contact_point(std::size_t c) const {
    const auto& k = contacts[c];
    const vec_t xj = P.x[k.j] + shift_of(k.image);
    const vec_t d = xj - P.x[k.i];
    const double dist = d.norm();
    const vec_t nn = dist > 0.0 ? vec_t(d / dist) : vec_t(vec_t::UnitX());
    const double gap = dist - P.r[k.i] - P.r[k.j];
    return P.x[k.i] + (P.r[k.i] + 0.5 * gap) * nn;
  }
  /// Branch vector L_c = x2 - x1 of contact c [m].
  vec_t branch(std::size_t c) const {
    const auto& k = contacts[c];
    return P.x[k.j] + shift_of(k.image) - P.x[k.i];
  }
  const vec_t& wall_contact_force(std::size_t c) const { return wf_[c]; }
  vec_t shift_of(std::uint8_t image) const {
    if (image == domain<Dim>::no_shift) return vec_t::Zero();
    return shifts_.size() > image ? shifts_[image] : dom.shift(image);
  }
  double skin() const { return skin_; }

  /// Kinematics of contact c as the law sees it (for installation and diagnostics).
  kin_t pair_kinematics(std::size_t c) const {
    const auto& k = contacts[c];
    return pair_kin(k.i, k.j, k.image);
  }
  kin_t pair_kin(std::uint32_t i, std::uint32_t j, std::uint8_t image) const {
    return pair_kin_at(i, j, vec_t(P.x[j] + shift_of(image)));
  }
  /// The one definition of grain-grain kinematics: grain j seen at xj (its periodic image).
  kin_t pair_kin_at(std::uint32_t i, std::uint32_t j, const vec_t& xj) const {
    ball<Dim> b1{P.x[i], P.v[i], P.w[i], P.r[i], P.mass[i]};
    ball<Dim> b2{xj, P.v[j], P.w[j], P.r[j], P.mass[j]};
    kin_t kin = ball_ball<Dim>(b1, b2, dt, t_mech);
    kin.kappa = kappa_;
    return kin;
  }

  /// Time step from the stiffness criterion of theory §5.3, over the contacts that can
  /// load before the next neighbour check (all listed contacts), times dt_safety.
  void update_time_step() {
    if (settings.dt_fixed > 0.0) {
      dt = settings.dt_fixed;
      return;
    }
    const std::size_t n = P.size();
    std::vector<double> kt(n, 0.0), kr(n, 0.0);
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      const auto& k = contacts[c];
      const kin_t kin = pair_kinematics(c);
      const step_stiffness s = model::stiffness(params, k.h.model, kin);
      kt[k.i] += s.kn + s.ks;
      kt[k.j] += s.kn + s.ks;
      kr[k.i] += s.ks * kin.branch1.squaredNorm() + s.krot;
      kr[k.j] += s.ks * kin.branch2.squaredNorm() + s.krot;
    }
    for (std::size_t c = 0; c < wcontacts.size(); ++c) {
      const auto& k = wcontacts[c];
      const kin_t kin = wall_kin(k);
      const auto s = host_traits<wall_law>::stiffness(wall_params, kin);
      kt[k.ball] += s.kn + s.ks;
      kr[k.ball] += s.ks * kin.branch1.squaredNorm() + s.krot;
    }
    double crit = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      double ktr = kt[i], krt = kr[i];
      if (!(ktr > 0.0)) {  // a free grain: as if it had one contact with its own twin
        ball<Dim> b{P.x[i], vec_t::Zero(), zero_spin<Dim>(), P.r[i], P.mass[i]};
        ball<Dim> b2 = b;
        b2.position[0] += 2.0 * P.r[i];
        const kin_t kin = ball_ball<Dim>(b, b2, 0.0);
        const auto s = model::stiffness(params, default_model_id, kin);
        ktr = s.kn + s.ks;
        krt = s.ks * P.r[i] * P.r[i];
      }
      if (ktr > 0.0) crit = std::min(crit, std::sqrt(P.mass[i] / ktr));
      if (krt > 0.0) crit = std::min(crit, std::sqrt(P.inertia[i] / krt));
    }
    if (std::isfinite(crit)) dt = settings.dt_safety * crit;
    if (!(dt > 0.0)) throw std::runtime_error("engine: no time step (no grains, no stiffness)");
  }

  /// Rebuild the neighbour list and the contact set now (keeps every state).
  void rebuild() {
    if (skin_ <= 0.0) {
      if (settings.skin > 0.0) skin_ = settings.skin;
      else {
        double rmin = std::numeric_limits<double>::infinity();
        for (double r : P.r) rmin = std::min(rmin, r);
        skin_ = std::isfinite(rmin) ? 0.3 * rmin : 0.0;
      }
    }
    if (dom.any_periodic())
      for (auto& x : P.x) dom.wrap(x);
    shifts_.resize(Dim == 2 ? 9 : 27);
    for (std::size_t c = 0; c < shifts_.size(); ++c) shifts_[c] = dom.shift(static_cast<std::uint8_t>(c));
    const double cutoff = std::max(skin_, extra_cutoff_);
    auto pairs = find_pairs<Dim>(P.x, P.r, dom, cutoff);
    merge_pairs(pairs);
    build_wall_contacts();
    build_csr();
    x_ref_ = P.x;
    wall_ref_.resize(groups.size());
    for (std::size_t g = 0; g < groups.size(); ++g) wall_ref_[g] = groups[g].displacement;
    contacts_built_ = true;
    need_rebuild_ = false;
    ++rebuilds;
    cf_.resize(contacts.size(), vec_t::Zero());
    cm1_.resize(contacts.size(), zero_spin<Dim>());
    cm2_.resize(contacts.size(), zero_spin<Dim>());
    cev_.resize(contacts.size(), contact_event::none);
    cbrk_.resize(contacts.size(), {0, 0});
    wf_.resize(wcontacts.size(), vec_t::Zero());
    wm_.resize(wcontacts.size(), zero_spin<Dim>());
    if (settings.dt_fixed > 0.0) dt = settings.dt_fixed;
    else update_time_step();
  }

  /// Pairs with gap <= gap_max become contacts of the law `assign(c)` returns, their
  /// state made by `make(I, contact index, kinematics)` (installation, theory §3.9 / 4).
  /// Existing states of pairs assigned law 0 are kept. Installed contacts of laws that
  /// outlive the neighbour list are kept beyond it until their law lets them go.
  template <class Assign, class Make>
  std::size_t install(double gap_max, Assign&& assign, Make&& make) {
    extra_cutoff_ = gap_max;
    rebuild();
    extra_cutoff_ = 0.0;
    std::size_t installed = 0;
    typename model::pools np;
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      auto& k = contacts[c];
      const kin_t kin = pair_kinematics(c);
      if (kin.gap > gap_max) {
        k.h = move_state(k.h, np);
        continue;
      }
      const model_id m = assign(c);
      model::check_id(m);
      if (m == default_model_id && k.h.model == default_model_id) {
        k.h = move_state(k.h, np);
      } else {
        k.h = model::dispatch(m, [&](auto I) {
          constexpr std::size_t L = decltype(I)::value;
          return np.template add<L>(make(I, c, kin));
        });
        k.keep = model::outlives_neighbours(m) ? 1 : 0;
        k.active = 1;  // evaluate at the next step whatever the gap
      }
      ++installed;
    }
    pools = std::move(np);
    return installed;
  }

  /// Number of contacts per law.
  std::array<std::size_t, model::count> contacts_per_law() const {
    std::array<std::size_t, model::count> n{};
    for (const auto& k : contacts) ++n[k.h.model];
    return n;
  }

  // Persistent internals exposed to the checkpoint (engine/checkpoint.hpp).
  std::uint64_t next_id_ = 0;
  double skin_ = 0.0;
  double extra_cutoff_ = 0.0;
  bool contacts_built_ = false;
  bool need_rebuild_ = true;
  std::uint64_t dt_every = 0;  ///< recompute dt every N steps too (0 = at rebuilds only)
  std::vector<vec_t> x_ref_;
  std::vector<vec_t> wall_ref_;
  std::vector<vec_t> cf_;
  std::vector<ang_t> cm1_, cm2_;
  std::vector<contact_event> cev_;
  std::vector<std::array<std::uint8_t, 2>> cbrk_;
  std::vector<vec_t> wf_;
  std::vector<ang_t> wm_;
  std::vector<std::uint32_t> csr_start_, csr_;
  std::vector<vec_t> shifts_;  ///< periodic image shifts (derived from dom at rebuild)

 private:
  double kappa_ = 1.0;  ///< RPT time scale dt_RPT / dt in force [-] (theory §1.6.5)

  static double sgn(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

  contact_handle move_state(contact_handle h, typename model::pools& to) const {
    return model::dispatch(h.model, [&](auto I) {
      constexpr std::size_t L = decltype(I)::value;
      return to.template add<L>(pools.template get<L>()[h.index]);
    });
  }

  bool skin_used_up() const {
    if (need_rebuild_) return true;
    const auto n = static_cast<std::int64_t>(P.size());
    double m2 = 0.0;
#pragma omp parallel for reduction(max : m2) schedule(static) if (n >= omp_min_items)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      m2 = std::max(m2, (P.x[i] - x_ref_[i]).squaredNorm());
    }
    const double dp = std::sqrt(m2);
    double dw = 0.0;
    for (std::size_t g = 0; g < groups.size(); ++g)
      dw = std::max(dw, (groups[g].displacement - wall_ref_[g]).norm());
    return 2.0 * dp > skin_ || dp + dw > skin_;
  }

  std::uint8_t min_image(std::uint32_t i, std::uint32_t j) const {
    if (!dom.any_periodic()) return domain<Dim>::no_shift;
    int code = 0, stride = 1;
    for (int a = 0; a < Dim; ++a) {
      int o = 0;
      if (dom.periodic[static_cast<std::size_t>(a)]) {
        const double l = dom.hi[a] - dom.lo[a];
        const double d = P.x[j][a] - P.x[i][a];
        if (d > 0.5 * l) o = -1;
        else if (d < -0.5 * l) o = 1;
      }
      code += (o + 1) * stride;
      stride *= 3;
    }
    return static_cast<std::uint8_t>(code);
  }

  void merge_pairs(const std::vector<neighbour_pair>& pairs) {
    std::vector<pair_contact> out;
    out.reserve(pairs.size() + contacts.size() / 8);
    typename model::pools np;
    model::for_each_law([&](auto I) {
      constexpr std::size_t L = decltype(I)::value;
      np.template get<L>().reserve(L == 0 ? pairs.size() : pools.template get<L>().size());
    });
    auto key = [](std::uint32_t i, std::uint32_t j) {
      return (static_cast<std::uint64_t>(i) << 32) | j;
    };
    std::size_t a = 0, b = 0;
    while (a < pairs.size() || b < contacts.size()) {
      const std::uint64_t ka = a < pairs.size() ? key(pairs[a].i, pairs[a].j) : ~0ull;
      const std::uint64_t kb = b < contacts.size() ? key(contacts[b].i, contacts[b].j) : ~0ull;
      if (ka == kb && (!model::outlives_neighbours(contacts[b].h.model) || contacts[b].keep)) {
        pair_contact k = contacts[b];
        k.image = pairs[a].image;
        k.h = move_state(k.h, np);
        out.push_back(k);
        ++a;
        ++b;
      } else if (ka == kb) {
        // A contact its law let go (a deletable flat joint, theory §3.10) whose pieces are
        // still near: the pair restarts as a new contact of law 0.
        ++b;
      } else if (ka < kb) {
        pair_contact k;
        k.i = pairs[a].i;
        k.j = pairs[a].j;
        k.image = pairs[a].image;
        const kin_t kin = pair_kin(k.i, k.j, k.image);
        k.h = np.create(params, default_model_id, kin);
        out.push_back(k);
        ++a;
      } else {
        const pair_contact& old = contacts[b];
        if (old.keep) {
          pair_contact k = old;
          k.image = min_image(k.i, k.j);
          k.h = move_state(k.h, np);
          out.push_back(k);
        }
        ++b;
      }
    }
    contacts = std::move(out);
    pools = std::move(np);
  }

  kin_t wall_kin(const wall_contact& k) const {
    const auto& w = walls[k.wall];
    const std::size_t i = k.ball;
    double s;
    vec_t foot;
    w.project(P.x[i], s, foot);
    kin_t kin;
    kin.normal = -w.normal;  // from the ball to the wall
    kin.gap = s - P.r[i];
    kin.point = P.x[i] + (P.r[i] + 0.5 * kin.gap) * kin.normal;
    kin.branch1 = kin.point - P.x[i];
    kin.branch2 = kin.point - foot;
    kin.velocity = groups[w.group].velocity - (P.v[i] + spin_cross<Dim>(P.w[i], kin.branch1));
    kin.spin1 = P.w[i];
    kin.spin2 = zero_spin<Dim>();
    kin.radius = P.r[i];
    kin.length = P.r[i];
    kin.mass = P.mass[i];
    kin.dt = dt;
    kin.kappa = kappa_;
    kin.time = t_mech;
    return kin;
  }

  void build_wall_contacts() {
    std::vector<wall_contact> out;
    std::vector<typename wall_law::state> st;
    std::size_t b = 0;  // old contacts are sorted by (ball, wall)
    for (std::uint32_t i = 0; i < P.size(); ++i) {
      for (std::uint32_t w = 0; w < walls.size(); ++w) {
        double s;
        vec_t foot;
        const bool in = walls[w].project(P.x[i], s, foot);
        const bool near = in && s - P.r[i] < skin_ && s > -P.r[i];
        while (b < wcontacts.size() &&
               (wcontacts[b].ball < i || (wcontacts[b].ball == i && wcontacts[b].wall < w)))
          ++b;
        const bool had = b < wcontacts.size() && wcontacts[b].ball == i && wcontacts[b].wall == w;
        if (!near) continue;
        wall_contact k{i, w, had ? wcontacts[b].active : std::uint8_t{0}};
        out.push_back(k);
        if (had) st.push_back(wstates[b]);
        else st.push_back(wall_law::initial(wall_params, wall_kin(k)));
      }
    }
    wcontacts = std::move(out);
    wstates = std::move(st);
  }

  void build_csr() {
    const std::size_t n = P.size();
    csr_start_.assign(n + 1, 0);
    for (const auto& k : contacts) {
      ++csr_start_[k.i + 1];
      ++csr_start_[k.j + 1];
    }
    for (std::size_t i = 0; i < n; ++i) csr_start_[i + 1] += csr_start_[i];
    csr_.resize(csr_start_[n]);
    std::vector<std::uint32_t> fill(csr_start_.begin(), csr_start_.end() - 1);
    for (std::uint32_t c = 0; c < contacts.size(); ++c) {
      csr_[fill[contacts[c].i]++] = c;                // piece 1
      csr_[fill[contacts[c].j]++] = c | 0x80000000u;  // piece 2
    }
  }

  // The second ball of a contact is anywhere in the particle arrays, and its loads missed the
  // cache (17 % of the contact loop in the profile): fetch it, and the contact's law state,
  // 8 contacts ahead (16, and the first ball too, gained nothing). Prefetches change no value.
  static constexpr std::size_t prefetch_ahead = 8;
  void prefetch_contact(const pair_contact& k) const {
    __builtin_prefetch(&P.x[k.j]);
    __builtin_prefetch(&P.v[k.j]);
    __builtin_prefetch(&P.w[k.j]);
    __builtin_prefetch(&P.r[k.j]);
    __builtin_prefetch(&P.mass[k.j]);
    model::dispatch(k.h.model, [&](auto I) {
      constexpr std::size_t L = decltype(I)::value;
      __builtin_prefetch(&pools.template get<L>()[k.h.index]);
    });
  }

  // Flattened: the laws' bodies are inlined into the loop, with no call or spill per
  // contact (B/A 0.95, median of 3 rounds of benchmarks/engine/ab_ucmct.sh; bit-identical).
  [[gnu::flatten]] void evaluate_pairs() {
    const std::size_t nc = contacts.size();
    const std::size_t nb = block_count(nc);
    std::vector<std::array<double, 6>> part(nb);
    std::vector<std::uint8_t> broke(nb, 0);
    const auto nbi = static_cast<std::int64_t>(nb);
    const bool periodic = dom.any_periodic();
#pragma omp parallel for schedule(static) if (static_cast<std::int64_t>(nc) >= omp_min_items)
    for (std::int64_t bb = 0; bb < nbi; ++bb) {
      std::array<double, 6> acc{};
      std::uint8_t any_break = 0;
      const std::size_t lo = static_cast<std::size_t>(bb) * reduce_block;
      const std::size_t hi = std::min(nc, lo + reduce_block);
      for (std::size_t c = lo; c < hi; ++c) {
        if (c + prefetch_ahead < nc) prefetch_contact(contacts[c + prefetch_ahead]);
        auto& k = contacts[c];
        const vec_t xj = periodic ? vec_t(P.x[k.j] + shift_of(k.image)) : P.x[k.j];
        if (!k.active && model::skips_when_open(k.h.model)) {
          const double lim = P.r[k.i] + P.r[k.j] + model::open_gap(params, k.h.model);
          if ((xj - P.x[k.i]).squaredNorm() > lim * lim) {
            cf_[c].setZero();
            cm1_[c] = zero_spin<Dim>();
            cm2_[c] = zero_spin<Dim>();
            cev_[c] = contact_event::separated;
            cbrk_[c] = {0, 0};
            continue;
          }
        }
        const kin_t kin = pair_kin_at(k.i, k.j, xj);
        model::dispatch(k.h.model, [&](auto I) {
          constexpr std::size_t L = decltype(I)::value;
          using law = typename model::template law<L>;
          auto& st = pools.template get<L>()[k.h.index];
          const auto r = law::evaluate(std::get<L>(params), st, kin);
          st = r.next;
          cf_[c] = r.force;
          cm1_[c] = r.moment1;
          cm2_[c] = r.moment2;
          cev_[c] = r.events;
          using contract = host_traits<law>;
          k.keep = contract::keep_alive(r) ? 1 : 0;
          const bond_breaks br = contract::breaks(r);
          cbrk_[c] = {br.tension, br.shear};
          any_break |= static_cast<std::uint8_t>(br.tension | br.shear);
          acc[0] += r.energy.strain;
          acc[1] += r.energy.slip;
          acc[2] += r.energy.creep;
          acc[3] += r.energy.dashpot;
        });
        const bool act = !has(cev_[c], contact_event::separated);
        k.active = act ? 1 : 0;
        if (act) {
          acc[4] += cf_[c].norm();
          acc[5] += 1.0;
        }
      }
      part[static_cast<std::size_t>(bb)] = acc;
      broke[static_cast<std::size_t>(bb)] = any_break;
    }
    std::array<double, 6> tot{};
    for (const auto& p : part)
      for (std::size_t q = 0; q < 6; ++q) tot[q] += p[q];
    energy.strain = tot[0];
    energy.slip += tot[1];
    energy.creep += tot[2];
    energy.dashpot += tot[3];
    sum_contact_force = tot[4];
    active_contacts = static_cast<std::uint64_t>(tot[5]);
    for (std::size_t bb = 0; bb < nb; ++bb) {
      if (!broke[bb]) continue;
      const std::size_t lo = bb * reduce_block;
      const std::size_t hi = std::min(nc, lo + reduce_block);
      for (std::size_t c = lo; c < hi; ++c) {
        for (std::uint8_t mode = 0; mode < 2; ++mode) {
          const std::uint8_t cnt = cbrk_[c][mode];
          if (!cnt) continue;
          crack_event<Dim> e;
          e.t_mech = t_mech;
          e.t_rpt = t_rpt;
          e.position = pack<Dim>(contact_point(c));
          e.id1 = P.id[contacts[c].i];
          e.id2 = P.id[contacts[c].j];
          e.mode = static_cast<std::uint8_t>(mode + 1);
          e.count = cnt;
          cracks.push_back(e);
          (mode == 0 ? cracks_tension : cracks_shear) += cnt;
        }
      }
    }
  }

  void evaluate_walls() {
    const auto nw = static_cast<std::int64_t>(wcontacts.size());
    std::vector<std::array<double, 4>> en(wcontacts.size());
#pragma omp parallel for schedule(static) if (nw >= omp_min_items)
    for (std::int64_t cc = 0; cc < nw; ++cc) {
      const auto c = static_cast<std::size_t>(cc);
      auto& k = wcontacts[c];
      const kin_t kin = wall_kin(k);
      const auto r = wall_law::evaluate(wall_params, wstates[c], kin);
      wstates[c] = r.next;
      wf_[c] = r.force;
      wm_[c] = r.moment1;
      k.active = has(r.events, contact_event::separated) ? 0 : 1;
      en[c] = {r.energy.strain, r.energy.slip, r.energy.creep, r.energy.dashpot};
    }
    for (const auto& e : en) {
      energy.strain += e[0];
      energy.slip += e[1];
      energy.creep += e[2];
      energy.dashpot += e[3];
    }
  }

  void accumulate() {
    const auto n = static_cast<std::int64_t>(P.size());
#pragma omp parallel for schedule(static) if (n >= omp_min_items)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      vec_t f = P.f_ext[i];
      ang_t m = zero_spin<Dim>();
      for (std::uint32_t e = csr_start_[i]; e < csr_start_[i + 1]; ++e) {
        const std::uint32_t v = csr_[e];
        const std::uint32_t c = v & 0x7fffffffu;
        if (v & 0x80000000u) {
          f += cf_[c];
          m += cm2_[c];
        } else {
          f -= cf_[c];
          m += cm1_[c];
        }
      }
      P.f[i] = f;
      P.m[i] = m;
    }
    // Walls: few contacts, summed serially in contact order.
    for (auto& g : groups) {
      g.force.setZero();
      g.stiffness.setZero();
      g.contacts = 0;
    }
    for (std::size_t c = 0; c < wcontacts.size(); ++c) {
      const auto& k = wcontacts[c];
      P.f[k.ball] -= wf_[c];
      P.m[k.ball] += wm_[c];
      auto& g = groups[walls[k.wall].group];
      g.force += wf_[c];
      if (k.active) {
        const auto s = host_traits<wall_law>::stiffness(wall_params, wall_kin(k));
        const vec_t nn = walls[k.wall].normal;
        for (int a = 0; a < Dim; ++a) g.stiffness[a] += s.kn * nn[a] * nn[a] + s.ks * (1.0 - nn[a] * nn[a]);
        ++g.contacts;
      }
    }
    for (std::size_t c = 0; c < wcontacts.size(); ++c) sum_contact_force += wcontacts[c].active ? wf_[c].norm() : 0.0;
    for (const auto& k : wcontacts) active_contacts += k.active;
  }
};

}  // namespace rptdem::engine
