// engine/simulation.hpp: the DEM host (theory §5.1) over grains, walls and persistent
// contacts carrying each law's state, with a hybrid set of laws (rptdem::hybrid<Laws...>;
// law 0 is the default law: new contacts and all ball-wall contacts). The engine asks the
// laws only through the host contract (rptdem/core/host_contract.hpp).
// The simulation is its public interface over the pieces it owns, each one concept:
//   run_clock      steps, t_mech, t_RPT, dt and kappa (engine/run_clock.hpp)
//   wall_set       walls and the rigid groups that move them (engine/wall_set.hpp)
//   contact_set    contacts, their states and last results, neighbour merge, keep-alive,
//                  per-grain lists (engine/contact_set.hpp)
//   verlet_skin    when to rebuild the neighbour list (engine/verlet_skin.hpp)
//   contact_tally  cracks, energies, contact force and count (engine/contact_tally.hpp)
// and the step runs the cycle (engine/cycle.hpp) over them. The grains (particles) and the
// settings and params are the host's to set; everything else changes through members.
#pragma once

#include "engine/cell_grid.hpp"
#include "engine/contact_kinematics.hpp"
#include "engine/contact_set.hpp"
#include "engine/contact_tally.hpp"
#include "engine/cycle.hpp"
#include "engine/particles.hpp"
#include "engine/reduce.hpp"
#include "engine/run_clock.hpp"
#include "engine/thread_team.hpp"
#include "engine/time_step.hpp"
#include "engine/verlet_skin.hpp"
#include "engine/wall_set.hpp"
#include "engine/walls.hpp"

#include "rptdem/core/host_contract.hpp"
#include "rptdem/hybrid/hybrid.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace rptdem::engine {

/// Host settings (theory §5.1-5.3).
template <int Dim>
struct host_settings {
  double local_damping = 0.7;   ///< alpha_d of PFC local damping, per DOF [-] (5.2)
  double dt_safety = 0.8;       ///< f_s: dt = f_s dt_crit [-] (5.3)
  double dt_fixed = 0.0;        ///< > 0: use this time step instead [s]
  std::uint64_t dt_every = 0;   ///< > 0: recompute dt every this many steps too, not only at rebuilds [-]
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
  using friction_values = std::array<double, model::count>;  ///< one per law [-]

  /// The host's: settings, the laws' params (grain-grain, one per law; ball-wall, law 0's)
  /// and the domain, set before prepare().
  host_settings<Dim> settings;
  typename model::params params{};
  typename wall_law::params wall_params{};
  domain<Dim> dom;
  /// The grains. The host reads them and sets velocities, external forces and flags; it adds
  /// and removes grains through add_particle and remove_particles, and calls invalidate()
  /// after moving any by hand.
  particles<Dim> P;

  simulation() = default;

  // ---------------------------------------------------------------------------------------
  // Set-up.

  /// Validates settings and law params.
  void prepare() {
    settings.validate();
    model::validate(params);
    wall_params.validate();
  }

  std::uint32_t add_particle(const vec_t& x, double r) {
    P.add(x, r, settings.density * settings.density_scale, next_id_++);
    nl_.invalidate();
    return static_cast<std::uint32_t>(P.size() - 1);
  }
  void set_radius(std::size_t i, double r) {
    P.set_radius(i, r, settings.density * settings.density_scale);
    nl_.invalidate();
  }
  std::uint32_t add_group(std::string name) { return walls_.add_group(std::move(name)); }
  std::uint32_t add_wall(wall<Dim> w) {
    const std::uint32_t i = walls_.add_wall(std::move(w));
    nl_.invalidate();
    return i;
  }
  /// The walls; after changing one's geometry, call invalidate().
  std::span<wall<Dim>> walls() { return walls_.walls(); }
  std::span<const wall<Dim>> walls() const { return walls_.walls(); }
  std::span<wall_group<Dim>> groups() { return walls_.groups(); }
  std::span<const wall_group<Dim>> groups() const { return walls_.groups(); }
  /// Wall group g; throws std::out_of_range for a group that does not exist.
  wall_group<Dim>& group(std::size_t g) { return walls_.group(g); }
  const wall_group<Dim>& group(std::size_t g) const { return walls_.group(g); }

  /// Forces a neighbour rebuild at the next step (after the host changed geometry).
  void invalidate() { nl_.invalidate(); }
  /// Withdraws the rebuild set_radius asked for: the host knows the change stayed within
  /// the skin (genesis grows radii by small steps).
  void keep_neighbours() { nl_.keep(); }

