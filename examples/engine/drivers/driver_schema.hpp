// drivers/driver_schema.hpp: the config keys of rptdem_engine_run (a bonded sample: genesis,
// installation, confinement, then axial creep stages) and its presets. Every key has a
// unit and a check, so a bad value is an error naming the key (io/config.hpp).
#pragma once

#include "drivers/driver_config.hpp"
#include "io/config.hpp"

namespace rptdem::engine {

inline io::schema driver_schema() {
  using namespace io::checks;
  io::schema s;
  s.integer("run.dim", 2, "-", "2 (discs of unit thickness) or 3 (spheres)", in_range(2, 3));
  s.real("sample.width", 0.01, "m", "box width (x)", positive());
  s.real("sample.height", 0.02, "m", "box height (y, the loading axis)", positive());
  s.real("sample.depth", 0.01, "m", "box depth (z, 3D only)", positive());
  declare_bound_keys(s, {});  // sample, laws, hybrid, RPT set, host (drivers/driver_config.hpp)
  // kappa is the driver's clock, not a bound key: each driver names its own (theory §1.6.8).
  s.real("host.kappa", 1.0, "-", "RPT time scale dt_RPT/dt_DEM of every stage", positive());
  s.real("load.confinement", 1e5, "Pa", "lateral servo stress during loading", non_negative());
  s.real_array("load.stress", {2e6, 4e6}, "Pa", "axial servo stress of each creep stage (at least one)", all_of({non_empty(), positive()}));
  s.real("load.stage_lab_h", 0.0, "h", "lab duration of each stage (0: use load.stage_steps)", non_negative());
  s.integer("load.stage_steps", 20000, "-", "steps per stage when stage_lab_h = 0", positive());
  s.real("load.ramp_fraction", 0.1, "-", "share of a stage over which the stress is ramped", in_range(0.0, 1.0));
  s.integer("output.record_every", 500, "-", "history row interval [steps]", positive());
  s.integer("output.vtk_every", 0, "-", "snapshot interval [steps] (0: stage ends only)", non_negative());
  s.integer("checkpoint.every", 0, "-", "checkpoint interval [steps] (0: stage ends only)", non_negative());
  s.add_preset("quick",
               "description = \"a 4 mm x 8 mm 2D sample: genesis, installation, two short creep "
               "stages (seconds)\"\n"
               "[sample]\nwidth = 0.004\nheight = 0.008\nr_min = 1.5e-4\nr_max = 2.5e-4\n"
               "grow_steps = 2000\nsettle_max = 40000\n"
               "[lm]\nemod = 1e9\n[fj]\nemod = 1e9\nsigma_c = 1e6\nsigma_c_sd = 2e5\n"
               "coh = 3e6\ncoh_sd = 6e5\ng_install = 3e-5\n"
               "[host]\nkappa = 1e6\n[load]\nstress = [3e5, 6e5]\nstage_steps = 4000\n"
               "confinement = 1e5\n[output]\nrecord_every = 200\n");
  return s;
}

}  // namespace rptdem::engine
