// engine/genesis.hpp: sample genesis by radius expansion in a box of walls (theory §5.6
// step 1, 3.9): grains of uniform radius distribution [r_min, r_max] are placed at random
// with radii shrunk so the assembly is loose; the radii are grown to their final values
// over `grow_steps` (target porosity reached in the box), then every face is servo-held at
// the isotropic stress sigma0 until the assembly is static. Randomness is splitmix64
// (bit-for-bit reproducible on every platform).
#pragma once

#include "engine/box.hpp"
#include "engine/protocol.hpp"

#include "rptdem/hybrid/pair_hash.hpp"

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rptdem::engine {

template <int Dim>
struct genesis_spec {
  vec<Dim> size = vec<Dim>::Constant(0.01);  ///< box edge lengths [m]
  double r_min = 2.5e-4;             ///< [m]
  double r_max = 4.15e-4;            ///< [m]
  double porosity = 0.16;            ///< target porosity of the grown assembly [-]
  std::uint64_t seed = 1;
  double initial_scale = 0.0;        ///< radius factor at placement; 0 = loose automatic
  std::uint64_t grow_steps = 3000;
  double sigma0 = 1e5;               ///< isotropic stress of equilibration [Pa]
  double static_ratio = 1e-3;        ///< R_u below which the sample is static [-]
  double stress_tolerance = 5e-3;    ///< relative deviation of each face from sigma0 [-]
  std::uint64_t settle_min = 2000;
  std::uint64_t settle_max = 200000;
  std::uint64_t pack_max = 0;        ///< frictionless packing step limit; 0 = settle_max / 4
  double servo_v_max = 0.0;          ///< > 0: servo speed limit [m/s]; 0 = the axis default
  bool frictionless = true;          ///< grain friction off during genesis (dense packing)

  void validate() const {
    for (int a = 0; a < Dim; ++a) check::positive("genesis.size", size[a], "m");
    check::positive("genesis.r_min", r_min, "m");
    check::positive("genesis.r_max", r_max, "m");
    if (r_max < r_min) throw parameter_error("genesis.r_max", r_max, "m", "must be >= r_min");
    check::in_range("genesis.porosity", porosity, "-", 0.05, 0.9);
    check::non_negative("genesis.sigma0", sigma0, "Pa");
  }
};

/// Number of grains that fill the box at the target porosity, unrounded (it may lie beyond
/// every integer type: callers bound it before they convert it):
/// N = (1 - n) V / E[grain volume] with R uniform in [a, b].
template <int Dim>
inline double grain_estimate(const genesis_spec<Dim>& g) {
  const double a = g.r_min, b = g.r_max;
  double v = 1.0;
  for (int d = 0; d < Dim; ++d) v *= g.size[d];
  double mean;
  if constexpr (Dim == 2) mean = pi * (a * a + a * b + b * b) / 3.0;  // pi E[R^2] x 1 m
  else mean = 4.0 / 3.0 * pi * (a + b) * (a * a + b * b) / 4.0;       // 4/3 pi E[R^3]
  return (1.0 - g.porosity) * v / mean;
}
template <int Dim>
inline std::size_t grains_for(const genesis_spec<Dim>& g) {
  return static_cast<std::size_t>(std::llround(grain_estimate(g)));
}

struct genesis_report {
  std::size_t grains = 0;
  double porosity = 0.0;        ///< final porosity in the box [-]
  std::uint64_t steps = 0;
  bool static_reached = false;
  double stress_error = 0.0;    ///< worst relative face-stress deviation from sigma0 [-]
};

/// Porosity of the box: 1 - sum of grain volumes / box volume (grains are inside the box).
template <class Sim>
double box_porosity(const Sim& s, const box<Sim::dim>& b) {
  double vs = 0.0;
  for (std::size_t i = 0; i < s.P.size(); ++i) {
    const double r = s.P.r[i];
    vs += Sim::dim == 2 ? pi * r * r * thickness_2d : 4.0 / 3.0 * pi * r * r * r;
  }
  return 1.0 - vs / b.volume(s);
}

/// Told where a genesis is, for a progress line: its phase ("genesis: radius expansion", ...),
/// the share of the phase done (of its step limit while it equilibrates) and the steps so far.
using genesis_progress =
    std::function<void(const std::string& phase, double fraction, std::uint64_t step)>;

/// Builds the box and the grains in s (which must be empty) and equilibrates at sigma0.
/// The laws' params and the host settings must be set before. `report`, if set, is called at
/// each phase's start and every 100 steps; it only reads.
template <class Sim>
genesis_report radius_expansion(Sim& s, const genesis_spec<Sim::dim>& g, box<Sim::dim>& b,
                                const genesis_progress& report = {}) {
  constexpr int Dim = Sim::dim;
  g.validate();
  const vec<Dim> lo = vec<Dim>::Zero();
  const vec<Dim> hi = g.size;
  b = make_box(s, lo, hi);
  const std::size_t n = grains_for(g);
  splitmix64 rng(g.seed);
  std::vector<double> r_final(n);
  // Loose start: the radii shrunk so the solid fraction is about a third of the target.
  const double s0 = g.initial_scale > 0.0
                        ? g.initial_scale
                        : std::pow(0.35, 1.0 / Dim);
  for (std::size_t i = 0; i < n; ++i) {
    r_final[i] = g.r_min + (g.r_max - g.r_min) * unit_interval(rng());
    vec<Dim> x;
    for (int d = 0; d < Dim; ++d) {
      const double m = r_final[i];
      x[d] = lo[d] + m + (hi[d] - lo[d] - 2.0 * m) * unit_interval(rng());
    }
    s.add_particle(x, s0 * r_final[i]);
  }
  const auto mu_grains = s.friction();
  if (g.frictionless) s.set_friction({});
  s.prepare();
  genesis_report rep;
  rep.grains = n;

  protocol<Sim> pr;
  stage<Sim> grow;
  grow.name = "genesis: radius expansion";
  grow.steps = g.grow_steps;
  double grown_since = 0.0;
  double last_scale = s0;
  grow.on_step = [&](Sim& sim, double f) {
    const double sc = s0 + (1.0 - s0) * std::min(1.0, f * 1.25);  // last 20 %: settle
    if (sc == last_scale) return;
    for (std::size_t i = 0; i < n; ++i) sim.set_radius(i, sc * r_final[i]);
    grown_since += (sc - last_scale) * g.r_max;
    last_scale = sc;
    // set_radius asks for a rebuild; only rebuild when growth used a tenth of the skin.
    if (grown_since < 0.1 * sim.skin()) sim.keep_neighbours();
    else grown_since = 0.0;
  };
  pr.stages.push_back(grow);

  // Equilibrate at sigma0: first frictionless (the grains pack densely), then with the
  // grains' friction restored (in the params and in every contact state made during genesis,
  // through the host contract's friction).
  auto settled = [&](Sim& sim) {
    if (sim.unbalanced_ratio() >= g.static_ratio) return false;
    for (int f = 0; f < 2 * Dim; ++f)
      if (std::fabs(b.stress(sim, f) / g.sigma0 - 1.0) > g.stress_tolerance) return false;
    return true;
  };
  stage<Sim> settle;
  settle.name = "genesis: equilibrate at sigma0";
  settle.axes = b.servo_all(g.sigma0);
  if (g.servo_v_max > 0.0)
    for (auto& a : settle.axes) a.v_max = g.servo_v_max;
  settle.min_steps = g.settle_min;
  settle.max_steps = g.settle_max;
  settle.check_every = 100;
  settle.on_step = [&](Sim& sim, double) { b.update_areas(sim); };
  settle.until = settled;
  if (g.frictionless) {
    stage<Sim> pack = settle;
    pack.name = "genesis: frictionless packing at sigma0";
    pack.max_steps = g.pack_max > 0 ? g.pack_max : g.settle_max / 4;
    pr.stages.push_back(pack);
    settle.on_start = [&](Sim& sim) { sim.set_friction(mu_grains); };
  }
  pr.stages.push_back(settle);
  while (!pr.done()) {
    if (report && (!pr.started || s.step_count() % 100 == 0))
      report(pr.stages[pr.index].name, pr.started ? pr.fraction(s) : 0.0, s.step_count());
    pr.advance(s);
  }
  rep.steps = s.step_count();
  rep.porosity = box_porosity(s, b);
  rep.static_reached = settled(s);
  for (int f = 0; f < 2 * Dim; ++f)
    rep.stress_error = std::max(rep.stress_error, std::fabs(b.stress(s, f) / g.sigma0 - 1.0));
  return rep;
}

}  // namespace rptdem::engine
