// Engine benchmarks (docs/engine.md): whole-step cost per particle and per active contact.
//  * 2D bonded sample: ~10k discs on a jittered hexagonal lattice, every touching pair
//    installed (hybrid LM + FJ, 10 % LM), slate RPT, PFC damping, walls fixed.
//  * 3D packing: the LAMMPS benchmark packing (lammps/prep.in data file in RPTDEM_BENCH_DATA) with
//    LAMMPS' physics (kn 2e5, kt 2/7 kn, mu 0.5, ~3 % normal damping, dt 1e-4, periodic,
//    no local damping), LM contacts without and with RPT; a lattice packing if no file.
// Threads: the benchmark argument (1, 2). Counters: s_per_contact_step, s_per_particle_step.
#include "drivers/rock_material.hpp"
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
  const int steps = 20;
  for (auto _ : state) {
    for (int k = 0; k < steps; ++k) s.step();
  }
  const double contacts = static_cast<double>(s.active_contacts());
  const double particles = static_cast<double>(s.P.size());
  using C = benchmark::Counter;
  state.counters["contacts"] = contacts;
  state.counters["particles"] = particles;
  state.counters["s_per_contact_step"] = C(contacts * steps, C::kIsIterationInvariantRate | C::kInvert);
  state.counters["s_per_particle_step"] = C(particles * steps, C::kIsIterationInvariantRate | C::kInvert);
  state.counters["s_per_step"] = C(steps, C::kIsIterationInvariantRate | C::kInvert);
}

void BM_engine_2d_bonded_10k(benchmark::State& state) {
  static auto s = bonded_2d();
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

BENCHMARK(BM_engine_2d_bonded_10k)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_engine_3d_packing_lm)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_engine_3d_packing_lm_rpt)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
