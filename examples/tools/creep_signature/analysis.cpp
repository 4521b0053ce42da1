// creep_signature/analysis.cpp: see analysis.hpp. Criteria: theory §7.2; failure:
// theory §5.6 item 4 and 5.4 (servo).
#include "creep_signature/analysis.hpp"

#include "creep_signature/creep_phases.hpp"
#include "creep_signature/format.hpp"

#include "creep_signature/linear_view.hpp"
#include "creep_signature/smoothing.hpp"
#include "creep_signature/stress_trends.hpp"

#include <rptdem/core/parameter_error.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>

namespace rptdem::tools {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Failure criteria that need no rate: the flag column, non-finite strain, the failure
// strain, the servo criterion (from the time the load is on, t_hold). The earliest one wins.
failure_result direct_failure(const stage_rows& s, const analysis_options& opt, double t_hold) {
  failure_result f;
  auto take = [&](double t, failure_cause c) {
    if (!f.failed || t < f.time) {
      f.failed = true;
      f.time = t;
      f.cause = c;
    }
  };
  const std::size_t n = s.time.size();
  for (std::size_t i = 0; i < s.failure_flag.size(); ++i)
    if (std::isfinite(s.failure_flag[i]) && s.failure_flag[i] != 0.0) {
      take(s.time[i], failure_cause::flag);
      break;
    }
  for (std::size_t i = 0; i < n; ++i)
    if (std::isinf(s.strain[i])) {
      take(s.time[i], failure_cause::non_finite_strain);
      break;
    }
  if (std::isfinite(opt.failure_strain))
    for (std::size_t i = 0; i < n; ++i)
      if (s.strain[i] >= opt.failure_strain) {
        take(s.time[i], failure_cause::failure_strain);
        break;
      }
  if (!s.stress.empty() && !s.stress_target.empty() && n >= 2) {
    const double span = s.time.back() - s.time.front();
    const double t_ramp = std::isnan(t_hold) ? s.time.front() + opt.ramp_fraction * span : t_hold;
    double below = 0.0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (s.time[i] < t_ramp) continue;
      const double sig = s.stress[i], target = s.stress_target[i];
      if (std::isfinite(sig) && std::isfinite(target) && sig < opt.servo_ratio * target) {
        below += s.time[i + 1] - s.time[i];
        if (below > opt.servo_time_fraction * span) {
          take(s.time[i + 1], failure_cause::servo);
          break;
        }
      }
    }
  }
  return f;
}

// What the quasi-static part leaves out, in the stage's notes.
void note_quasi_static(stage_result& r) {
  const auto& q = r.quasi_static;
  if (!q.evaluated) return;
  if (!(q.time > 0.0))
    r.notes.push_back("no quasi-static row after the hold start: the creep phases are not judged");
  if (q.tail_rows > 0 && !q.collapse.present)
    r.notes.push_back("the stage ends in " + std::to_string(q.tail_rows) +
                      " rows that are not quasi-static: its quasi-static part ends at t = " +
                      fmt(q.t_end));
  if (q.collapse.present)
    r.notes.push_back(std::string(q.collapse.dynamic ? "dynamic collapse" : "non-quasi-static end") +
                      " from t = " + fmt(q.t_end) + " to failure: " +
                      std::to_string(q.collapse.rows) + " rows, strain " + fmt(q.collapse.strain) +
                      " (the failure event, not creep)");
}

