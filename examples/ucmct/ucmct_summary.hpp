// ucmct_summary.hpp: the creep phase's plots (DIR/plots/*.png) and DIR/summary.json.
#pragma once

#include "creep_state.hpp"
#include "specimen.hpp"
#include "ucmct_config.hpp"

#include "engine/output.hpp"

#include "io/config.hpp"
#include "io/output.hpp"
#include "io/plots.hpp"
#include "io/summary.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace ucmct {

inline void write_creep_plots(rptdem::engine::recorder<sim_t>& rec,
                              const rptdem::io::output_layout& out, const std::vector<double>& marks) {
  rec.plot("axial_strain_vs_lab_time.png", "t_lab_h", "t_lab [h]", {{"axial_strain", "axial"},
           {"lateral_strain", "lateral"}}, "strain [%]", marks, 100.0);
  rec.plot("cracks_vs_lab_time.png", "t_lab_h", "t_lab [h]",
           {{"cracks_tension", "tension"}, {"cracks_shear", "shear"}, {"cracks_total", "total"}},
           "cracks [-]", marks);
  rec.plot("axial_stress_vs_lab_time.png", "t_lab_h", "t_lab [h]",
           {{"axial_stress_Pa", "axial"}, {"stress_target_Pa", "target"}}, "stress [MPa]", marks, 1e-6);
  rec.plot("unbalanced_ratio.png", "t_lab_h", "t_lab [h]", {{"unbalanced_ratio", "R_u"}}, "R_u [-]",
           marks, 1.0, true);
  rptdem::io::plot_spec f;
  f.csv = out.root / "creep_rate.csv";
  f.png = out.plots_dir / "strain_rate_vs_lab_time.png";
  f.x_column = "t_lab_h";
  f.x_label = "t_lab [h]";
  f.y.push_back({"strain_rate_per_h", "smoothed axial strain rate"});
  f.y_label = "axial strain rate [1/h]";
  f.log_y = true;
  f.vlines = marks;
  rptdem::io::plot_png(f);
}

/// summary.json: the preparation, the short-term test, the time map, the stages (already
/// computed, write_stage_tables) and the failure; `threads` the OpenMP thread count.
inline void write_ucmct_summary(const rptdem::io::output_layout& out, const rptdem::io::config& cfg,
                                const settings& k, const creep_state& c, const sim_t& s,
                                nlohmann::json stages, int threads) {
  const auto& gr = c.genesis;
  const auto& ir = c.install;
  const auto& st = c.short_term;
  nlohmann::json j;
  j["case"] = "ucmct";
  j["dim"] = Dim;
  j["grains"] = s.P.size();
  j["genesis"] = {{"porosity", gr.porosity}, {"steps", gr.steps}, {"static", gr.static_reached},
                  {"stress_error", gr.stress_error},
                  {"wall_time_s", c.genesis_wall_s}};
  j["installation"] = {{"candidates", ir.candidates}, {"lm", ir.lm}, {"bonded", ir.bonded},
                       {"slit", ir.slit}, {"gapped", ir.gapped}};
  j["short_term"] = {{"ran", st.ran},
                     {"sigma_peak_Pa", st.sigma_peak},
                     {"strain_at_peak", st.eps_peak},
                     {"young_modulus_Pa", st.E},
                     {"poisson_ratio", st.nu},
                     {"poisson_ratio_walls", st.nu_walls},
                     {"unbalanced_ratio_at_peak", st.ru_at_peak},
                     {"platen_velocity_at_peak_m_s", st.v_at_peak},
                     {"platen_velocity_of_modulus_fit_m_s", st.v_fit},
                     {"lab_duration_s", st.t_lab_s},
                     {"steps", st.steps},
                     {"wall_time_s", st.wall_s}};
  j["time_map"] = {{"kappa", k.kappa.hold_max},
                   {"kappa_ramp", k.kappa.ramp},
                   {"kappa_short_term", k.kappa.short_term},
                   {"lab_map_t_lab_over_t_rpt", s.settings.lab_map},
                   {"t_rpt_per_stage_s", k.creep.stage_s / s.settings.lab_map},
                   {"dt_s", s.dt()}};
  j["stages"] = std::move(stages);
  j["failed"] = c.failed;
  j["failure_reason"] = c.fail_reason;
  j["failure_t_lab_h"] = c.failed ? nlohmann::json(c.fail_t_lab_h) : nlohmann::json(nullptr);
  j["failure_stage"] = c.failed ? nlohmann::json(c.stages.size() - 1) : nlohmann::json(nullptr);
  j["steps"] = s.step_count();
  j["cracks_tension"] = s.cracks_tension();
  j["cracks_shear"] = s.cracks_shear();
  j["creep_wall_time_s"] = c.creep_wall.elapsed();
  // After a restart: the wall time up to the checkpoint plus this run's.
  rptdem::io::write_run_summary(out.summary_json, j, c.wall.elapsed(), threads, cfg);
}

}  // namespace ucmct
