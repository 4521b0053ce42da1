// creep_signature/report.cpp: see report.hpp.
#include "creep_signature/report.hpp"

#include <cmath>

namespace rptdem::tools {
namespace {

using nlohmann::json;

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json opt_name(const std::string& s) { return s.empty() ? json(nullptr) : json(s); }

}  // namespace

json to_json(const primary_result& p) {
  return {{"pass", p.pass},
          {"evaluated", p.evaluated},
          {"rate_early", num(p.rate_early)},
          {"rate_mid", num(p.rate_mid)},
          {"ratio", num(p.ratio)},
          {"ratio_infinite", p.ratio_infinite},
          {"monotone", p.monotone}};
}

json to_json(const log_primary_result& p) {
  return {{"pass", p.pass},
          {"evaluated", p.evaluated},
          {"bins", p.bins},
          {"rate_early", num(p.rate_early)},
          {"rate_mid", num(p.rate_mid)},
          {"ratio", num(p.ratio)},
          {"ratio_infinite", p.ratio_infinite},
          {"rank_correlation", num(p.rank_correlation)},
          {"exponent", num(p.exponent)},
          {"exponent_r2", num(p.exponent_r2)}};
}

json to_json(const secondary_result& s) {
  return {{"pass", s.pass},
          {"evaluated", s.evaluated},
          {"t_begin", num(s.t_begin)},
          {"t_end", num(s.t_end)},
          {"length_fraction", num(s.length_fraction)},
          {"mean_rate", num(s.mean_rate)}};
}

json to_json(const tertiary_result& t) {
  return {{"pass", t.pass},
          {"evaluated", t.evaluated},
          {"rate_end", num(t.rate_end)},
          {"rise_ratio", num(t.rise_ratio)},
          {"accelerating", t.accelerating}};
}

json to_json(const quasi_static_result& q) {
  const auto& c = q.collapse;
  return {{"evaluated", q.evaluated},
          {"t_end", num(q.t_end)},
          {"time", num(q.time)},
          {"rows", q.rows},
          {"other_rows", q.other_rows},
          {"other_time_fraction", num(q.other_time_fraction)},
          {"other_strain", num(q.other_strain)},
          {"tail_rows", q.tail_rows},
          {"collapse", {{"present", c.present},
                        {"dynamic", c.dynamic},
                        {"rows", c.rows},
                        {"duration", num(c.duration)},
                        {"strain", num(c.strain)},
                        {"floor_duration", num(c.floor_duration)},
                        {"floor_strain", num(c.floor_strain)}}}};
}

json to_json(const log_bins& b) {
  auto nums = [](const std::vector<double>& v) {
    json a = json::array();
    for (double x : v) a.push_back(num(x));
    return a;
  };
  return {{"t", nums(b.t)}, {"rate", nums(b.rate)}, {"crack_rate", nums(b.crack_rate)},
          {"merged", b.merged}};
}

json to_json(const stage_result& s) {
  json j;
  j["stage"] = s.id;
  j["rows"] = s.rows;
  j["analysed"] = s.analysed;
  j["t_begin"] = num(s.t_begin);
  j["t_end"] = num(s.t_end);
  j["duration"] = num(s.duration);
  j["window"] = num(s.window);
  j["t_load"] = num(s.t_load);
  j["hold_from_stress"] = s.hold_from_stress;
  j["t_hold"] = num(s.t_hold);
  j["hold_settled"] = s.hold_settled;
  j["creep_strain"] = num(s.creep_strain);
  j["stress"] = num(s.stress);
  j["load_step"] = num(s.load_step);
  j["quasi_static"] = to_json(s.quasi_static);
  j["rate_min"] = num(s.binned_rate_min);
  j["t_rate_min"] = num(s.t_binned_rate_min);
  j["log_creep_coefficient"] = num(s.log_creep_coefficient);
  j["bins"] = to_json(s.bins);
  j["primary"] = to_json(s.primary);
  j["secondary"] = to_json(s.secondary);
  j["tertiary"] = to_json(s.tertiary);
  j["coupling"] = {{"evaluated", s.coupling.evaluated},
                   {"bins", s.coupling.bins},
                   {"rank_correlation", num(s.coupling.rank_correlation)},
                   {"correlated", s.coupling.correlated},
                   {"hold_coupled", s.coupling.hold_coupled}};
  j["failure"] = {{"pass", s.failure.failed},
                  {"cause", s.failure.failed ? json(to_string(s.failure.cause)) : json(nullptr)},
                  {"time", num(s.failure.time)},
                  {"time_to_failure", num(s.failure.time_to_failure)}};
  if (s.cracks.evaluated)
    j["cracks"] = {{"rank_correlation", num(s.cracks.rank_correlation)},
                   {"correlated", s.cracks.correlated},
                   {"secondary_rate", num(s.cracks.secondary_rate)},
                   {"peak_rate", num(s.cracks.peak_rate)},
                   {"burst_ratio", num(s.cracks.burst_ratio)},
                   {"burst", s.cracks.burst}};
  else
    j["cracks"] = nullptr;
  j["linear_view"] = {{"rate_min", num(s.rate_min)},
                      {"t_rate_min", num(s.t_rate_min)},
                      {"primary", to_json(s.linear.primary)},
                      {"secondary", to_json(s.linear.secondary)},
                      {"tertiary", to_json(s.linear.tertiary)}};
  j["notes"] = s.notes;
  return j;
}

json to_json(const stress_trend_result& t) {
  if (!t.evaluated) return nullptr;
  auto nums = [](const std::vector<double>& v) {
    json a = json::array();
    for (double x : v) a.push_back(num(x));
    return a;
  };
  return {{"stage_ids", t.stage_ids},
          {"reference_step_MPa", num(t.reference_step)},
          {"stress_MPa", nums(t.stress)},
          {"creep_per_step_per_MPa", nums(t.creep_per_step)},
          {"log_coefficient_per_step_per_MPa", nums(t.log_coefficient_per_step)},
          {"creep_ratio", num(t.creep_ratio)},
          {"creep_increasing", t.creep_increasing},
          {"creep_pass", t.creep_pass},
          {"exponent", num(t.exponent)},
          {"intercept", num(t.intercept)},
          {"r2", num(t.r2)},
          {"exponent_pass", t.exponent_pass},
          {"notes", t.notes}};
}

json to_json(const stress_dependence_result& s) {
  if (!s.evaluated) return nullptr;
  return {{"pass", s.pass},
          {"stages_used", s.stages_used},
          {"stage_ids", s.stage_ids},
          {"slope", num(s.slope)},
          {"intercept", num(s.intercept)},
          {"r2", num(s.r2)},
          {"creep_strain_increasing", s.creep_strain_increasing},
          {"notes", s.notes}};
}

json to_json(const requirement_result& r) {
  json j = {{"spec", r.req.spec},
            {"signature", to_string(r.req.sig)},
            {"negated", r.req.negated},
            {"met", r.met},
            {"stages", r.stages},
            {"failed_stages", r.failed_stages},
            {"missing_stages", r.missing_stages},
            {"unanalysed_stages", r.unanalysed_stages}};
  if (r.trend) j["trend"] = to_json(*r.trend);
  return j;
}

json to_json(const analysis_options& o) {
  return {{"window_fraction", o.window_fraction},
          {"primary_early", o.primary_early},
          {"primary_mid", o.primary_mid},
          {"primary_ratio_min", o.primary_ratio_min},
          {"secondary_length_min", o.secondary_length_min},
          {"secondary_band", o.secondary_band},
          {"tertiary_rise_min", o.tertiary_rise_min},
          {"tertiary_tail", o.tertiary_tail},
          {"monotone_tolerance", o.monotone_tolerance},
          {"divergence_factor", o.divergence_factor},
          {"failure_strain", num(o.failure_strain)},
          {"servo_ratio", o.servo_ratio},
          {"servo_time_fraction", o.servo_time_fraction},
          {"ramp_fraction", o.ramp_fraction},
          {"hold_tolerance", o.hold_tolerance},
          {"static_ratio", o.static_ratio},
          {"burst_factor", o.burst_factor},
          {"rank_correlation_min", o.rank_correlation_min},
          {"stress_r2_min", o.stress_r2_min},
          {"stress_stages_min", o.stress_stages_min},
          {"min_rows", o.min_rows},
          {"grid_intervals", o.grid_intervals},
          {"bins_per_decade", o.bins_per_decade},
          {"bin_start", o.bin_start},
          {"min_bin_rows", o.min_bin_rows},
          {"primary_rank_max", o.primary_rank_max},
          {"primary_exponent_min", o.primary_exponent_min},
          {"quasi_static_ratio", o.quasi_static_ratio},
          {"kappa_floor", num(o.kappa_floor)},
          {"hold_coupling_min", o.hold_coupling_min},
          {"step_tolerance", o.step_tolerance},
          {"creep_step_ratio_min", o.creep_step_ratio_min},
          {"stress_exponent_min", o.stress_exponent_min},
          {"stress_per_mpa", o.stress_per_mpa}};
}

json make_report(const report_input& in, const analysis_options& opt, const analysis_result& a,
                 const std::vector<requirement_result>& reqs) {
  json j;
  j["tool"] = "rptdem_creep_signature";
  j["format_version"] = 2;
  j["input"] = {{"file", in.file},
                {"time_column", in.columns.time},
                {"strain_column", in.columns.strain},
                {"stage_column", opt_name(in.columns.stage)},
                {"failure_column", opt_name(in.columns.failure_flag)},
                {"cracks_column", opt_name(in.columns.cracks)},
                {"stress_column", opt_name(in.columns.stress)},
                {"stress_target_column", opt_name(in.columns.stress_target)},
                {"unbalanced_column", opt_name(in.columns.unbalanced)},
                {"kappa_column", opt_name(in.columns.kappa)},
                {"rows_read", a.rows_read},
                {"rows_dropped", a.rows_dropped},
                {"malformed_rows", a.malformed_rows}};
  j["criteria"] = to_json(opt);
  j["stages"] = json::array();
  for (const auto& s : a.stages) j["stages"].push_back(to_json(s));
  j["stress_dependence"] = to_json(a.stress);
  j["stress_trends"] = to_json(a.trends);
  j["requirements"] = json::array();
  bool all = true;
  for (const auto& r : reqs) {
    j["requirements"].push_back(to_json(r));
    all = all && r.met;
  }
  j["verdict"] = all ? "pass" : "fail";
  return j;
}

}  // namespace rptdem::tools
