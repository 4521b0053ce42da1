// Installation of the hybrid LM + FJ material (theory §3.9, 4): the assigned LM fraction
// is exact, types follow phi_B, and an installed sample at rest stays at rest.
#include <doctest/doctest.h>

#include "bonded_sample.hpp"

#include <cmath>

using namespace rptdem;
using test::hyb2;

namespace {
// The shared test material (bonded_sample.hpp) with stronger bonds and RPT in real time.
void material(hyb2& s) {
  test::material(s);
  auto& fj = std::get<1>(s.params);
  fj.sigma_c = 2e6;
  fj.coh = 5e6;
  s.set_kappa(1.0);
}
engine::genesis_spec<2> small_box() {
  engine::genesis_spec<2> g;
  g.size = vec<2>(3e-3, 3e-3);
  g.r_min = 1e-4;
  g.r_max = 1.5e-4;
  g.porosity = 0.18;
  g.seed = 3;
  g.grow_steps = 3000;
  g.sigma0 = 1e5;
  g.static_ratio = 1e-4;
  g.settle_max = 80000;
  return g;
}
}  // namespace

TEST_CASE("installation assigns the exact LM fraction and keeps an installed sample at rest") {
  hyb2 s;
  material(s);
  engine::box<2> b;
  const auto rep = engine::radius_expansion(s, small_box(), b);
  REQUIRE(rep.static_reached);
  engine::install_spec in;
  in.gap = 2e-5;
  in.lm_fraction = 0.2;
  in.seed = 11;
  in.phi_bonded = 0.9;
  const auto ir = engine::install_hybrid<1>(s, in);
  REQUIRE(ir.candidates > 100);
  CHECK(ir.lm == static_cast<std::size_t>(std::llround(0.2 * static_cast<double>(ir.candidates))));
  CHECK(ir.lm + ir.bonded + ir.gapped + ir.slit == ir.candidates);
  CHECK(ir.gapped == 0);
  // phi_B = 0.9 of the FJ interfaces are bonded: binomial, 5 sigma band.
  const double nfj = static_cast<double>(ir.bonded + ir.slit);
  CHECK(std::fabs(static_cast<double>(ir.bonded) - 0.9 * nfj) < 5.0 * std::sqrt(nfj * 0.09));

  // At rest: zero the velocities, keep the walls fixed, run 10,000 steps.
  for (auto& g : s.groups())
    for (auto& a : g.axis) a.mode = engine::drive::fixed;
  for (std::size_t i = 0; i < s.P.size(); ++i) {
    s.P.v[i].setZero();
    s.P.w[i] = 0.0;
  }
  s.compute_forces();
  const double strain0 = s.energy().strain;
  REQUIRE(strain0 > 0.0);
  double ke_max = 0.0;
  for (int k = 0; k < 10000; ++k) {
    s.step();
    ke_max = std::max(ke_max, s.kinetic_energy());
  }
  // Stated bound: the kinetic energy never exceeds 1e-8 of the stored strain energy.
  CHECK(ke_max < 1e-8 * strain0);
  CHECK(s.broken_bonds() == 0);
  MESSAGE("KE max / strain energy = " << ke_max / strain0 << ", contacts " << ir.candidates);
}
