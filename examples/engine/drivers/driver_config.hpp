// drivers/driver_config.hpp: the sample, material and host keys of the drivers' config
// schemas (drivers/driver_schema.hpp, and the cases' schemas), declared once and bound to a
// simulation's genesis, installation, law parameters and settings. One declaration and one
// binding for every driver, so a key means the same thing in rptdem_engine_run and in each
// case, and a key added here reaches all of them.
#pragma once

#include "drivers/rock_material.hpp"
#include "engine/genesis.hpp"
#include "engine/install.hpp"
#include "io/config.hpp"

#include "rptdem/core/bounds.hpp"
#include "rptdem/kinetics/presets.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

namespace rptdem::engine {

/// The defaults a driver gives the keys of declare_bound_keys (the others are common).
struct bound_key_defaults {
  std::int64_t grow_steps = 5000;     ///< sample.grow_steps [steps]
  std::int64_t settle_max = 200000;   ///< sample.settle_max [steps]
  double lm_emod = 35e9;              ///< lm.emod [Pa]
  double fj_emod = 35e9;              ///< fj.emod [Pa]
  double sigma_c = 25e6;              ///< fj.sigma_c [Pa]
  double sigma_c_sd = 5e6;            ///< fj.sigma_c_sd [Pa]
  double coh = 60e6;                  ///< fj.coh [Pa]
  double coh_sd = 12e6;               ///< fj.coh_sd [Pa]
  double lab_map = 1.0;               ///< host.lab_map [-]
  std::string lab_map_doc = "calibrated t_lab / t_RPT";
};

/// Default of sample.max_grains: far above the cases' samples (the UCMCT's default has about
/// 12,000 grains), far below what would exhaust memory or run for weeks [-].
inline constexpr std::int64_t default_max_grains = 1000000;

/// Whether the driver's samples are 3D (its run.dim key, if it has one; else 2D).
inline bool three_d(const io::config& c) {
  return c.keys().find("run.dim") && c.get<int>("run.dim") == 3;
}

/// The grain count genesis_from(c, size) would place, before rounding [-].
inline double estimated_grains(const io::config& c) {
  const bool three = three_d(c);
  genesis_spec<3> g;
  g.r_min = c.get<double>("sample.r_min");
  g.r_max = c.get<double>("sample.r_max");
  g.porosity = c.get<double>("sample.porosity");
  g.size = {c.get<double>("sample.width"), c.get<double>("sample.height"),
            three ? c.get<double>("sample.depth") : 1.0};
  if (three) return grain_estimate(g);
  genesis_spec<2> g2;
  g2.r_min = g.r_min;
  g2.r_max = g.r_max;
  g2.porosity = g.porosity;
  g2.size = {g.size[0], g.size[1]};
  return grain_estimate(g2);
}

/// The sample.* rules: r_min <= r_max, and a sample of at most sample.max_grains grains
/// (the estimate is named in the error, so that a unit slip in a size or radius shows).
/// Reads sample.width, sample.height (and sample.depth with run.dim = 3), which the driver
/// declares.
inline void declare_sample_rules(io::schema& s) {
  s.rule(io::rules::at_most("sample.r_min", "sample.r_max"));
  // The rule names sample.max_grains; the message gives the keys the estimate comes from.
  s.rule({{"sample.max_grains"}, [](const io::config& c) {
            const double n = estimated_grains(c);
            const auto max = c.get<std::int64_t>("sample.max_grains");
            if (n <= static_cast<double>(max)) return std::string();
            const bool three = three_d(c);
            const auto v = [&c](const char* k) { return io::format_double(c.get<double>(k)); };
            return "the sample would hold about " + io::format_double(std::round(n)) +
                   " grains (sample.width x sample.height" + (three ? " x sample.depth" : "") +
                   " = " + v("sample.width") + " x " + v("sample.height") +
                   (three ? " x " + v("sample.depth") : std::string()) +
                   " m, radii sample.r_min .. sample.r_max = " + v("sample.r_min") + " .. " +
                   v("sample.r_max") + " m, porosity " + v("sample.porosity") +
                   "); raise sample.max_grains to run it anyway";
          }});
}

/// Declares the keys that configure_from, genesis_from and install_from read: sample.r_min
/// .. sample.max_grains, lm.*, wall.mu, fj.*, hybrid.*, rpt.material, host.*, and their
/// rules. The sample size and the driver's own keys are the driver's to declare, before.
inline void declare_bound_keys(io::schema& s, const bound_key_defaults& d) {
  using namespace io::checks;
  // The laws' bounds (rptdem/core/bounds.hpp), so that the error names the key.
  const auto modulus = in_range(bounds::modulus_min, bounds::modulus_max);
  const auto ratio = in_range(bounds::ratio_min, bounds::ratio_max);
  const auto coefficient = in_range(0.0, bounds::coefficient_max);
  const auto stress = in_range(0.0, bounds::stress_max);
  // Specimen and genesis (theory §6(a), 5.6 step 1).
  s.real("sample.r_min", 2.5e-4, "m", "smallest grain radius", in_range(bounds::length_min, bounds::length_max));
  s.real("sample.r_max", 4.15e-4, "m", "largest grain radius", in_range(bounds::length_min, bounds::length_max));
  s.real("sample.porosity", 0.16, "-", "target porosity of the radius expansion", in_range(0.05, 0.9));
  s.real("sample.density", 2750.0, "kg/m^3", "grain density", positive());
  s.integer("sample.seed", 1, "-", "seed of the grain placement", non_negative());
  s.real("sample.sigma0", 1e5, "Pa", "isotropic stress of equilibration before installation", positive());
  s.integer("sample.grow_steps", d.grow_steps, "-", "steps of the radius expansion", positive());
  s.integer("sample.settle_max", d.settle_max, "-", "safety step limit of each genesis equilibration (genesis ends at rest: sample.settle_tolerance and sample.settle_ratio)", positive());
  s.integer("sample.pack_steps", 0, "-", "step limit of the frictionless packing before the equilibration (it densifies the sample; a frictionless assembly rattles, so it ends at this limit unless at rest first); 0 = sample.settle_max / 4", non_negative());
  s.real("sample.settle_tolerance", 0.01, "-", "genesis is at rest once every face holds sigma0 within this share ...", in_range(1e-6, 0.5));
  s.real("sample.settle_ratio", 1e-3, "-", "... and R_u is below this (the quasi-static limit, theory §5.6)", in_range(1e-9, 0.1));
  s.integer("sample.max_grains", default_max_grains, "-", "largest grain count genesis may place (the estimate from the size, radii and porosity is checked before anything runs)", positive());
  // Contact laws (theory §2, 3, 4).
  s.real("lm.emod", d.lm_emod, "Pa", "LM effective modulus E*", modulus);
  s.real("lm.kratio", 2.0, "-", "LM stiffness ratio kn/ks", ratio);
  s.real("lm.mu", 0.6, "-", "LM Coulomb friction coefficient", coefficient);
  s.real("wall.mu", 0.0, "-", "ball-wall (platen, side wall) friction coefficient", coefficient);
  s.real("fj.emod", d.fj_emod, "Pa", "FJ effective modulus E*", modulus);
  s.real("fj.kratio", 2.0, "-", "FJ stiffness ratio", ratio);
  s.real("fj.sigma_c", d.sigma_c, "Pa", "FJ mean tensile strength", stress);
  s.real("fj.sigma_c_sd", d.sigma_c_sd, "Pa", "FJ tensile strength standard deviation", stress);
  s.real("fj.coh", d.coh, "Pa", "FJ mean cohesion", stress);
  s.real("fj.coh_sd", d.coh_sd, "Pa", "FJ cohesion standard deviation", stress);
  s.real("fj.phi_deg", 30.0, "deg", "FJ local friction angle", in_range(0.0, 89.9));
  s.real("fj.mu", 0.6, "-", "FJ friction coefficient of unbonded elements", coefficient);
  s.real("fj.g_install", 5e-5, "m", "installation gap g_i", in_range(0.0, bounds::length_max));
  s.real("hybrid.lm_fraction", 0.1, "-", "LM fraction r_LM of the installed contacts", in_range(0.0, 1.0));
  s.integer("hybrid.seed", 1, "-", "seed of the law assignment and strength draws", non_negative());
  s.real("hybrid.phi_bonded", 0.9, "-", "bonded share of the FJ interfaces", in_range(0.0, 1.0));
  s.real("hybrid.phi_gapped", 0.0, "-", "gapped share of the FJ interfaces", in_range(0.0, 1.0));
  s.string("rpt.material", "slate", "RPT parameter set (paper Table 1)", one_of({"slate", "pseudo_rock"}));
  // Host and clocks (theory §1.6.5, 1.6.8, 5.2, 5.3).
  s.real("host.lab_map", d.lab_map, "-", d.lab_map_doc, positive());
  s.real("host.damping", 0.7, "-", "PFC local damping", in_range(0.0, 1.0));
  s.real("host.dt_safety", 0.8, "-", "time step safety factor", in_range(1e-3, 1.0));
  s.real("host.density_scale", 1.0, "-", "mass scaling for quasi-static runs", positive());
  declare_sample_rules(s);
  s.rule(io::rules::sum_at_most({"hybrid.phi_bonded", "hybrid.phi_gapped"}, 1.0));
}

/// Sets the LM, wall (the LM's, law 0) and flat-joint parameters and the host settings of s
/// from the config c.
template <class Sim>
void configure_from(Sim& s, const io::config& c) {
  const auto real = [&c](const char* key) { return c.get<double>(key); };
  const bool slate = c.get<std::string>("rpt.material") == "slate";
  set_rock(s, {.lm = {.emod = real("lm.emod"), .kratio = real("lm.kratio"), .mu = real("lm.mu")},
               .fj = {.emod = real("fj.emod"),
                      .kratio = real("fj.kratio"),
                      .sigma_c = real("fj.sigma_c"),
                      .coh = real("fj.coh"),
                      .phi_deg = real("fj.phi_deg"),
                      .mu = real("fj.mu"),
                      .g_install = real("fj.g_install")},
               .wall_mu = real("wall.mu"),
               .rpt = slate ? presets::slate() : presets::pseudo_rock()});
  s.settings.density = real("sample.density");
  s.settings.density_scale = real("host.density_scale");
  s.settings.lab_map = real("host.lab_map");
  s.settings.local_damping = real("host.damping");
  s.settings.dt_safety = real("host.dt_safety");
}

/// The genesis of a box of the given size from the sample.* keys (radius expansion).
template <int Dim>
genesis_spec<Dim> genesis_from(const io::config& c, const vec<Dim>& size) {
  genesis_spec<Dim> g;
  g.size = size;
  g.r_min = c.get<double>("sample.r_min");
  g.r_max = c.get<double>("sample.r_max");
  g.porosity = c.get<double>("sample.porosity");
  g.seed = static_cast<std::uint64_t>(c.get<std::int64_t>("sample.seed"));
  g.sigma0 = c.get<double>("sample.sigma0");
  g.grow_steps = static_cast<std::uint64_t>(c.get<std::int64_t>("sample.grow_steps"));
  g.settle_max = static_cast<std::uint64_t>(c.get<std::int64_t>("sample.settle_max"));
  g.pack_max = static_cast<std::uint64_t>(c.get<std::int64_t>("sample.pack_steps"));
  g.stress_tolerance = c.get<double>("sample.settle_tolerance");
  g.static_ratio = c.get<double>("sample.settle_ratio");
  return g;
}

/// Validates what genesis_from(c, size) and install_from(c) give and the laws and settings
/// configure_from(s, c) set (throws parameter_error): a driver calls it before it writes
/// anything, so that bad input never leaves a half-written output folder.
template <class Sim>
void validate_bound(const Sim& s, const io::config& c, const vec<Sim::dim>& size);

/// The hybrid installation from the fj.* and hybrid.* keys.
inline install_spec install_from(const io::config& c) {
  install_spec in;
  in.gap = c.get<double>("fj.g_install");
  in.lm_fraction = c.get<double>("hybrid.lm_fraction");
  in.seed = static_cast<std::uint64_t>(c.get<std::int64_t>("hybrid.seed"));
  in.phi_bonded = c.get<double>("hybrid.phi_bonded");
  in.phi_gapped = c.get<double>("hybrid.phi_gapped");
  in.sigma_c_sd = c.get<double>("fj.sigma_c_sd");
  in.coh_sd = c.get<double>("fj.coh_sd");
  return in;
}

template <class Sim>
void validate_bound(const Sim& s, const io::config& c, const vec<Sim::dim>& size) {
  genesis_from<Sim::dim>(c, size).validate();
  install_from(c).validate();
  s.settings.validate();
  Sim::model::validate(s.params);
  s.wall_params.validate();
}

}  // namespace rptdem::engine