  /// Removes the grains with remove[i] != 0 and their contacts (tunnel excavation). Returns,
  /// per remaining grain, the force the removed grains exerted on it at the last step, so a
  /// host can replace them by boundary forces it releases in stages.
  std::vector<vec_t> remove_particles(const std::vector<std::uint8_t>& remove) {
    const std::vector<vec_t> carried = contacts_.forces_from(remove, P.size());
    std::vector<std::uint8_t> keep(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) keep[i] = remove[i] ? 0 : 1;
    const auto map = P.compact(keep);
    std::vector<vec_t> out;
    out.reserve(P.size());
    for (std::size_t i = 0; i < map.size(); ++i)
      if (map[i] >= 0) out.push_back(carried[i]);
    contacts_.renumber(map);
    nl_.invalidate();
    return out;
  }

  /// The grain-grain laws' Coulomb friction (host contract friction), in law order.
  friction_values friction() const {
    friction_values mu{};
    model::for_each_law([&](auto I) {
      constexpr std::size_t L = decltype(I)::value;
      mu[L] = model::template contract<L>::friction(std::get<L>(params));
    });
    return mu;
  }
  /// Gives each law the friction mu[L], in its params and in every state of its contacts
  /// (ball-wall contacts keep theirs): a sample is packed frictionless, then the grains'
  /// friction is restored (theory §5.6 step 1).
  void set_friction(const friction_values& mu) {
    model::for_each_law([&](auto I) {
      constexpr std::size_t L = decltype(I)::value;
      auto& p = std::get<L>(params);
      p = model::template contract<L>::with_friction(p, mu[L]);
    });
    contacts_.set_friction(mu);
  }

  // ---------------------------------------------------------------------------------------
  // Clocks.

  std::uint64_t step_count() const { return clock_.step_count(); }
  double t_mech() const { return clock_.t_mech(); }  ///< mechanical time [s]
  double t_rpt() const { return clock_.t_rpt(); }    ///< RPT time, the paper's t_DEM [s]
  double t_lab() const { return clock_.t_rpt() * settings.lab_map; }  ///< lab time [s]
  double dt() const { return clock_.dt(); }          ///< current time step [s]
  /// The RPT time scale kappa = dt_RPT / dt_DEM in force [-] (theory §1.6.5). The
  /// simulation owns the RPT clock: every kinematics it builds carries this kappa.
  double kappa() const { return clock_.kappa(); }
  /// Sets kappa for the following steps; throws parameter_error unless kappa >= 0
  /// (0: the steps run without RPT).
  void set_kappa(double k) { clock_.set_kappa(k); }
  /// t_mech and t_RPT back to 0 (a host's tests start after sample preparation).
  void reset_times() { clock_.reset_times(); }

  // ---------------------------------------------------------------------------------------
  // The cycle (theory §5.1, engine/cycle.hpp).

  /// One step (theory §5.1): one parallel region, two when the grains used up the skin (the
  /// rebuild runs between them, serially but for its pair search).
  void step() {
    if (nl_.stale()) rebuild();
    if (!(clock_.dt() > 0.0)) update_time_step();
    const auto t0 = std::chrono::steady_clock::now();
    const double h = clock_.dt();
    const cycle::kick<Dim> k{h, settings.local_damping, settings.gravity};
    const int nt = team_.size(std::max(P.size(), contacts_.pairs.size()));
    scratch_.fit(contacts_.pairs.size(), contacts_.walls.size(), nt);
    run_clock ahead = clock_;  // the clocks of the forces, unless a rebuild comes first
    ahead.advance(h);
    bool used_up = false;
#pragma omp parallel num_threads(nt) if (nt > 1)
    {
#pragma omp single nowait
      walls_.move(h);
      const double moved2 = cycle::kick_drift(P, h, nl_.reference(), scratch_);
      if (!nl_.used_up(moved2, walls_.groups())) {
        forces(ahead, &k);
      } else {
#pragma omp single nowait
        used_up = true;
      }
    }
    if (used_up) {
      rebuild();
      clock_.advance(h);
      scratch_.fit(contacts_.pairs.size(), contacts_.walls.size(), nt);
#pragma omp parallel num_threads(nt) if (nt > 1)
      forces(clock_, &k);
    } else {
      clock_ = ahead;
    }
    team_.took(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
               !used_up);
    clock_.count_step();
    if (settings.dt_fixed <= 0.0 && settings.dt_every > 0 &&
        clock_.step_count() % settings.dt_every == 0)
      update_time_step();
  }

  void run(std::uint64_t steps) {
    for (std::uint64_t s = 0; s < steps; ++s) step();
  }

