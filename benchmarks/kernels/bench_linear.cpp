// Linear Model evaluate() throughput over a realistic array of contacts (1e5 contacts,
// states and kinematics in memory, not one contact in cache), 2D and 3D, with and without
// RPT. Counter: contacts per second.
#include <benchmark/benchmark.h>

#include "rptdem/contact/linear.hpp"
#include "rptdem/kinetics/presets.hpp"

#include <random>
#include <vector>

namespace {

constexpr std::size_t n_contacts = 100000;

template <int Dim, class K>
struct lm_fixture {
  using law = rptdem::linear_model<Dim, K>;
  typename law::params p;
  std::vector<rptdem::contact_kinematics<Dim>> kin;
  std::vector<typename law::state> state;

  lm_fixture() {
    p.kn = 4e10;
    p.ks = 2e10;
    p.mu = 0.6;
    if constexpr (K::enabled) p.rpt = rptdem::presets::slate();
    std::mt19937_64 gen(1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    kin.resize(n_contacts);
    for (auto& k : kin) {
      rptdem::vec<Dim> n;
      for (int d = 0; d < Dim; ++d) n[d] = u(gen);
      k.normal = n.normalized();
      k.gap = -1e-6 * (1.0 + u(gen));
      for (int d = 0; d < Dim; ++d) k.velocity[d] = 1e-3 * u(gen);
      k.branch1 = -1e-3 * k.normal;
      k.branch2 = 1e-3 * k.normal;
      k.radius = 1e-3;
      k.length = 2e-3;
      k.dt = 1e-7;
      k.kappa = 1e4;
    }
    state.resize(n_contacts);
    for (std::size_t i = 0; i < n_contacts; ++i) state[i] = law::initial(p, kin[i]);
    for (int warm = 0; warm < 3; ++warm)  // build up shear forces
      for (std::size_t i = 0; i < n_contacts; ++i) state[i] = law::evaluate(p, state[i], kin[i]).next;
  }
};

template <int Dim, class K>
void bm_linear(benchmark::State& st) {
  lm_fixture<Dim, K> f;
  using law = typename lm_fixture<Dim, K>::law;
  for (auto _ : st) {
    for (std::size_t i = 0; i < n_contacts; ++i) {
      const auto r = law::evaluate(f.p, f.state[i], f.kin[i]);
      f.state[i] = r.next;
      benchmark::DoNotOptimize(r.force);
    }
    benchmark::ClobberMemory();
  }
  st.counters["contacts_per_second"] = benchmark::Counter(
      static_cast<double>(st.iterations() * n_contacts), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(bm_linear<2, rptdem::no_rpt>)->Name("Linear/2D/no_rpt")->Unit(benchmark::kMillisecond);
BENCHMARK(bm_linear<2, rptdem::rpt<>>)->Name("Linear/2D/rpt")->Unit(benchmark::kMillisecond);
BENCHMARK(bm_linear<3, rptdem::no_rpt>)->Name("Linear/3D/no_rpt")->Unit(benchmark::kMillisecond);
BENCHMARK(bm_linear<3, rptdem::rpt<>>)->Name("Linear/3D/rpt")->Unit(benchmark::kMillisecond);