crack_result cracks(const stage_rows& rows, const rate_view& v, const secondary_result& sec,
                    const analysis_options& opt, std::vector<std::string>& notes) {
  crack_result c;
  const series s = cut(rows.time, rows.cracks, v.t1);
  if (s.t.size() < opt.min_rows || !(s.t.back() > s.t.front())) {
    notes.push_back("crack column: fewer than " + std::to_string(opt.min_rows) +
                    " finite rows in the stage; crack criteria not evaluated");
    return c;
  }
  c.evaluated = true;
  const smoothed_history n(s.t, s.y, v.h);
  std::vector<double> nr(v.grid_t.size());
  for (std::size_t g = 0; g < nr.size(); ++g) nr[g] = n.rate(v.grid_t[g]);
  c.rank_correlation = rank_correlation(v.grid_r, nr);
  c.correlated = c.rank_correlation >= opt.rank_correlation_min;
  if (sec.length_fraction > 0.0) {  // the mean crack rate over the strain's secondary interval
    c.secondary_rate = (n.value(sec.t_end) - n.value(sec.t_begin)) / (sec.t_end - sec.t_begin);
  } else {
    c.secondary_rate = n.rate(v.t_rate_min);
    notes.push_back("no secondary interval: crack burst measured against dN/dt at the "
                    "time of the minimum strain rate");
  }
  c.peak_rate = -std::numeric_limits<double>::infinity();
  for (std::size_t g = 0; g < nr.size(); ++g)
    if (v.grid_t[g] >= v.t1 - opt.tertiary_tail * v.span) c.peak_rate = std::max(c.peak_rate, nr[g]);
  if (c.secondary_rate > 0.0) {
    c.burst_ratio = c.peak_rate / c.secondary_rate;
    c.burst = c.burst_ratio >= opt.burst_factor;
  } else if (c.peak_rate > 0.0) {
    c.burst = true;
    notes.push_back("crack rate is zero in the secondary reference and positive near the "
                    "end: counted as a burst (ratio infinite)");
  }
  return c;
}

}  // namespace

const char* to_string(failure_cause c) {
  switch (c) {
    case failure_cause::none: return "none";
    case failure_cause::flag: return "flag";
    case failure_cause::servo: return "servo";
    case failure_cause::failure_strain: return "failure_strain";
    case failure_cause::non_finite_strain: return "non_finite_strain";
    case failure_cause::divergence: return "strain_divergence";
  }
  return "unknown";
}

void analysis_options::validate() const {
  using namespace rptdem::check;
  in_range("window_fraction", window_fraction, "-", 1e-6, 0.5);
  in_range("primary_early", primary_early, "-", 0.0, 1.0);
  in_range("primary_mid", primary_mid, "-", 0.0, 1.0);
  if (!(primary_mid > primary_early))
    throw parameter_error("primary_mid", primary_mid, "-", "must be > primary_early");
  positive("primary_ratio_min", primary_ratio_min, "-");
  in_range("secondary_length_min", secondary_length_min, "-", 0.0, 1.0);
  in_range("secondary_band", secondary_band, "-", 1e-6, 0.999);
  positive("tertiary_rise_min", tertiary_rise_min, "-");
  in_range("tertiary_tail", tertiary_tail, "-", 1e-6, 1.0);
  in_range("monotone_tolerance", monotone_tolerance, "-", 0.0, 1.0);
  positive("divergence_factor", divergence_factor, "-");
  if (std::isnan(failure_strain))
    throw parameter_error("failure_strain", failure_strain, "-", "must not be NaN");
  in_range("servo_ratio", servo_ratio, "-", 0.0, 1.0);
  in_range("servo_time_fraction", servo_time_fraction, "-", 0.0, 1.0);
  in_range("ramp_fraction", ramp_fraction, "-", 0.0, 0.5);
  in_range("hold_tolerance", hold_tolerance, "-", 0.0, 0.5);
  in_range("static_ratio", static_ratio, "-", 0.0, 1.0);
  positive("burst_factor", burst_factor, "-");
  in_range("rank_correlation_min", rank_correlation_min, "-", -1.0, 1.0);
  in_range("stress_r2_min", stress_r2_min, "-", 0.0, 1.0);
  // Counts have upper bounds too: a wrapped negative one is huge, and grid_intervals sizes
  // an allocation.
  if (stress_stages_min < 2 || stress_stages_min > max_count)
    throw parameter_error("stress_stages_min", static_cast<double>(stress_stages_min), "-",
                          "must lie in [2, 1000000000]");
  if (min_rows < 3 || min_rows > max_count)
    throw parameter_error("min_rows", static_cast<double>(min_rows), "-",
                          "must lie in [3, 1000000000]");
  if (grid_intervals < 20 || grid_intervals > max_grid_intervals)
    throw parameter_error("grid_intervals", static_cast<double>(grid_intervals), "-",
                          "must lie in [20, 1000000]");
  if (!(bins_per_decade >= 5.0) || !std::isfinite(bins_per_decade))
    throw parameter_error("bins_per_decade", bins_per_decade, "1/decade",
                          "must be >= 5 (theory §7.2 conventions)");
  in_range("bin_start", bin_start, "-", 1e-9, 1.0);
  if (!(bin_start < primary_early))
    throw parameter_error("bin_start", bin_start, "-", "must be < primary_early");
  if (min_bin_rows < 2)
    throw parameter_error("min_bin_rows", static_cast<double>(min_bin_rows), "-", "must be >= 2");
  in_range("primary_rank_max", primary_rank_max, "-", -1.0, 1.0);
  in_range("primary_exponent_min", primary_exponent_min, "-", 0.0, 10.0);
  in_range("quasi_static_ratio", quasi_static_ratio, "-", 1e-12, 1.0);
  if (!std::isnan(kappa_floor)) positive("kappa_floor", kappa_floor, "-");
  in_range("hold_coupling_min", hold_coupling_min, "-", -1.0, 1.0);
  in_range("step_tolerance", step_tolerance, "-", 0.0, 1.0);
  positive("creep_step_ratio_min", creep_step_ratio_min, "-");
  in_range("stress_exponent_min", stress_exponent_min, "-", -100.0, 100.0);
  positive("stress_per_mpa", stress_per_mpa, "stress unit");
}