  /// Evaluates every contact at the current positions and velocities and sums the forces
  /// (the cycle without the kicks); usable on its own to refresh forces after setup.
  /// Note: this is a law evaluation, so incremental states advance by v dt (zero at rest).
  void compute_forces() {
    if (nl_.stale()) rebuild();
    const int nt = team_.size(std::max(P.size(), contacts_.pairs.size()));
    scratch_.fit(contacts_.pairs.size(), contacts_.walls.size(), nt);
#pragma omp parallel num_threads(nt) if (nt > 1)
    forces(clock_, nullptr);
  }

  /// Time step from the stiffness criterion of theory §5.3 (engine/time_step.hpp) times
  /// dt_safety, or the fixed one.
  void update_time_step() {
    if (settings.dt_fixed > 0.0) {
      clock_.set_dt(settings.dt_fixed);
      return;
    }
    const double crit = critical_step(
        P, contacts_, params, wall_params, [&](std::size_t c) { return pair_kinematics(c); },
        [&](const wall_contact& k) { return cycle::wall_kinematics(P, walls_, k, clock_); });
    if (std::isfinite(crit)) clock_.set_dt(settings.dt_safety * crit);
    if (!(clock_.dt() > 0.0)) throw std::runtime_error("engine: no time step (no grains, no stiffness)");
  }

  /// Rebuild the neighbour list and the contact set now (keeps every state).
  void rebuild() {
    nl_.choose(settings.skin, P.r);
    if (dom.any_periodic())
      for (auto& x : P.x) dom.wrap(x);
    shifts_.refresh(dom);
    const auto found = find_pairs<Dim>(P.x, P.r, dom, nl_.cutoff(), team_.current());
    contacts_.merge(
        found, params,
        [&](std::uint32_t i, std::uint32_t j, std::uint8_t image) { return pair_kin(i, j, image); },
        [&](std::uint32_t i, std::uint32_t j) { return nearest_image(dom, P.x[i], P.x[j]); });
    const double skin = nl_.skin();
    contacts_.merge_walls(
        static_cast<std::uint32_t>(P.size()), static_cast<std::uint32_t>(walls_.walls().size()),
        [&](std::uint32_t i, std::uint32_t w) {
          double s;
          vec_t foot;
          const bool in = walls_.walls()[w].project(P.x[i], s, foot);
          return in && s - P.r[i] < skin && s > -P.r[i];
        },
        [&](const wall_contact& k) {
          return wall_law::initial(wall_params, cycle::wall_kinematics(P, walls_, k, clock_));
        });
    contacts_.build_lists(P.size());
    nl_.mark(P, walls_.groups());
    ++tally_.rebuilds;
    contacts_.fit_results();
    if (settings.dt_fixed > 0.0) clock_.set_dt(settings.dt_fixed);
    else update_time_step();
  }
  /// Rebuilds now with the pairs within gap listed too (installation candidates).
  void rebuild_within(double gap) {
    nl_.reach(gap);
    rebuild();
    nl_.reach(0.0);
  }

  /// Pairs with gap <= gap_max become contacts of the law `assign(c)` returns, their
  /// state made by `make(I, contact index, kinematics)` (installation, theory §3.9 / 4).
  /// Existing states of pairs assigned law 0 are kept. Installed contacts of laws that
  /// outlive the neighbour list are kept beyond it until their law lets them go.
  template <class Assign, class Make>
  std::size_t install(double gap_max, Assign&& assign, Make&& make) {
    rebuild_within(gap_max);
    return contacts_.install(
        gap_max, [&](std::size_t c) { return pair_kinematics(c); }, assign, make);
  }

  // ---------------------------------------------------------------------------------------
  // Contacts (read only).

  /// Grain-grain contacts, sorted by (i, j), in the order of every contact index below.
  std::span<const pair_contact> contacts() const { return contacts_.pairs; }
  std::span<const wall_contact> wall_contacts() const { return contacts_.walls; }
  /// The states of law L's contacts (pair_contact::h.index).
  template <std::size_t L>
  std::span<const typename model::template law_state<L>> states() const {
    return contacts_.pools.template get<L>();
  }
  /// Contact force on piece 2 of contact c at the last evaluation [N].
  const vec_t& contact_force(std::size_t c) const { return contacts_.force[c]; }
  const vec_t& wall_contact_force(std::size_t c) const { return contacts_.wall_force[c]; }
  /// Contact point of contact c (recomputed from the current positions) [m].
  vec_t contact_point(std::size_t c) const { return geometry().point(contacts_.pairs[c]); }
  /// Branch vector L_c = x2 - x1 of contact c [m].
  vec_t branch(std::size_t c) const {
    const auto& k = contacts_.pairs[c];
    return P.x[k.j] + shifts_.of(k.image, dom) - P.x[k.i];
  }
  /// Bonds of contact c now and at installation (host contract).
  bond_counts bonds(std::size_t c) const { return contacts_.bonds(c); }
  /// Number of contacts per law.
  std::array<std::size_t, model::count> contacts_per_law() const { return contacts_.per_law(); }
  /// Kinematics of contact c as the law sees it (for installation and diagnostics).
  kin_t pair_kinematics(std::size_t c) const {
    const auto& k = contacts_.pairs[c];
    return pair_kin(k.i, k.j, k.image);
  }
  double skin() const { return nl_.skin(); }

