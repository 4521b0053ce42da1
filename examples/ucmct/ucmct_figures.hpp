// ucmct_figures.hpp: the figures of the creep phase a reader looks at first (DIR/plots/),
// beside those of ucmct_summary.hpp:
//  * every hold overlaid on the time since its settled start (io/creep_plots.hpp): creep
//    strain in linear and log time, and the log-binned strain rate with its decay exponent
//    p, the creep-signature checker's own, from DIR/history.csv with the options of
//    scripts/verdict_args.sh;
//  * the specimen at failure, or at the end of the run (io/specimen_plot.hpp), coloured by
//    the grains' displacement since the start of the creep phase, the state of the first
//    VTK snapshot, kept as DIR/plots/specimen_creep_start_grains.csv for a restart.
#pragma once

#include "creep_state.hpp"
#include "specimen.hpp"
#include "stage_report.hpp"
#include "ucmct_config.hpp"

#include "engine/specimen_view.hpp"

#include "io/config.hpp"
#include "io/creep_plots.hpp"
#include "io/files.hpp"
#include "io/output.hpp"
#include "io/specimen_plot.hpp"

#include "creep_signature/analysis.hpp"
#include "creep_signature/history.hpp"

#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

namespace ucmct {

/// The checker's columns and options for a UCMCT history, as scripts/verdict_args.sh passes
/// them: the hold start as summary.json counts it, the quasi-static part with kappa above
/// kappa.hold_min, stresses in Pa.
inline rptdem::tools::column_names checker_columns() {
  return {.time = "t_lab_h", .strain = "axial_strain", .stage = "stage",
          .failure_flag = "failed", .cracks = "cracks_total", .stress = "axial_stress_Pa",
          .stress_target = "stress_target_Pa", .unbalanced = "unbalanced_ratio", .kappa = "kappa"};
}
inline rptdem::tools::analysis_options checker_options(const settings& k) {
  rptdem::tools::analysis_options o;
  o.hold_tolerance = k.creep.load_on_tol;
  o.static_ratio = k.creep.static_ratio;
  o.kappa_floor = k.kappa.hold_min;
  o.stress_per_mpa = 1e6;
  return o;
}

/// The figures' first title line: the specimen and its seeds.
inline std::string figure_title(const rptdem::io::config& cfg, std::size_t grains) {
  const auto mm = [&](const char* key) { return rptdem::io::format_double(cfg.get<double>(key) * 1e3); };
  const auto grain_seed = cfg.get<std::int64_t>("sample.seed");
  const auto law_seed = cfg.get<std::int64_t>("hybrid.seed");
  return "UCMCT, " + mm("sample.width") + " mm × " + mm("sample.height") + " mm, " +
         std::to_string(grains) + " grains, " +
         (grain_seed == law_seed ? "seed " + std::to_string(grain_seed)
                                 : "seeds " + std::to_string(grain_seed) + " (grains), " +
                                       std::to_string(law_seed) + " (laws)");
}

/// The creep-hold overlays. A hold's creep strain is summary.json's "creep_strain"
/// definition (stage_report.hpp, hold_of): from the settled hold start (t_lab_start_h +
/// hold_start_lab_h of stages.csv) to the stage end, or, in a hold that failed in a dynamic
/// collapse, to the collapse onset (quasi_static_lab_h after the hold start); its last point
/// is the summary's creep strain. The rates and p are the checker's on DIR/history.csv.
inline void write_hold_figures(const rptdem::io::output_layout& out, const creep_state& c,
                               const settings& k, const std::string& title) {
  namespace io = rptdem::io;
  namespace tools = rptdem::tools;
  std::vector<io::hold_curve> holds;
  for (std::size_t i = 0; i < c.stages.size(); ++i) {
    const hold_span h = hold_of(c, k.creep, i);
    io::hold_curve hc;
    hc.stage = static_cast<long>(i);
    hc.label = io::format_double(k.creep.ratios[i]) + " σ_{peak}";
    hc.failed = c.failed && i + 1 == c.stages.size();
    if (h.collapsed) hc.end_note = "collapse onset";
    std::vector<double> t, e;
    for (const auto& p : h.rows) {
      t.push_back(p.t);
      e.push_back(p.strain);
    }
    io::set_creep_curve(hc, t, e, h.t_hold, h.t_creep_end);
    holds.push_back(std::move(hc));
  }
  try {
    const auto verdict = tools::analyse(
        tools::make_history(tools::read_csv_file(out.history_csv.string()), checker_columns()),
        checker_options(k));
    for (auto& hc : holds)
      for (const auto& s : verdict.stages)
        if (s.id == hc.stage && s.analysed) io::set_rate_curve(hc, s);
  } catch (const std::exception& e) {  // a figure is no reason to fail a finished run
    std::fprintf(stderr, "rptdem: warning: no strain rates in the hold figures: %s\n", e.what());
  }
  io::write_creep_figures(holds, {.dir = out.plots_dir, .title = title});
}

/// The grains file of the creep phase's start, the reference of the specimen figure's
/// displacements.
inline std::filesystem::path creep_start_file(const rptdem::io::output_layout& out) {
  return out.plots_dir / "specimen_creep_start_grains.csv";
}

/// The creep start's grains: of s now, written to creep_start_file() (a fresh run), or read
/// back from it (a restart; empty, with a warning, when it cannot be read).
inline std::vector<rptdem::io::specimen_grain> creep_start_grains(const rptdem::io::output_layout& out,
                                                                  const sim_t& s, bool restart) {
  namespace io = rptdem::io;
  try {
    if (restart) return io::read_specimen_grains(creep_start_file(out));
    auto g = rptdem::engine::specimen_grains(s);
    io::write_specimen_grains(creep_start_file(out), g);
    return g;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rptdem: warning: no creep-start reference for the specimen figure: %s\n",
                 e.what());
    return {};
  }
}

/// DIR/plots/specimen_final.png and its two CSVs, from the state the last VTK snapshot was
/// written from (at failure, or at the end of the run); skipped without a reference.
inline void write_specimen_figure(const rptdem::io::output_layout& out, const sim_t& s,
                                  const creep_state& c,
                                  const std::vector<rptdem::io::specimen_grain>& creep_start,
                                  const std::string& title) {
  namespace io = rptdem::io;
  if (creep_start.empty()) return;
  const io::specimen_files f(out.plots_dir, "specimen_final");
  try {
    io::write_specimen_grains(f.grains, rptdem::engine::specimen_grains(s, creep_start));
    io::write_specimen_cracks(f.cracks, rptdem::engine::specimen_cracks(s));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rptdem: warning: no specimen figure: %s\n", e.what());
    return;
  }
  char when[160];
  std::snprintf(when, sizeof when, "%s, t_{lab} = %.3g h, %llu broken bonds",
                c.failed ? "at failure" : "at the end of the run", s.t_lab() / 3600.0,
                static_cast<unsigned long long>(s.broken_bonds()));
  io::plot_specimen(f, {.title = title + "\nspecimen " + when +
                                 "\ncolour: displacement since the start of creep"});
}

}  // namespace ucmct
