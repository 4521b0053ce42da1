// stage_report.hpp: the per-stage numbers of the creep phase (stage_stats.hpp) from the
// recorded rows, as the "stages" of summary.json and as DIR/stages.csv, and the smoothed
// strain rate of every hold as DIR/creep_rate.csv. A hold that fails in a dynamic collapse
// has its creep (up to the collapse onset) and its collapse strain apart.
#pragma once

#include "creep_state.hpp"
#include "stage_stats.hpp"
#include "ucmct_config.hpp"

#include "io/history.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace ucmct {

/// Where stage i's creep runs, in lab hours: its rows, when its load is on, when its hold
/// starts and when its creep ends.
struct hold_span {
  std::vector<sample_row> rows;  ///< the stage's rows, t in [t0, t_end]
  double stress = 0.0;           ///< the stage stress [Pa]
  double t_load = 0.0;           ///< the load is on [h]
  double t_hold = 0.0;           ///< the hold starts: creep strain from here [h]
  bool settled = false;          ///< t_hold is the settled time, not t_load
  bool collapsed = false;        ///< the hold failed in a dynamic collapse
  double t_creep_end = 0.0;      ///< creep strain up to here: the collapse onset, or t_end [h]
};

inline hold_span hold_of(const creep_state& c, const creep_settings& k, std::size_t i) {
  const auto& r = c.stages[i];
  hold_span h;
  for (const auto& p : c.rows)
    if (p.t >= r.t0 - 1e-12 && p.t <= r.t_end + 1e-12) h.rows.push_back(p);
  h.stress = k.ratios[i] * c.short_term.sigma_peak;
  // The load is on once the platen stress is within creep.load_on_tol of the stage stress;
  // the hold starts once the specimen has settled under it (R_u <= creep.static_ratio):
  // instantaneous strain before, creep strain after.
  h.t_load = load_reached(h.rows, r.t0, r.t_ramp, h.stress, k.load_on_tol);
  const double t_settled = settled(h.rows, h.t_load, r.t_end, k.static_ratio);
  h.settled = !std::isnan(t_settled);
  h.t_hold = h.settled ? t_settled : h.t_load;
  // A hold that fails in a dynamic collapse creeps until its onset; the strain after it is
  // the failure event's (engine/kappa_adapt.hpp), reported apart.
  h.collapsed = !std::isnan(r.t_collapse);
  h.t_creep_end = h.collapsed ? std::max(h.t_hold, r.t_collapse) : r.t_end;
  return h;
}

/// The numbers of stage k of c (its rows, its hold start), as a summary.json object;
/// appends the hold's smoothed rate rows (stage, t_lab_h, rate) to rate_rows.
inline nlohmann::json stage_numbers_json(const creep_state& c, const creep_settings& k,
                                         std::size_t i, std::uint64_t steps_now,
                                         std::uint64_t cracks_now,
                                         std::vector<std::vector<double>>& rate_rows) {
  const auto& r = c.stages[i];
  const hold_span h = hold_of(c, k, i);
  const auto& mine = h.rows;
  const auto n = stage_summary(mine, r.t0, h.t_hold, h.t_creep_end);
  const double collapse_strain =
      h.collapsed ? interpolate(mine, r.t_end) - interpolate(mine, h.t_creep_end) : 0.0;
  for (const auto& p :
       smoothed_rate(mine, h.t_hold, h.t_creep_end, 0.05 * (h.t_creep_end - h.t_hold)))
    rate_rows.push_back({static_cast<double>(i), p.t, p.strain});
  const bool last = i + 1 == c.stages.size();
  const std::uint64_t cracks_end = last ? cracks_now : c.stages[i + 1].cracks0;
  return {{"stage", i},
          {"stress_ratio", k.ratios[i]},
          {"stress_Pa", h.stress},
          {"t_lab_start_h", r.t0},
          {"duration_lab_h", r.t_end - r.t0},
          {"load_step_lab_h", r.t_ramp - r.t0},
          {"load_reached_lab_h", h.t_load - r.t0},
          {"hold_start_lab_h", h.t_hold - r.t0},
          {"hold_settled", h.settled},
          {"settling_strain", interpolate(mine, h.t_hold) - interpolate(mine, h.t_load)},
          {"instantaneous_strain", n.instantaneous_strain},
          {"creep_strain", n.creep_strain},
          {"collapsed", h.collapsed},
          {"quasi_static_lab_h", h.t_creep_end - h.t_hold},
          {"collapse_strain", collapse_strain},
          {"min_strain_rate_per_h", n.min_rate_per_h},
          {"t_min_rate_h", n.t_min_rate_h},
          {"cracks", cracks_end - r.cracks0},
          {"steps", (last ? steps_now : c.stages[i + 1].steps0) - r.steps0},
          {"failed", last && c.failed}};
}

/// Every stage's numbers (summary.json "stages"); writes DIR/stages.csv (the same numbers
/// as a table, for scripts/*.sh) and DIR/creep_rate.csv.
inline nlohmann::json write_stage_tables(const std::filesystem::path& dir, const creep_state& c,
                                         const creep_settings& k, std::uint64_t steps_now,
                                         std::uint64_t cracks_now) {
  nlohmann::json stages = nlohmann::json::array();
  std::vector<std::vector<double>> rate_rows;
  for (std::size_t i = 0; i < c.stages.size(); ++i)
    stages.push_back(stage_numbers_json(c, k, i, steps_now, cracks_now, rate_rows));
  rptdem::io::history_writer sw(dir / "stages.csv",
                                {"stage", "stress_ratio", "stress_Pa", "duration_lab_h",
                                 "instantaneous_strain", "creep_strain", "min_strain_rate_per_h",
                                 "cracks", "failed", "collapse_strain", "t_lab_start_h",
                                 "hold_start_lab_h", "quasi_static_lab_h"});
  for (const auto& x : stages)
    sw.row({x["stage"].get<double>(), x["stress_ratio"].get<double>(), x["stress_Pa"].get<double>(),
            x["duration_lab_h"].get<double>(), x["instantaneous_strain"].get<double>(),
            x["creep_strain"].get<double>(), x["min_strain_rate_per_h"].get<double>(),
            x["cracks"].get<double>(), x["failed"].get<bool>() ? 1.0 : 0.0,
            x["collapse_strain"].get<double>(), x["t_lab_start_h"].get<double>(),
            x["hold_start_lab_h"].get<double>(), x["quasi_static_lab_h"].get<double>()});
  rptdem::io::history_writer rw(dir / "creep_rate.csv", {"stage", "t_lab_h", "strain_rate_per_h"});
  for (const auto& v : rate_rows) rw.row(v);
  return stages;
}

}  // namespace ucmct
