// Flat-joint evaluate() throughput over a realistic array of contacts (1e5 contacts with
// randomised kinematics, states and kinematics in memory, not one contact in cache): 2D with
// 2 elements, 3D with 1 x 3 and 2 x 4 elements, RPT on. The states are pre-loaded so the
// array holds a mix of bonded, broken, partially open and sliding elements (about a third of
// the elements unbonded; bonded_fraction reports it). 3D also with quad_points = 0.
// Counter: contacts per second.
#include <benchmark/benchmark.h>

#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/kinetics/presets.hpp"

#include <random>
#include <vector>

namespace {

constexpr std::size_t n_contacts = 100000;

template <class Law, int Quad>
struct fj_fixture {
  static constexpr int D = Law::dim;
  typename Law::params p;
  std::vector<rptdem::contact_kinematics<D>> kin;
  std::vector<typename Law::state> state;
  std::vector<typename Law::state> next;

  fj_fixture() {
    p.emod = 35e9;  // theory §6(a) slate starting set
    p.kratio = 2.0;
    p.sigma_c = 25e6;
    p.coh = 60e6;
    p.phi_deg = 30.0;
    p.mu = 0.6;
    p.rpt = rptdem::presets::slate();
    p.quad_points = Quad;
    p.validate();
    std::mt19937_64 gen(1);
    std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
    kin.resize(n_contacts);
    state.resize(n_contacts);
    for (std::size_t i = 0; i < n_contacts; ++i) {
      auto& k = kin[i];
      rptdem::vec<D> n;
      for (int d = 0; d < D; ++d) n[d] = u(gen);
      k.normal = n.normalized();
      const double r = 0.25e-3 + 0.165e-3 * u01(gen);
      k.radius = r;
      k.length = 2.0 * r;
      k.branch1 = -r * k.normal;
      k.branch2 = r * k.normal;
      k.dt = 1e-8;
      k.kappa = 1e4;
      const double t = u01(gen);
      auto in = rptdem::default_install<D>(p, t < 0.8   ? rptdem::fj_interface::bonded
                                              : t < 0.95 ? rptdem::fj_interface::slit
                                                         : rptdem::fj_interface::gapped);
      in.sigma_c *= 1.0 + 0.2 * u(gen);  // the host's draws
      in.coh *= 1.0 + 0.2 * u(gen);
      in.g_open = 1e-8;
      state[i] = Law::initial(p, k, in);
      // Loading: overlap around 50 MPa, shear, bending; a few steps break some elements.
      const double kn = p.emod / k.length;
      k.gap = -50e6 / kn * (1.0 + 0.8 * u(gen));
      for (int d = 0; d < D; ++d) k.velocity[d] = 20.0 * u(gen);
      if constexpr (D == 2) {
        k.spin1 = 2e5 * u(gen);
        k.spin2 = 2e5 * u(gen);
      } else {
        for (int d = 0; d < 3; ++d) {
          k.spin1[d] = 2e5 * u(gen);
          k.spin2[d] = 2e5 * u(gen);
        }
      }
      for (int warm = 0; warm < 5; ++warm) state[i] = Law::evaluate(p, state[i], k).next;
    }
    next = state;
  }
};

template <class Law, int Quad = 8>
void bm_flat_joint(benchmark::State& st) {
  fj_fixture<Law, Quad> f;
  std::size_t bonded = 0;
  for (const auto& s : f.state) bonded += static_cast<std::size_t>(s.bonded_count());
  for (auto _ : st) {
    for (std::size_t i = 0; i < n_contacts; ++i) {
      const auto r = Law::evaluate(f.p, f.state[i], f.kin[i]);
      f.next[i] = r.next;  // the host's commit, without drifting the benchmark's input
      benchmark::DoNotOptimize(r.force);
    }
    benchmark::ClobberMemory();
  }
  st.counters["contacts_per_second"] = benchmark::Counter(
      static_cast<double>(st.iterations() * n_contacts), benchmark::Counter::kIsRate);
  st.counters["bonded_fraction"] =
      static_cast<double>(bonded) / static_cast<double>(n_contacts * Law::elements);
}

}  // namespace

BENCHMARK(bm_flat_joint<rptdem::flat_joint_model<2, 2>>)
    ->Name("FlatJoint/2D/2")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(bm_flat_joint<rptdem::flat_joint_model<3, 1, 3>>)
    ->Name("FlatJoint/3D/1x3")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(bm_flat_joint<rptdem::flat_joint_model<3, 2, 4>>)
    ->Name("FlatJoint/3D/2x4")
    ->Unit(benchmark::kMillisecond);
// quad_points = 0: partly open 3D elements in closed form instead of 8-point Gauss-Legendre.
BENCHMARK(bm_flat_joint<rptdem::flat_joint_model<3, 1, 3>, 0>)
    ->Name("FlatJoint/3D/1x3/exact")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(bm_flat_joint<rptdem::flat_joint_model<3, 2, 4>, 0>)
    ->Name("FlatJoint/3D/2x4/exact")
    ->Unit(benchmark::kMillisecond);