  // ---------------------------------------------------------------------------------------
  // Tallies and measurements (more in measure.hpp).

  const energy_totals& energy() const { return tally_.energy; }
  /// All crack events of the run.
  std::span<const crack_event<Dim>> cracks() const { return tally_.cracks; }
  std::uint64_t cracks_tension() const { return tally_.cracks_tension; }
  std::uint64_t cracks_shear() const { return tally_.cracks_shear; }
  /// Bonds broken so far, both modes (the crack count of the outputs).
  std::uint64_t broken_bonds() const { return tally_.cracks_tension + tally_.cracks_shear; }
  /// Contacts that carried force at the last step.
  std::uint64_t active_contacts() const { return tally_.active_contacts; }
  /// Neighbour-list rebuilds so far.
  std::uint64_t rebuilds() const { return tally_.rebuilds; }

  double kinetic_energy() const {
    const auto s = fixed_order_sum<1>(P.size(), team_.current(), [&](std::size_t i, auto& a) {
      double e = 0.5 * P.mass[i] * P.v[i].squaredNorm();
      if constexpr (Dim == 2) e += 0.5 * P.inertia[i] * P.w[i] * P.w[i];
      else e += 0.5 * P.inertia[i] * P.w[i].squaredNorm();
      a[0] += e;
    });
    return s[0];
  }

  /// R_u = mean |sum F_b| / mean |F_c| (theory §5.6); 0 when no contact carries force.
  double unbalanced_ratio() const {
    if (tally_.active_contacts == 0 || P.size() == 0) return 0.0;
    const auto s = fixed_order_sum<1>(P.size(), team_.current(), [&](std::size_t i, auto& a) {
      if (!(P.flags[i] & pf_fixed)) a[0] += P.f[i].norm();
    });
    const double mean_f = s[0] / static_cast<double>(P.size());
    const double mean_c = tally_.sum_contact_force / static_cast<double>(tally_.active_contacts);
    return mean_c > 0.0 ? mean_f / mean_c : 0.0;
  }

  /// The dynamic state in checkpoint order (engine/checkpoint.hpp), S = simulation or
  /// const simulation.
  template <class S, class A>
  static void fields(S& s, A& a) {
    particles<Dim>::fields(s.P, a);
    wall_set<Dim>::fields(s.walls_, a);
    run_clock::fields(s.clock_, a);
    contact_tally<Dim>::fields(s.tally_, a);
    contact_set<Dim, model>::fields(s.contacts_, a);
    a(s.next_id_);
    verlet_skin<Dim>::fields(s.nl_, a);
    contact_set<Dim, model>::result_fields(s.contacts_, a);
    if constexpr (!std::is_const_v<S>) s.contacts_.build_wall_lists(s.P.size());  // derived
  }

 private:
  run_clock clock_;
  wall_set<Dim> walls_;
  contact_set<Dim, model> contacts_;
  verlet_skin<Dim> nl_;
  image_shifts<Dim> shifts_;  ///< periodic image shifts (derived from dom at rebuild)
  contact_tally<Dim> tally_;
  std::uint64_t next_id_ = 0;  ///< id of the next grain added

  thread_team team_;             ///< the threads of the steps (no state of the run)
  cycle::scratch<Dim> scratch_;  ///< the working memory of a step (no state of the run)

  cycle::pair_geometry<Dim> geometry() const { return {P, dom, shifts_}; }

  /// Team function: the contacts' forces at the clocks c summed per grain, then the kick k
  /// (none: forces only). Every thread of the region calls it.
  void forces(const run_clock& c, const cycle::kick<Dim>* k) {
    cycle::evaluate_walls(contacts_, P, walls_, wall_params, c, scratch_);
    cycle::evaluate_pairs(contacts_, geometry(), params, c, scratch_);
#pragma omp barrier
#pragma omp single nowait
    cycle::tally_step(contacts_, geometry(), walls_, scratch_, c, tally_);
    cycle::accumulate(contacts_, P, k);
  }
  kin_t pair_kin(std::uint32_t i, std::uint32_t j, std::uint8_t image) const {
    return grain_pair(P, i, j, vec_t(P.x[j] + shifts_.of(image, dom)), clock_);
  }
};

}  // namespace rptdem::engine
