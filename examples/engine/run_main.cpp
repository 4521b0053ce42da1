// rptdem_engine_run: runs a configured bonded sample on the example engine: genesis by
// radius expansion, hybrid LM + FJ installation, then axial creep stages under a lateral
// servo (theory §5.6), with the output contract of docs/engine.md (history.csv,
// summary.json, config.toml, vtk/, plots/), a progress line, and checkpoint/restart.
//   rptdem_engine_run --preset quick --out out/run --set load.stress=[3e5,5e5]
#include "drivers/driver_config.hpp"
#include "drivers/driver_schema.hpp"
#include "engine/box.hpp"
#include "engine/checkpoint.hpp"
#include "engine/genesis.hpp"
#include "engine/install.hpp"
#include "engine/output.hpp"
#include "engine/protocol.hpp"

#include "io/checkpoint.hpp"
#include "io/cli.hpp"
#include "io/files.hpp"
#include "io/progress.hpp"
#include "io/run_folder.hpp"

#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/contact/linear.hpp"
#include "rptdem/kinetics/presets.hpp"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

using namespace rptdem;

namespace {

template <int Dim>
using fj_of = std::conditional_t<Dim == 2, flat_joint_model<2, 2>, flat_joint_model<3, 1, 3>>;
template <int Dim>
using sim_of = engine::simulation<Dim, linear_model<Dim>, fj_of<Dim>>;

template <int Dim>
int run(const io::config& cfg, const io::cli_options& opt) {
  using Sim = sim_of<Dim>;
  Sim s;
  engine::configure_from(s, cfg);
  s.set_kappa(cfg.get<double>("host.kappa"));
  vec<Dim> size;
  size[0] = cfg.get<double>("sample.width");
  size[1] = cfg.get<double>("sample.height");
  if constexpr (Dim == 3) size[2] = cfg.get<double>("sample.depth");
  engine::validate_bound(s, cfg, size);
  // A restart's checkpoint is opened and its configuration compared (by value) before the
  // output folder is claimed; nothing is written before the input is checked.
  const std::string kind = engine::checkpoint_kind<Sim>();
  std::optional<io::checkpoint_reader> ck;
  if (!opt.restart.empty()) {
    ck.emplace(opt.restart, kind, engine::checkpoint_version);
    io::check_checkpoint_config(opt.restart, ck->get_string(), cfg);
  }
  io::run_folder folder(opt.out_dir, cfg, "rptdem_engine_run", ck.has_value(), opt.force);
  io::output_layout out(opt.out_dir);
  io::write_text_file(out.config_toml, cfg.to_toml());
  io::progress prog(opt.progress_options());
  const auto wall0 = std::chrono::steady_clock::now();
  engine::box<Dim> b;
  engine::install_report ir;
  engine::genesis_report gr;

  // The loading protocol (rebuilt identically on restart; the checkpoint holds its position).
  const auto stresses = cfg.get<std::vector<double>>("load.stress");
  const double conf = cfg.get<double>("load.confinement");
  auto make_protocol = [&]() {
    engine::protocol<Sim> pr;
    for (std::size_t k = 0; k < stresses.size(); ++k) {
      engine::stage<Sim> st;
      st.name = "creep " + std::to_string(k + 1) + "/" + std::to_string(stresses.size());
      const double lab_h = cfg.get<double>("load.stage_lab_h");
      if (lab_h > 0.0) st.duration_lab = lab_h * 3600.0;
      else st.steps = static_cast<std::uint64_t>(cfg.get<std::int64_t>("load.stage_steps"));
      engine::axis_setting top;
      top.group = b.group[3];
      top.axis = 1;
      top.target = stresses[k];
      top.ramp_fraction = cfg.get<double>("load.ramp_fraction");
      st.axes.push_back(top);
      st.axes.push_back({b.group[2], 1, engine::drive::fixed});
      // The lateral faces under the confinement servo: x-, x+ (and z-, z+ in 3D).
      for (int f = 0; f < 2 * Dim - 2; ++f) {
        engine::axis_setting a;
        a.group = b.group[f < 2 ? f : f + 2];
        a.axis = f < 2 ? 0 : 2;
        a.target = conf;
        st.axes.push_back(a);
      }
      st.on_step = [&b](Sim& sim, double) { b.update_areas(sim); };
      pr.stages.push_back(st);
    }
    return pr;
  };

  engine::recorder<Sim> rec;
  engine::protocol<Sim> pr;
  std::size_t rows_at_checkpoint = 0;
  if (ck) {
    // Same configuration (compared above), geometry without grains, then the state.
    io::checkpoint_reader& r = *ck;
    b = engine::make_box(s, vec<Dim>::Zero(), size);
    s.prepare();
    pr = make_protocol();
    rows_at_checkpoint = r.get<std::uint64_t>();
    for (int a = 0; a < Dim; ++a) b.size0[a] = r.get<double>();
    engine::load(s, r);
    engine::load(pr, r);
    r.expect_end();
    prog.message("restarted from " + opt.restart.string() + " at step " + std::to_string(s.step_count()));
  } else {
    auto g = engine::genesis_from<Dim>(cfg, size);
    gr = engine::radius_expansion(s, g, b, [&prog](const std::string& phase, double f,
                                                   std::uint64_t step) {
      prog.update({.stage = phase, .fraction = f, .step = static_cast<std::int64_t>(step)});
    });
    const auto in = engine::install_from(cfg);
    ir = engine::install_hybrid<1>(s, in);
    s.compute_forces();
    b.size0 = b.size(s);  // strains of the loading stages are measured from here
    pr = make_protocol();
    if (!gr.static_reached)
      prog.message("warning: genesis did not reach a static state at sigma0 (worst face error " +
                   io::format_double(gr.stress_error) +
                   "); raise sample.settle_max, or the porosity target is too dense (3D "
                   "spheres: >= 0.36)");
    prog.message("genesis: " + std::to_string(gr.grains) + " grains, porosity " +
                 io::format_double(gr.porosity) + ", installed " + std::to_string(ir.candidates) +
                 " contacts (" + std::to_string(ir.lm) + " LM)");
  }
  rec.add("stage", [&pr](const Sim&) { return static_cast<double>(pr.index); });
  rec.add("axial_strain", [&b](const Sim& x) { return b.strain(x, 1); });
  rec.add("axial_stress_Pa", [&b](const Sim& x) { return b.stress(x, 3); });
  rec.add("lateral_strain", [&b](const Sim& x) { return b.strain(x, 0); });
  rec.add("lateral_stress_Pa", [&b](const Sim& x) { return b.axis_stress(x, 0); });
  if (opt.restart.empty()) rec.open(out);
  else rec.open(out, rows_at_checkpoint, s.t_rpt());
  if (opt.restart.empty()) {
    rec.row(s);
    rec.snapshot(s);
  }

  const auto rec_every = static_cast<std::uint64_t>(cfg.get<std::int64_t>("output.record_every"));
  const auto vtk_every = static_cast<std::uint64_t>(cfg.get<std::int64_t>("output.vtk_every"));
  const auto ck_every = static_cast<std::uint64_t>(cfg.get<std::int64_t>("checkpoint.every"));
  auto checkpoint = [&]() {
    io::checkpoint_writer w(kind, engine::checkpoint_version);
    w.put(cfg.to_toml());
    w.put(static_cast<std::uint64_t>(rec.rows()));
    for (int a = 0; a < Dim; ++a) w.put(b.size0[a]);
    engine::save(s, w);
    engine::save(pr, w);
    w.commit(out.checkpoint);
  };
  std::vector<double> marks;
  while (!pr.done()) {
    const bool ended = pr.advance(s);
    const std::uint64_t n = s.step_count();
    if (ended || n % rec_every == 0) rec.row(s);
    if (ended || (vtk_every && n % vtk_every == 0)) rec.snapshot(s);
    if (ended) marks.push_back(s.t_rpt());
    if (ended || (ck_every && n % ck_every == 0)) checkpoint();
    if (!pr.done())
      // A stage that has not begun has done nothing (its step count is the last stage's).
      prog.update({.stage = pr.stages[pr.index].name,
                   .fraction = pr.started ? pr.fraction(s) : 0.0,
                   .strain = b.strain(s, 1),
                   .broken_bonds = static_cast<std::int64_t>(s.broken_bonds()),
                   .step = static_cast<std::int64_t>(n)});
  }
  prog.finish({.stage = "done", .fraction = 1.0, .strain = b.strain(s, 1),
               .broken_bonds = static_cast<std::int64_t>(s.broken_bonds()),
               .step = static_cast<std::int64_t>(s.step_count())});
  rec.plot("axial_strain_vs_time.png", "t_dem_s", "t_DEM [s]", {{"axial_strain", "axial strain"}},
           "strain [%]", marks, 100.0);
  rec.plot("axial_stress_vs_time.png", "t_dem_s", "t_DEM [s]",
           {{"axial_stress_Pa", "axial"}, {"lateral_stress_Pa", "lateral"}}, "stress [MPa]", marks, 1e-6);
  rec.plot("cracks_vs_time.png", "t_dem_s", "t_DEM [s]",
           {{"cracks_tension", "tension"}, {"cracks_shear", "shear"}}, "cracks [-]", marks);
  rec.plot("unbalanced_ratio.png", "step", "step", {{"unbalanced_ratio", "R_u"}}, "R_u [-]", {}, 1.0, true);

  nlohmann::json j;
  j["dim"] = Dim;
  j["grains"] = s.P.size();
  j["steps"] = s.step_count();
  j["t_mech_s"] = s.t_mech();
  j["t_dem_s"] = s.t_rpt();
  j["t_lab_h"] = s.t_lab() / 3600.0;
  j["axial_strain"] = b.strain(s, 1);
  j["axial_stress_Pa"] = b.stress(s, 3);
  j["cracks_tension"] = s.cracks_tension();
  j["cracks_shear"] = s.cracks_shear();
  j["contacts_per_law"] = s.contacts_per_law();
  if (opt.restart.empty()) {
    j["genesis"] = {{"porosity", gr.porosity}, {"steps", gr.steps}, {"static", gr.static_reached}};
    j["installation"] = {{"candidates", ir.candidates}, {"lm", ir.lm}, {"bonded", ir.bonded},
                         {"slit", ir.slit}, {"gapped", ir.gapped}};
  }
  io::write_run_summary(out.summary_json, j,
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(),
                        omp_get_max_threads(), cfg);
  folder.mark(io::run_state::finished);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const auto schema = engine::driver_schema();
  return io::run_cli(argc, argv,
                     {.program = "rptdem_engine_run",
                      .description = "Bonded sample on the rptdem example engine: "
                                     "genesis, hybrid installation, creep stages.",
                      .default_out = "out/engine_run",
                      .keys = &schema},
                     [](const io::config& cfg, const io::cli_options& opt) {
                       return cfg.get<int>("run.dim") == 2 ? run<2>(cfg, opt) : run<3>(cfg, opt);
                     });
}
