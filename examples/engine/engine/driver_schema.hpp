// engine/driver_schema.hpp: the config keys of rptdem_engine_run (a bonded sample: genesis,
// installation, confinement, then axial creep stages) and its presets. Every key has a
// unit and a check, so a bad value is an error naming the key (io/config.hpp).
#pragma once

#include "io/config.hpp"

namespace rptdem::engine {

inline io::schema driver_schema() {
  using namespace io::checks;
  io::schema s;
  s.integer("run.dim", 2, "-", "2 (discs of unit thickness) or 3 (spheres)", in_range(2, 3));
  s.real("sample.width", 0.01, "m", "box width (x)", positive());
  s.real("sample.height", 0.02, "m", "box height (y, the loading axis)", positive());
  s.real("sample.depth", 0.01, "m", "box depth (z, 3D only)", positive());
  s.real("sample.r_min", 2.5e-4, "m", "smallest grain radius", positive());
  s.real("sample.r_max", 4.15e-4, "m", "largest grain radius", positive());
  s.real("sample.porosity", 0.16, "-", "target porosity of the radius expansion", in_range(0.05, 0.9));
  s.real("sample.density", 2750.0, "kg/m^3", "grain density", positive());
  s.integer("sample.seed", 1, "-", "seed of the grain placement", non_negative());
  s.real("sample.sigma0", 1e5, "Pa", "isotropic stress of equilibration before installation", positive());
  s.integer("sample.grow_steps", 5000, "-", "steps of the radius expansion", positive());
  s.integer("sample.settle_max", 200000, "-", "step limit of each genesis equilibration", positive());
  s.real("lm.emod", 35e9, "Pa", "LM effective modulus E*", positive());
  s.real("lm.kratio", 2.0, "-", "LM stiffness ratio kn/ks", positive());
  s.real("lm.mu", 0.6, "-", "LM Coulomb friction coefficient", non_negative());
  s.real("wall.mu", 0.0, "-", "ball-wall friction coefficient", non_negative());
  s.real("fj.emod", 35e9, "Pa", "FJ effective modulus E*", positive());
  s.real("fj.kratio", 2.0, "-", "FJ stiffness ratio", positive());
  s.real("fj.sigma_c", 25e6, "Pa", "FJ mean tensile strength", non_negative());
  s.real("fj.sigma_c_sd", 5e6, "Pa", "FJ tensile strength standard deviation", non_negative());
  s.real("fj.coh", 60e6, "Pa", "FJ mean cohesion", non_negative());
  s.real("fj.coh_sd", 12e6, "Pa", "FJ cohesion standard deviation", non_negative());
  s.real("fj.phi_deg", 30.0, "deg", "FJ local friction angle", in_range(0.0, 89.9));
  s.real("fj.mu", 0.6, "-", "FJ friction coefficient of unbonded elements", non_negative());
  s.real("fj.g_install", 5e-5, "m", "installation gap g_i", non_negative());
  s.real("hybrid.lm_fraction", 0.1, "-", "LM fraction r_LM of the installed contacts", in_range(0.0, 1.0));
  s.integer("hybrid.seed", 1, "-", "seed of the law assignment and strength draws", non_negative());
  s.real("hybrid.phi_bonded", 0.9, "-", "bonded share of the FJ interfaces", in_range(0.0, 1.0));
  s.real("hybrid.phi_gapped", 0.0, "-", "gapped share of the FJ interfaces", in_range(0.0, 1.0));
  s.string("rpt.material", "slate", "RPT parameter set (paper Table 1)", one_of({"slate", "pseudo_rock"}));
  s.real("host.kappa", 1.0, "-", "RPT time scale dt_RPT/dt_DEM", positive());
  s.real("host.lab_map", 1.0, "-", "calibrated t_lab / t_DEM", positive());
  s.real("host.damping", 0.7, "-", "PFC local damping", in_range(0.0, 1.0));
  s.real("host.dt_safety", 0.8, "-", "time step safety factor", in_range(1e-3, 1.0));
  s.real("host.density_scale", 1.0, "-", "mass scaling for quasi-static runs", positive());
  s.real("load.confinement", 1e5, "Pa", "lateral servo stress during loading", non_negative());
  s.real_array("load.stress", {2e6, 4e6}, "Pa", "axial servo stress of each creep stage", positive());
  s.real("load.stage_lab_h", 0.0, "h", "lab duration of each stage (0: use load.stage_steps)", non_negative());
  s.integer("load.stage_steps", 20000, "-", "steps per stage when stage_lab_h = 0", positive());
  s.real("load.ramp_fraction", 0.1, "-", "share of a stage over which the stress is ramped", in_range(0.0, 1.0));
  s.integer("output.record_every", 500, "-", "history row interval [steps]", positive());
  s.integer("output.vtk_every", 0, "-", "snapshot interval [steps] (0: stage ends only)", non_negative());
  s.integer("checkpoint.every", 0, "-", "checkpoint interval [steps] (0: stage ends only)", non_negative());
  s.add_preset("quick",
               "[sample]\nwidth = 0.004\nheight = 0.008\nr_min = 1.5e-4\nr_max = 2.5e-4\n"
               "grow_steps = 2000\nsettle_max = 40000\n"
               "[lm]\nemod = 1e9\n[fj]\nemod = 1e9\nsigma_c = 1e6\nsigma_c_sd = 2e5\n"
               "coh = 3e6\ncoh_sd = 6e5\ng_install = 3e-5\n"
               "[host]\nkappa = 1e6\n[load]\nstress = [3e5, 6e5]\nstage_steps = 4000\n"
               "confinement = 1e5\n[output]\nrecord_every = 200\n");
  return s;
}

}  // namespace rptdem::engine