stage_rows sorted_by_time(const stage_rows& in) {
  std::vector<std::size_t> order(in.time.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return in.time[a] < in.time[b]; });
  auto permute = [&](const std::vector<double>& x) {
    std::vector<double> y;
    if (x.empty()) return y;
    y.reserve(x.size());
    for (std::size_t i : order) y.push_back(x[i]);
    return y;
  };
  return {in.id,          permute(in.time),   permute(in.strain), permute(in.failure_flag),
          permute(in.cracks), permute(in.stress), permute(in.stress_target),
          permute(in.unbalanced), permute(in.kappa)};
}

stage_result analyse_stage(const stage_rows& in, const analysis_options& opt) {
  stage_result r;
  r.id = in.id;
  r.rows = in.time.size();

  const stage_rows s = sorted_by_time(in);
  if (s.time.empty()) {
    r.notes.push_back("no rows");
    return r;
  }
  r.t_begin = s.time.front();
  r.t_end = s.time.back();

  const double t_load = load_on_time(s, opt.hold_tolerance);
  // Every way the stress cannot place the hold start ends in the same fallback.
  const std::string fallback = ": the load is taken to be on after ramp_fraction x T_k";
  if (opt.hold_tolerance > 0.0 && std::isnan(t_load)) {
    const bool columns = !s.stress.empty() && !s.stress_target.empty();
    r.notes.push_back((columns ? "the stress never came within hold_tolerance of its target"
                               : "hold_tolerance needs the stress and stress-target columns") +
                      fallback);
  }
  r.failure = direct_failure(s, opt, t_load);
  series strain = cut(s.time, s.strain, r.failure.failed ? r.failure.time : nan);
  auto usable = [&](const series& x) {
    return x.t.size() >= opt.min_rows && x.t.back() > x.t.front();
  };
  if (!usable(strain)) {
    r.notes.push_back("fewer than " + std::to_string(opt.min_rows) +
                      " usable rows (or no time span) before failure/stage end: rate "
                      "criteria not evaluated");
    if (r.failure.failed) r.failure.time_to_failure = r.failure.time - r.t_begin;
    return r;
  }
  rate_view v = make_view(strain, opt);
  if (!r.failure.failed && s.failure_flag.empty()) {
    const double td = divergence_time(v, opt);
    if (!std::isnan(td)) {
      r.failure.failed = true;
      r.failure.cause = failure_cause::divergence;
      r.failure.time = td;
      strain = cut(s.time, s.strain, td);
      if (!usable(strain)) {
        r.notes.push_back("strain diverges before " + std::to_string(opt.min_rows) +
                          " rows: rate criteria not evaluated");
        r.failure.time_to_failure = td - r.t_begin;
        return r;
      }
      v = make_view(strain, opt);  // the window scales with the time to failure
    }
  }
  if (r.failure.failed) {
    r.failure.time_to_failure = r.failure.time - r.t_begin;
    if (r.failure.time <= r.t_begin) r.notes.push_back("failed at the stage's first row");
  }

  r.analysed = true;
  r.t_begin = v.t0;
  r.t_end = v.t1;
  r.duration = v.span;
  r.window = 2.0 * v.h;
  r.rate_min = v.rate_min;
  r.t_rate_min = v.t_rate_min;
  if (!(v.rate_min > 0.0))
    r.notes.push_back("minimum smoothed rate " + fmt(v.rate_min) +
                      " is not positive: rise ratio and ln(rate_min) undefined");
  {
    std::vector<double> dt;
    for (std::size_t i = 1; i < strain.t.size(); ++i) dt.push_back(strain.t[i] - strain.t[i - 1]);
    const double med = median(dt);
    if (med > r.window)
      r.notes.push_back("sparse sampling: median row spacing " + fmt(med) +
                        " exceeds the smoothing window " + fmt(r.window));
  }
  r.hold_from_stress = !std::isnan(t_load) && t_load <= v.t1;
  if (!std::isnan(t_load) && t_load > v.t1)
    r.notes.push_back("the stress came within hold_tolerance of its target only at t = " +
                      fmt(t_load) + ", after the failure cut at " + fmt(v.t1) + fallback);
  r.t_load = r.hold_from_stress ? t_load : v.t0 + opt.ramp_fraction * v.span;
  r.t_hold = r.t_load;
  if (opt.static_ratio > 0.0) {
    const double ts = settled_time(s, r.t_load, v.t1, opt.static_ratio);
    if (s.unbalanced.empty())
      r.notes.push_back("static_ratio needs the unbalanced-ratio column: the hold starts at the "
                        "load on");
    else if (std::isnan(ts))
      r.notes.push_back("never settled (unbalanced ratio <= " + fmt(opt.static_ratio) +
                        ") between the load on and " + fmt(v.t1) +
                        ": the hold starts at the load on");
    else {
      r.t_hold = ts;
      r.hold_settled = true;
    }
  }
  r.quasi_static = quasi_static_part(s.time, s.strain, s.unbalanced, s.kappa, r.t_hold, v.t1,
                                     r.failure.failed,
                                     {opt.quasi_static_ratio, opt.kappa_floor});
  note_quasi_static(r);
  // Unsmoothed: most primary strain comes within a window of the load (docs/creep_signature.md).
  r.creep_strain = v.strain->raw(r.quasi_static.t_end) - v.strain->raw(r.t_hold);
  if (!s.stress.empty()) {
    std::vector<double> hold, all;
    for (std::size_t i = 0; i < s.time.size() && s.time[i] <= v.t1; ++i) {
      if (!std::isfinite(s.stress[i])) continue;
      all.push_back(s.stress[i]);
      if (s.time[i] >= r.t_hold) hold.push_back(s.stress[i]);
    }
    r.stress = median(hold.empty() ? all : hold);
  }
  r.linear = {primary(v, opt), secondary(v, opt), tertiary(v, opt)};
  if (!s.cracks.empty()) r.cracks = cracks(s, v, r.linear.secondary, opt, r.notes);
  judge_creep_phases(s, opt, r);
  return r;
}

