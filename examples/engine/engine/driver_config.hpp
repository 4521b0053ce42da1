// engine/driver_config.hpp: the material and host keys of the drivers' config schema
// (engine/driver_schema.hpp, and the cases' schemas that reuse its keys) bound to a
// simulation's law parameters and settings. One binding for every driver, so a key means
// the same thing in rptdem_engine_run and in each case.
#pragma once

#include "engine/genesis.hpp"
#include "engine/install.hpp"
#include "io/config.hpp"

#include "rptdem/kinetics/presets.hpp"

#include <string>
#include <tuple>

namespace rptdem::engine {

/// Sets the LM (law 0), wall and flat-joint (law 1) parameters and the host settings of s
/// from the config c.
template <class Sim>
void configure_from(Sim& s, const io::config& c) {
  const auto rpt = c.get<std::string>("rpt.material") == "slate" ? presets::slate()
                                                                  : presets::pseudo_rock();
  auto& lm = std::get<0>(s.params);
  lm.emod = c.get<double>("lm.emod");
  lm.kratio = c.get<double>("lm.kratio");
  lm.mu = c.get<double>("lm.mu");
  lm.rpt = rpt;
  s.wall_params = lm;
  s.wall_params.mu = c.get<double>("wall.mu");
  auto& fj = std::get<1>(s.params);
  fj.emod = c.get<double>("fj.emod");
  fj.kratio = c.get<double>("fj.kratio");
  fj.sigma_c = c.get<double>("fj.sigma_c");
  fj.coh = c.get<double>("fj.coh");
  fj.phi_deg = c.get<double>("fj.phi_deg");
  fj.mu = c.get<double>("fj.mu");
  fj.g_install = c.get<double>("fj.g_install");
  fj.rpt = rpt;
  s.settings.density = c.get<double>("sample.density");
  s.settings.density_scale = c.get<double>("host.density_scale");
  s.settings.kappa = c.get<double>("host.kappa");
  s.settings.lab_map = c.get<double>("host.lab_map");
  s.settings.local_damping = c.get<double>("host.damping");
  s.settings.dt_safety = c.get<double>("host.dt_safety");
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
  return g;
}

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

}  // namespace rptdem::engine
