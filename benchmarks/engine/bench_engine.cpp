// Engine benchmarks (docs/engine.md, docs/performance.md): whole-step cost per particle and
// per active contact.
//  * 2D bonded sample: ~10k discs on a jittered hexagonal lattice, every touching pair
//    installed (hybrid LM + FJ, 10 % LM), slate RPT, PFC damping, no walls.
//  * 2D UCMCT specimen: the quick preset's (20 mm x 40 mm, ~2k grains) made as the UCMCT
//    makes it, by radius expansion in a box and hybrid installation, with a short
//    equilibration (seconds, not the preset's 250,000 packing steps), then loaded and held
//    like a creep stage: platen servo at 30 MPa, lateral faces at 0.1 MPa, RPT at kappa 1e6.
//  * 3D packing: the LAMMPS benchmark packing (lammps/prep.in data file in RPTDEM_BENCH_DATA) with
//    LAMMPS' physics (kn 2e5, kt 2/7 kn, mu 0.5, ~3 % normal damping, dt 1e-4, periodic,
//    no local damping), LM contacts without and with RPT; a lattice packing if no file.
// Arguments: threads (1, 2) and the team choice (0: fixed at that count, 1: the engine's
// measured choice, engine/thread_team.hpp). Counters: s_per_contact_step, s_per_particle_step.
#include "drivers/rock_material.hpp"
#include "engine/genesis.hpp"
#include "engine/install.hpp"
#include "engine/simulation.hpp"

#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/contact/linear.hpp"
#include "rptdem/hybrid/pair_hash.hpp"
#include "rptdem/kinetics/presets.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

using namespace rptdem;

namespace {

using hyb2 = engine::simulation<2, linear_model<2>, flat_joint_model<2, 2>>;

std::unique_ptr<hyb2> bonded_2d() {
  auto s = std::make_unique<hyb2>();
  engine::set_rock(*s, {.lm = {.emod = 35e9, .kratio = 2.0, .mu = 0.6},
                        .fj = {.emod = 35e9, .kratio = 2.0, .sigma_c = 25e6, .coh = 60e6,
                               .phi_deg = 30.0, .mu = 0.6, .g_install = 5e-5},
                        .wall_mu = 0.6, .rpt = presets::slate()});
  s->settings.density = 2750.0;
  const double r = 3e-4, a = 2.0 * r * 0.995;
  splitmix64 g(42);
  const int nx = 100, ny = 100;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = (i + 0.5 * (j % 2)) * a, y = j * a * std::sqrt(3.0) / 2.0;
      s->add_particle(vec<2>(x, y), r * (0.99 + 0.02 * unit_interval(g())));
    }
  s->prepare();
  engine::install_spec in;
  in.gap = 5e-5;
  in.lm_fraction = 0.1;
  in.seed = 1;
  engine::install_hybrid<1>(*s, in);
  for (int k = 0; k < 20; ++k) s->step();
  return s;
}

// The UCMCT quick specimen (examples/ucmct: ucmct.toml [preset.quick], preparation.hpp).
std::unique_ptr<hyb2> ucmct_quick_2d() {
  auto s = std::make_unique<hyb2>();
  engine::set_rock(*s, {.lm = {.emod = 52e9, .kratio = 2.0, .mu = 0.6},
                        .fj = {.emod = 52e9, .kratio = 2.0, .sigma_c = 37.7e6, .coh = 90.5e6,
                               .phi_deg = 30.0, .mu = 0.6, .g_install = 5e-5},
                        .wall_mu = 0.0, .rpt = presets::slate()});
  s->settings.density = 2750.0;
  s->settings.local_damping = 0.7;
  // The preset packs for 250,000 steps; a few thousand make the same grains and contacts.
  const engine::genesis_spec<2> g{.size = vec<2>(0.02, 0.04), .seed = 1, .grow_steps = 3000,
                                  .sigma0 = 1e5, .settle_max = 3000, .pack_max = 3000,
                                  .servo_v_max = 1.0};
  engine::box<2> b;
  engine::radius_expansion(*s, g, b);
  engine::install_hybrid<1>(*s, {.gap = 5e-5, .lm_fraction = 0.1, .seed = 1, .phi_bonded = 0.9,
                                 .sigma_c_sd = 7.54e6, .coh_sd = 18.1e6});
  s->set_kappa(1e6);
  auto& top = s->group(b.group[3]).axis[1];
  top.mode = engine::drive::servo;
  top.target = 30e6;
  top.v_max = 2.0;
  for (int f = 0; f < 2; ++f) {
    auto& lat = s->group(b.group[static_cast<std::size_t>(f)]).axis[0];
    lat.mode = engine::drive::servo;
    lat.target = 1e5;
    lat.v_max = 1.0;
  }
  s->group(b.group[2]).axis[1].mode = engine::drive::fixed;
  // The load step, then the hold: the platen has reached the stage stress and barely moves.
  for (int k = 0; k < 6000; ++k) {
    if (k % 100 == 0) b.update_areas(*s);
    s->step();
  }
  return s;
}

template <class Kin>
using sim3 = engine::simulation<3, linear_model<3, Kin>>;