double load_on_time(const stage_rows& s, double hold_tolerance) {
  if (!(hold_tolerance > 0.0) || s.stress.empty() || s.stress_target.empty()) return nan;
  std::vector<double> finite;
  for (double x : s.stress_target)
    if (std::isfinite(x)) finite.push_back(x);
  const double target = median(finite);
  if (!(std::fabs(target) > 0.0)) return nan;
  for (std::size_t i = 0; i < s.time.size(); ++i)
    if (std::fabs(s.stress[i] - target) <= hold_tolerance * std::fabs(target)) return s.time[i];
  return nan;
}

double settled_time(const stage_rows& s, double t_from, double t_to, double static_ratio) {
  if (!(static_ratio > 0.0) || s.unbalanced.size() != s.time.size()) return nan;
  for (std::size_t i = 0; i < s.time.size(); ++i)
    if (s.time[i] >= t_from && s.time[i] <= t_to && s.unbalanced[i] <= static_ratio)
      return s.time[i];
  return nan;
}

std::vector<stage_rows> split_stages(const history& h) {
  std::map<long, stage_rows> by_stage;
  for (std::size_t i = 0; i < h.time.size(); ++i) {
    auto& s = by_stage[h.stage[i]];
    s.id = h.stage[i];
    s.time.push_back(h.time[i]);
    s.strain.push_back(h.strain[i]);
    if (!h.failure_flag.empty()) s.failure_flag.push_back(h.failure_flag[i]);
    if (!h.cracks.empty()) s.cracks.push_back(h.cracks[i]);
    if (!h.stress.empty()) s.stress.push_back(h.stress[i]);
    if (!h.stress_target.empty()) s.stress_target.push_back(h.stress_target[i]);
    if (!h.unbalanced.empty()) s.unbalanced.push_back(h.unbalanced[i]);
    if (!h.kappa.empty()) s.kappa.push_back(h.kappa[i]);
  }
  std::vector<stage_rows> out;
  for (auto& entry : by_stage) out.push_back(std::move(entry.second));
  return out;
}

