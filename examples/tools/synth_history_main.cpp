// rptdem_creep_signature_synth: writes a synthetic multistage creep history built from the
// analytic curves of creep_signature/synthetic.hpp, for the CLI tests (and as a demo input).
// Stages 0-3: Burgers-like primary + secondary at rising stress; stage 4: three-stage creep
// cut at failure (flag column). Crack count follows creep strain; the steady rate grows
// exponentially with stress, so the stress trends of theory §7.2.2 (i'), (ii') are met.
// Usage: rptdem_creep_signature_synth OUT.csv [noise_sigma]
#include "creep_signature/synthetic.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " OUT.csv [noise_sigma]\n";
    return 2;
  }
  const double sigma = argc > 2 ? std::atof(argv[2]) : 0.0;
  namespace syn = rptdem::tools::synthetic;
  std::ofstream out(argv[1]);
  if (!out) {
    std::cerr << "cannot write " << argv[1] << "\n";
    return 2;
  }
  out << "# synthetic multistage creep history (rptdem_creep_signature_synth)\n";
  out << "time_s,stage,strain,stress_MPa,cracks,failed\n";
  out.precision(12);
  const double T = 12.0;    // stage duration [s] (theory §6(b): 12 s per stage)
  const int rows = 600;     // per stage
  double t0 = 0.0, eps0 = 0.0;
  std::mt19937 gen(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int k = 0; k < 5; ++k) {
    const double stress = 50.0 + 10.0 * k;
    const double b = 1e-5 * std::exp(0.1 * (stress - 50.0));  // steady rate [1/s]
    const double inst = 1e-3;                                  // instantaneous strain per step
    const bool last = k == 4;
    const double t_f = 6.0;  // failure stage: divergence at 6 s, cut at 5.9 s
    // Primary amplitudes scale with the steady rate; the failure stage's log-time primary
    // decays to ~3 b at t_f / 2, its tertiary term c / (t_f - t) reaches ~100 b at the cut.
    const auto c = last ? syn::three_stage(2.0 * t_f * b, 0.05 * T, b, b * 1.0, 1.0, t_f)
                        : syn::burgers(20.0 * T * b, 0.05 * T, b);
    const double span = last ? 5.9 : T;
    for (int i = 0; i < rows; ++i) {
      const double t = span * i / (rows - 1);
      const double ramp = std::min(1.0, t / (0.02 * T));
      const double creep = c.strain(t);
      const double eps = eps0 + inst * ramp + creep + (sigma > 0 ? sigma * noise(gen) : 0.0);
      const long cracks = std::lround(1e6 * (eps0 + creep));
      const int failed = last && i == rows - 1 ? 1 : 0;
      out << t0 + t << "," << k << "," << eps << "," << stress << "," << cracks << "," << failed
          << "\n";
    }
    eps0 += inst + c.strain(span);
    t0 += span + span / (rows - 1);
  }
  return 0;
}
