// preparation.hpp: the sample of a fresh run: genesis by radius expansion, the hybrid LM/FJ
// installation, and the short-term test on a copy of the installed sample (so the creep
// stages start from the same sample), or sigma_peak from creep.peak_override.
#pragma once

#include "creep_state.hpp"
#include "short_term.hpp"
#include "specimen.hpp"
#include "ucmct_config.hpp"

#include "drivers/driver_config.hpp"
#include "engine/genesis.hpp"
#include "engine/install.hpp"

#include "io/config.hpp"
#include "io/errors.hpp"
#include "io/files.hpp"
#include "io/output.hpp"
#include "io/progress.hpp"

#include <string>

namespace ucmct {

/// Genesis and installation into s; the results into c. The clocks start at 0 afterwards
/// and kappa is the holds' upper bound (the short-term test's copy sets its own).
inline void genesis(sim_t& s, const rptdem::io::config& cfg, const kappa_settings& kappa,
                    creep_state& c, rptdem::io::progress& prog) {
  namespace engine = rptdem::engine;
  namespace io = rptdem::io;
  auto g = engine::genesis_from<Dim>(
      cfg, rptdem::vec<Dim>(cfg.get<double>("sample.width"), cfg.get<double>("sample.height")));
  // The expansion leaves tens of MPa in the box; the walls must be free to relieve it
  // before the bonds are installed (else the sample is bonded under a locked-in stress).
  g.servo_v_max = cfg.get<double>("sample.servo_v_max");
  // Genesis is preparation: its RPT clock must not depend on the creep kappa, so that runs
  // differing only in kappa.hold_max start from the same bonded sample (kappa convergence).
  s.set_kappa(kappa.genesis);
  c.genesis = engine::radius_expansion(s, g, c.box, [&prog](const std::string& phase, double f,
                                                            std::uint64_t step) {
    prog.update({.stage = phase, .fraction = f, .step = static_cast<std::int64_t>(step)});
  });
  // Bonds installed into a sample that is not at rest lock in its unbalanced stress.
  if (!c.genesis.static_reached)
    throw io::config_error(
        "sample.settle_max", "config",
        "genesis did not come to rest within sample.settle_max = " +
            std::to_string(g.settle_max) + " steps per equilibration (worst face " +
            io::format_double(100.0 * c.genesis.stress_error) + " % off sigma0, tolerance " +
            io::format_double(100.0 * g.stress_tolerance) + " %; R_u " +
            io::format_double(s.unbalanced_ratio()) + ", limit " +
            io::format_double(g.static_ratio) + "): raise it, or loosen sample.settle_tolerance");
  c.install = engine::install_hybrid<1>(s, engine::install_from(cfg));
  s.compute_forces();
  c.box.size0 = c.box.size(s);  // strains of the tests are measured from the installed sample
  // The clocks of the tests start here: genesis is sample preparation, not lab time.
  s.reset_times();
  s.set_kappa(kappa.hold_max);
  c.genesis_wall_s = c.wall.elapsed();
  prog.message("genesis: " + std::to_string(c.genesis.grains) + " grains, porosity " +
               io::format_double(c.genesis.porosity) + ", " +
               std::to_string(c.install.candidates) + " contacts installed (" +
               std::to_string(c.install.lm) + " LM), dt " + io::format_double(s.dt()) + " s");
}

/// sigma_peak and the peak strain: the short-term test (short.run), else the overrides.
inline void measure_peak(const sim_t& s, const rptdem::io::config& cfg, const kappa_settings& kappa,
                         creep_state& c, const rptdem::io::output_layout& out,
                         rptdem::io::progress& prog) {
  namespace io = rptdem::io;
  auto& st = c.short_term;
  if (cfg.get<bool>("short.run")) {
    st = short_term(s, c.box, c.install.bonded, kappa.short_term, cfg, out.root / "short_term", prog);
    prog.message("short-term: sigma_peak " + io::format_double(st.sigma_peak * 1e-6) + " MPa at " +
                 io::format_double(st.eps_peak * 100) + " %, E " + io::format_double(st.E * 1e-9) +
                 " GPa, nu " + io::format_double(st.nu));
    return;
  }
  st.sigma_peak = cfg.get<double>("creep.peak_override");
  st.eps_peak = cfg.get<double>("creep.peak_strain_override");
  if (!(st.sigma_peak > 0.0))
    throw io::config_error("creep.peak_override", "config",
                           "creep.peak_override must be > 0 when short.run = false");
}

}  // namespace ucmct