stress_dependence_result stress_dependence(const std::vector<stage_result>& stages,
                                           const analysis_options& opt,
                                           const std::vector<long>& only) {
  stress_dependence_result sd;
  sd.evaluated = true;
  auto selected = [&](long id) {
    return only.empty() || std::find(only.begin(), only.end(), id) != only.end();
  };
  std::vector<double> x, y;
  for (const auto& s : stages) {
    if (!selected(s.id)) continue;
    if (!s.analysed || !std::isfinite(s.stress)) {
      sd.notes.push_back("stage " + std::to_string(s.id) + " left out: not analysed or no stress");
      continue;
    }
    if (!(s.rate_min > 0.0)) {
      sd.notes.push_back("stage " + std::to_string(s.id) + " left out: rate_min <= 0");
      continue;
    }
    x.push_back(s.stress);
    y.push_back(std::log(s.rate_min));
    sd.stage_ids.push_back(s.id);
  }
  sd.stages_used = x.size();
  if (x.size() >= 2) {
    const line_fit f = fit_line(x, y);
    if (std::isnan(f.slope)) {
      sd.notes.push_back("all stages have the same stress: no fit");
    } else {
      sd.slope = f.slope;
      sd.intercept = f.intercept;
      sd.r2 = f.r2;  // R^2 of a least-squares line = squared Pearson correlation
    }
  }
  sd.pass = sd.stages_used >= opt.stress_stages_min && sd.slope > 0.0 &&
            sd.r2 >= opt.stress_r2_min;

  // A failed stage's creep strain is cut short at failure: it is not comparable.
  std::vector<std::pair<double, double>> sc;  // (stress, creep strain)
  for (const auto& s : stages)
    if (selected(s.id) && s.analysed && !s.failure.failed && std::isfinite(s.stress) &&
        std::isfinite(s.creep_strain))
      sc.emplace_back(s.stress, s.creep_strain);
  std::sort(sc.begin(), sc.end());
  sd.creep_strain_increasing = sc.size() >= 2;
  for (std::size_t i = 1; i < sc.size(); ++i)
    if (!(sc[i].first > sc[i - 1].first && sc[i].second > sc[i - 1].second))
      sd.creep_strain_increasing = false;
  return sd;
}

// Each stage's load step: its stress less the previous stage's; the first stage's, less the
// stress of its own first row (the stress it was loaded from).
void set_load_steps(const std::vector<stage_rows>& rows, std::vector<stage_result>& stages) {
  for (std::size_t k = 0; k < stages.size(); ++k) {
    double before = std::numeric_limits<double>::quiet_NaN();
    if (k > 0) {
      before = stages[k - 1].stress;
    } else {
      const stage_rows first = sorted_by_time(rows[0]);
      for (double x : first.stress)
        if (std::isfinite(x)) {
          before = x;
          break;
        }
    }
    stages[k].load_step = stages[k].stress - before;
  }
}

analysis_result analyse(const history& h, const analysis_options& opt) {
  opt.validate();
  analysis_result out;
  out.rows_read = h.rows_read;
  out.rows_dropped = h.rows_dropped;
  out.malformed_rows = h.malformed_rows;
  if (!h.kappa.empty() && std::isnan(opt.kappa_floor))
    throw input_error("the kappa column '" + h.columns.kappa +
                      "' needs the run's lowest allowed kappa (--kappa-floor)");
  const auto rows = split_stages(h);
  for (const auto& r : rows) out.stages.push_back(analyse_stage(r, opt));

  out.options = opt;
  if (h.stress.empty()) return out;
  set_load_steps(rows, out.stages);
  out.stress = stress_dependence(out.stages, opt);
  out.trends = stress_trends(out.stages, opt);
  return out;
}

}  // namespace rptdem::tools
