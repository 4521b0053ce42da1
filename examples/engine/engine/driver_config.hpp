// engine/driver_config.hpp: the material and host keys of the drivers' config schema
// (engine/driver_schema.hpp, and the cases' schemas that reuse its keys) bound to a
// simulation's law parameters and settings. One binding for every driver, so a key means
// the same thing in rptdem_engine_run and in each case.
#pragma once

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

}  // namespace rptdem::engine
