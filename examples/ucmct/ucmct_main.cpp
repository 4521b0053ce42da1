// rptdem_ucmct: the paper's first case, the uniaxial compression multistage creep test on
// slate (theory §6(a); protocol 5.6; clocks 1.6.5 / 1.6.8; acceptance 7.2), on the
// example engine. One genesis + hybrid LM/FJ installation; a copy of the installed sample
// runs the short-term test (platen fast while elastic, slow near the peak) that measures
// sigma_peak, E and nu; the original then runs the creep stages at fractions of that
// measured sigma_peak, each a ramp plus a hold of creep.stage_lab_h of lab time, stopping at
// creep failure.
//   rptdem_ucmct --preset quick --out out/ucmct_quick
// The program is built with ucmct.toml (io/case_config.hpp): --config FILE replaces it.
// A killed run resumes from its last creep checkpoint (DIR/restart.ckpt) with the same options
// plus --restart out/ucmct_quick/restart.ckpt. A folder that holds a run is not overwritten
// unless --force is given (io/run_folder.hpp); DIR/run_state records how the run ended.
// Outputs (docs/engine.md contract): DIR/history.csv (creep), DIR/short_term/history.csv,
// DIR/summary.json, DIR/config.toml, DIR/creep_rate.csv, DIR/stages.csv, DIR/vtk/,
// DIR/plots/*.png with the figures' data (ucmct_figures.hpp).
#include "creep_protocol.hpp"
#include "creep_state.hpp"
#include "preparation.hpp"
#include "specimen.hpp"
#include "stage_report.hpp"
#include "ucmct_config.hpp"
#include "ucmct_figures.hpp"
#include "ucmct_schema.hpp"
#include "ucmct_summary.hpp"

#include "drivers/driver_config.hpp"
#include "engine/output.hpp"
#include "engine/protocol.hpp"

#include "io/case_config.hpp"
#include "io/cli.hpp"
#include "io/files.hpp"
#include "io/output.hpp"
#include "io/progress.hpp"
#include "io/run_folder.hpp"

#include <omp.h>

#include <string>

namespace {

using namespace ucmct;
namespace engine = rptdem::engine;
namespace io = rptdem::io;

constexpr int exit_stopped = 3;  ///< checkpoint.stop_after reached (a testing aid)

/// The creep loop: rows, stage records, snapshots and checkpoints (at every stage end, load
/// step and hold, and every checkpoint.every steps) until the protocol ends or the sample
/// fails. exit_stopped after checkpoint.stop_after checkpoints, else 0.
int creep(sim_t& s, engine::protocol<sim_t>& pr, engine::recorder<sim_t>& rec, creep_state& c,
          const io::config& cfg, const creep_settings& k, const io::output_layout& out,
          io::progress& prog) {
  std::uint64_t written = 0;
  while (!pr.done() && !c.failed) {
    const bool loading = pr.index % 2 == 0;
    if (!pr.started && loading) {
      const double t0 = s.t_lab() / 3600.0;
      c.stages.push_back({t0, t0, 0.0, s.step_count(), s.broken_bonds()});
      c.marks.push_back(t0);
    }
    const bool ended = pr.advance(s);
    if (ended && loading) c.stages.back().t_ramp = s.t_lab() / 3600.0;
    note_collapse(c, pr, s);
    if (ended || s.step_count() % k.record_every == 0) {
      rec.row(s);
      c.rows.push_back({s.t_lab() / 3600.0, c.box.strain(s, 1), c.box.stress(s, face_top),
                        s.unbalanced_ratio()});
      prog.update(progress_of(s, c.box,
                              pr.done() ? "done" : pr.stages[ended ? pr.index - 1 : pr.index].name,
                              ended ? 1.0 : pr.fraction(s)));
    }
    if (ended && !loading) {
      c.stages.back().t_end = s.t_lab() / 3600.0;
      rec.snapshot(s);  // stage end (or failure)
    }
    if (ended || (k.checkpoint_every && s.step_count() % k.checkpoint_every == 0)) {
      save_checkpoint(out.checkpoint, cfg, rec.rows(), c, s, pr);
      if (k.checkpoint_stop_after && ++written == k.checkpoint_stop_after) {
        prog.message("stopped after checkpoint " + std::to_string(written) + " at step " +
                     std::to_string(s.step_count()) + " (checkpoint.stop_after)");
        return exit_stopped;
      }
    }
  }
  prog.finish(progress_of(s, c.box, "done", 1.0));
  return 0;
}

int run(const io::config& cfg, const io::cli_options& opt) {
  const settings k = read_settings(cfg);
  sim_t s;
  engine::configure_from(s, cfg);
  engine::validate_bound(
      s, cfg, rptdem::vec<Dim>(cfg.get<double>("sample.width"), cfg.get<double>("sample.height")));
  io::progress prog(opt.progress_options());
  creep_state c;
  engine::protocol<sim_t> pr;  // its stages are built below, the same on both paths
  std::uint64_t rows_at_checkpoint = 0;
  const bool restart = !opt.restart.empty();
  // Genesis and the short-term test are not re-run: their results are in the checkpoint,
  // which is read (and its configuration compared) before the output folder is touched.
  if (restart) rows_at_checkpoint = load_checkpoint(opt.restart, cfg, c, s, pr);
  io::run_folder folder(opt.out_dir, cfg, "rptdem_ucmct", restart, opt.force);
  io::output_layout out(opt.out_dir);
  io::write_text_file(out.config_toml, cfg.to_toml());
  if (restart) {
    prog.message("restarted from " + opt.restart.string() + " at step " +
                 std::to_string(s.step_count()) + ", t_lab " +
                 io::format_double(s.t_lab() / 3600.0) + " h");
  } else {
    genesis(s, cfg, k.kappa, c, prog);
    measure_peak(s, cfg, k.kappa, c, out, prog);
  }

  engine::recorder<sim_t> rec;
  add_creep_columns(rec, c);
  if (opt.restart.empty()) {
    rec.open(out);
    rec.row(s);
    rec.snapshot(s);
  } else {
    rec.open(out, rows_at_checkpoint, s.t_rpt());  // drops the rows written after the checkpoint
  }
  const auto creep_start = creep_start_grains(out, s, restart);
  add_creep_stages(pr, k, c);
  c.creep_wall.start();
  if (const int rc = creep(s, pr, rec, c, cfg, k.creep, out, prog); rc != 0) {
    folder.mark(io::run_state::stopped);
    return rc;
  }

  auto stages = write_stage_tables(out.root, c, k.creep, s.step_count(), s.broken_bonds());
  write_creep_plots(rec, out, c.marks);
  const std::string title = figure_title(cfg, s.P.size());
  write_hold_figures(out, c, k, title);
  write_specimen_figure(out, s, c, creep_start, title);
  write_ucmct_summary(out, cfg, k, c, s, std::move(stages), omp_get_max_threads());
  folder.mark(io::run_state::finished);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const auto schema = make_schema();
  return io::run_cli(argc, argv,
                     {.program = "rptdem_ucmct",
                      .description = "UCMCT on slate (theory §6(a)): genesis, "
                                     "short-term test, multistage creep to failure.",
                      .default_out = "out/ucmct",
                      .keys = &schema,
                      .builtin = io::case_config,
                      .threads_key = "output.threads_hint"},
                     run);
}