// LAMMPS data file (atom_style sphere): box bounds and "id type diameter density x y z".
template <class Kin>
std::unique_ptr<sim3<Kin>> packing_3d() {
  auto s = std::make_unique<sim3<Kin>>();
  auto& p = std::get<0>(s->params);
  p.kn = 2e5;
  p.ks = 2.0 / 7.0 * 2e5;
  p.mu = 0.5;
  p.beta_n = 0.0286;  // gamma_n = 50 for m_eff of two d = 1 spheres (about 3 % critical)
  if constexpr (requires { p.rpt.alpha; }) p.rpt = presets::slate();
  s->wall_params = p;
  s->settings.local_damping = 0.0;
  s->settings.density = 1.0;
  s->settings.dt_fixed = 1e-4;
  s->settings.skin = 0.2;
  const char* file = std::getenv("RPTDEM_BENCH_DATA");
  bool loaded = false;
  if (file) {
    std::ifstream f(file);
    std::string line;
    bool atoms = false;
    while (std::getline(f, line)) {
      std::istringstream ls(line);
      double lo, hi;
      std::string a, b;
      if (!atoms && line.find("xlo xhi") != std::string::npos) { ls >> lo >> hi; s->dom.lo[0] = lo; s->dom.hi[0] = hi; }
      else if (!atoms && line.find("ylo yhi") != std::string::npos) { ls >> lo >> hi; s->dom.lo[1] = lo; s->dom.hi[1] = hi; }
      else if (!atoms && line.find("zlo zhi") != std::string::npos) { ls >> lo >> hi; s->dom.lo[2] = lo; s->dom.hi[2] = hi; }
      else if (line.rfind("Atoms", 0) == 0) { atoms = true; continue; }
      else if (atoms) {
        if (line.rfind("Velocities", 0) == 0) break;
        long id, type;
        double d, rho, x, y, z;
        if (ls >> id >> type >> d >> rho >> x >> y >> z) {
          s->add_particle(vec<3>(x, y, z), 0.5 * d);
          loaded = true;
        }
      }
    }
  }
  if (!loaded) {  // fallback: a dense jittered cubic lattice of 50k spheres, d in [0.8, 1.2]
    splitmix64 g(7);
    const int nx = 50, ny = 40, nz = 25;
    const double a = 0.9;
    s->dom.lo = vec<3>::Zero();
    s->dom.hi = vec<3>(nx * a, ny * a, nz * a);
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
          s->add_particle(vec<3>((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a),
                          0.5 * (0.8 + 0.4 * unit_interval(g())));
  }
  s->dom.periodic = {true, true, true};
  s->prepare();
  for (int k = 0; k < 20; ++k) s->step();
  return s;
}

template <class Sim>
void time_steps(benchmark::State& state, Sim& s) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  engine::adapt_threads = state.range(1) != 0;
  const int steps = 20;
  const auto rebuilds0 = s.rebuilds();
  std::uint64_t done = 0;
  for (auto _ : state) {
    for (int k = 0; k < steps; ++k) s.step();
    done += steps;
  }
  const double contacts = static_cast<double>(s.active_contacts());
  const double particles = static_cast<double>(s.P.size());
  using C = benchmark::Counter;
  state.counters["contacts"] = contacts;
  state.counters["particles"] = particles;
  state.counters["s_per_contact_step"] = C(contacts * steps, C::kIsIterationInvariantRate | C::kInvert);
  state.counters["s_per_particle_step"] = C(particles * steps, C::kIsIterationInvariantRate | C::kInvert);
  state.counters["s_per_step"] = C(steps, C::kIsIterationInvariantRate | C::kInvert);
  state.counters["rebuilds_per_step"] = static_cast<double>(s.rebuilds() - rebuilds0) / done;
}

void BM_engine_2d_bonded_10k(benchmark::State& state) {
  static auto s = bonded_2d();
  time_steps(state, *s);
}
void BM_engine_2d_ucmct_quick(benchmark::State& state) {
  static auto s = ucmct_quick_2d();
  time_steps(state, *s);
}
void BM_engine_3d_packing_lm(benchmark::State& state) {
  static auto s = packing_3d<no_rpt>();
  time_steps(state, *s);
}
void BM_engine_3d_packing_lm_rpt(benchmark::State& state) {
  static auto s = packing_3d<rpt<sinh_law>>();
  time_steps(state, *s);
}

}  // namespace

// 1 thread; 2 threads fixed; 2 threads at the engine's choice.
void team_args(benchmark::internal::Benchmark* b) {
  b->Args({1, 0})->Args({2, 0})->Args({2, 1})->Unit(benchmark::kMillisecond)->UseRealTime();
}
BENCHMARK(BM_engine_2d_bonded_10k)->Apply(team_args);
BENCHMARK(BM_engine_2d_ucmct_quick)->Apply(team_args);
BENCHMARK(BM_engine_3d_packing_lm)->Apply(team_args);
BENCHMARK(BM_engine_3d_packing_lm_rpt)->Apply(team_args);
BENCHMARK_MAIN();
