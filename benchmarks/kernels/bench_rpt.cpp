// The exact RPT relaxation step alone (sinh_law::step, theory §1.6.4) over arrays of
// (m0, C) pairs, by the relative drop of u = exp(-beta m) in the step, g ~ C sinh(beta m0):
// small steps (g 1e-12..1e-4: the series path, one transcendental call) and large ones
// (g 1e-2..1e2: three calls). Counter: steps per second.
#include <benchmark/benchmark.h>

#include "rptdem/kinetics/presets.hpp"
#include "rptdem/kinetics/rate_laws.hpp"

#include <cmath>
#include <random>
#include <vector>

namespace {

constexpr std::size_t n_steps = 100000;

struct step_inputs {
  std::vector<double> m0, c;
};

// m0 uniform in the mobilised range of a creeping contact, log10 g uniform in [lo, hi].
step_inputs make_inputs(double beta, double log10_g_lo, double log10_g_hi) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> m(0.05, 0.6), e(log10_g_lo, log10_g_hi);
  step_inputs in;
  in.m0.resize(n_steps);
  in.c.resize(n_steps);
  for (std::size_t i = 0; i < n_steps; ++i) {
    in.m0[i] = m(gen);
    in.c[i] = std::pow(10.0, e(gen)) / std::sinh(beta * in.m0[i]);
  }
  return in;
}

void bm_rpt_step(benchmark::State& st, double log10_g_lo, double log10_g_hi) {
  const auto p = rptdem::presets::slate();
  const step_inputs in = make_inputs(p.beta, log10_g_lo, log10_g_hi);
  for (auto _ : st) {
    for (std::size_t i = 0; i < n_steps; ++i) {
      const rptdem::relax_step r = rptdem::sinh_law::step(p, in.m0[i], in.c[i]);
      benchmark::DoNotOptimize(r);
    }
  }
  st.counters["steps_per_second"] = benchmark::Counter(
      static_cast<double>(st.iterations() * n_steps), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK_CAPTURE(bm_rpt_step, small, -12.0, -4.0)->Name("RptStep/small")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(bm_rpt_step, large, -2.0, 2.0)->Name("RptStep/large")->Unit(benchmark::kMicrosecond);
