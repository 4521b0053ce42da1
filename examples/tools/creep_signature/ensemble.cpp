// creep_signature/ensemble.cpp: see ensemble.hpp.
#include "creep_signature/ensemble.hpp"

#include "creep_signature/analysis.hpp"
#include "creep_signature/format.hpp"
#include "creep_signature/smoothing.hpp"

#include <rptdem/core/parameter_error.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>

namespace rptdem::tools {
namespace {

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

void ensemble_options::validate() const {
  using namespace rptdem::check;
  in_range("hold_tolerance", hold_tolerance, "-", 0.0, 0.5);
  in_range("static_ratio", static_ratio, "-", 0.0, 1.0);
  // The grid is allocated per stage: bounded, so that a typo cannot ask for terabytes.
  if (uniform_points < 2 || uniform_points > max_grid_points)
    throw parameter_error("uniform_points", static_cast<double>(uniform_points), "-",
                          "must lie in [2, 1000000]");
  if (geometric_points > max_grid_points)
    throw parameter_error("geometric_points", static_cast<double>(geometric_points), "-",
                          "must lie in [0, 1000000]");
}

ensemble_result ensemble_mean(const std::vector<history>& runs, const ensemble_options& opt) {
  opt.validate();
  if (runs.size() < 2)
    throw input_error("ensemble mean: needs at least 2 histories, got " +
                      std::to_string(runs.size()));
  const auto& first = runs.front();
  for (std::size_t i = 1; i < runs.size(); ++i)
    if (runs[i].cracks.empty() != first.cracks.empty() ||
        runs[i].stress.empty() != first.stress.empty() ||
        runs[i].stress_target.empty() != first.stress_target.empty() ||
        runs[i].failure_flag.empty() != first.failure_flag.empty() ||
        runs[i].unbalanced.empty() != first.unbalanced.empty())
      throw input_error("ensemble mean: history " + std::to_string(i + 1) +
                        " does not have the same optional columns as history 1");

  if (opt.hold_tolerance > 0.0 && (first.stress.empty() || first.stress_target.empty()))
    throw input_error("ensemble mean: aligning at the load on (hold_tolerance) needs the "
                      "stress and stress-target columns");
  if (opt.static_ratio > 0.0 && first.unbalanced.empty())
    throw input_error("ensemble mean: aligning where a stage settles (static_ratio) needs the "
                      "unbalanced-ratio column");

  ensemble_result out;
  out.runs = runs.size();
  std::vector<std::map<long, stage_rows>> by_run(runs.size());
  std::map<long, std::size_t> seen;  // stage id -> number of runs that have it
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (auto& s : split_stages(runs[i])) {
      ++seen[s.id];
      by_run[i].emplace(s.id, sorted_by_time(s));
    }

  for (const auto& [id, count] : seen) {
    const std::string stage = "stage " + std::to_string(id);
    if (count < runs.size()) {
      out.notes.push_back(stage + " left out: only " + std::to_string(count) + " of " +
                          std::to_string(runs.size()) + " histories have it");
      continue;
    }
    ensemble_stage m;
    m.id = id;
    std::string skip;
    double duration = std::numeric_limits<double>::infinity();
    double tau_first = std::numeric_limits<double>::infinity();  // earliest row after a start
    for (std::size_t i = 0; i < runs.size() && skip.empty(); ++i) {
      const stage_rows& s = by_run[i].at(id);
      const std::string run = "history " + std::to_string(i + 1);
      const auto failed = std::find_if(s.failure_flag.begin(), s.failure_flag.end(),
                                       [](double f) { return std::isfinite(f) && f != 0.0; });
      if (failed != s.failure_flag.end()) {
        skip = stage + " left out: " + run + " failed in it at t = " +
               fmt(s.time[static_cast<std::size_t>(failed - s.failure_flag.begin())]) +
               " (no common duration)";
        break;
      }
      if (s.time.size() < 2 || !all_finite(s.strain)) {
        skip = stage + " left out: " + run + " has fewer than 2 rows or a non-finite strain";
        break;
      }
      double start = s.time.front();
      if (opt.hold_tolerance > 0.0) {
        const double on = load_on_time(s, opt.hold_tolerance);
        if (std::isnan(on))
          out.notes.push_back(stage + ", " + run +
                              ": the stress never came within hold_tolerance of its target; "
                              "aligned at its first row");
        else
          start = on;
      }
      if (opt.static_ratio > 0.0) {
        const double settled = settled_time(s, start, s.time.back(), opt.static_ratio);
        if (std::isnan(settled))
          out.notes.push_back(stage + ", " + run + ": never settled (unbalanced ratio <= " +
                              fmt(opt.static_ratio) + "); aligned at its load on");
        else
          start = settled;
      }
      m.start_times.push_back(start);
      duration = std::min(duration, s.time.back() - start);
      for (double t : s.time)
        if (t > start) {
          tau_first = std::min(tau_first, t - start);
          break;
        }
    }
    if (skip.empty() && !(duration > 0.0))
      skip = stage + " left out: a history has no time after its aligned start";
    if (!skip.empty()) {
      out.notes.push_back(skip);
      continue;
    }
    m.duration = duration;

    const std::size_t nu = opt.uniform_points, ng = opt.geometric_points;
    for (std::size_t j = 0; j < nu; ++j)
      m.tau.push_back(j + 1 == nu ? duration
                                  : duration * static_cast<double>(j) /
                                        static_cast<double>(nu - 1));
    if (ng >= 2 && tau_first < duration) {
      const double r = std::log(duration / tau_first);
      for (std::size_t j = 0; j + 1 < ng; ++j)
        m.tau.push_back(tau_first *
                        std::exp(r * static_cast<double>(j) / static_cast<double>(ng - 1)));
    }
    std::sort(m.tau.begin(), m.tau.end());
    m.tau.erase(std::unique(m.tau.begin(), m.tau.end()), m.tau.end());

    const double n = static_cast<double>(runs.size());
    // A copy of the binding: Clang 14 does not capture structured bindings in lambdas.
    const auto stage_id = id;
    auto mean_of = [&](auto column) {
      std::vector<double> y(m.tau.size(), 0.0);
      for (std::size_t i = 0; i < runs.size(); ++i) {
        const stage_rows& s = by_run[i].at(stage_id);
        const std::vector<double>& col = s.*column;
        for (std::size_t j = 0; j < m.tau.size(); ++j)
          y[j] += interpolate_linear(s.time, col, m.start_times[i] + m.tau[j]) / n;
      }
      return y;
    };
    m.strain = mean_of(&stage_rows::strain);
    if (!first.cracks.empty()) m.cracks = mean_of(&stage_rows::cracks);
    if (!first.stress.empty()) m.stress = mean_of(&stage_rows::stress);
    if (!first.stress_target.empty()) m.stress_target = mean_of(&stage_rows::stress_target);
    if (!first.unbalanced.empty()) m.unbalanced = mean_of(&stage_rows::unbalanced);
    out.stages.push_back(std::move(m));
  }
  return out;
}

void write_ensemble_csv(std::ostream& os, const ensemble_result& m, const column_names& names,
                        const std::vector<std::string>& sources) {
  os << "# rptdem_history_mean: the stage-wise mean of " << m.runs << " histories\n";
  for (const auto& s : sources) os << "#   " << s << "\n";
  for (const auto& s : m.stages) {
    os << "# stage " << s.id << ": " << s.duration << " from each run's aligned start (";
    for (std::size_t i = 0; i < s.start_times.size(); ++i)
      os << (i ? ", " : "") << s.start_times[i];
    os << ")\n";
  }
  for (const auto& note : m.notes) os << "# " << note << "\n";
  const std::string flag = names.failure_flag.empty() ? "failed" : names.failure_flag;
  os << names.time << "," << (names.stage.empty() ? "stage" : names.stage) << ","
     << names.strain;
  const bool cracks = !m.stages.empty() && !m.stages.front().cracks.empty();
  const bool stress = !m.stages.empty() && !m.stages.front().stress.empty();
  const bool target = !m.stages.empty() && !m.stages.front().stress_target.empty();
  const bool unbalanced = !m.stages.empty() && !m.stages.front().unbalanced.empty();
  if (cracks) os << "," << names.cracks;
  if (stress) os << "," << names.stress;
  if (target) os << "," << names.stress_target;
  if (unbalanced) os << "," << names.unbalanced;
  os << "," << flag << ",runs\n";
  os.precision(std::numeric_limits<double>::max_digits10);
  double offset = 0.0;
  for (const auto& s : m.stages) {
    for (std::size_t j = 0; j < s.tau.size(); ++j) {
      os << offset + s.tau[j] << "," << s.id << "," << s.strain[j];
      if (cracks) os << "," << s.cracks[j];
      if (stress) os << "," << s.stress[j];
      if (target) os << "," << s.stress_target[j];
      if (unbalanced) os << "," << s.unbalanced[j];
      os << ",0," << m.runs << "\n";
    }
    offset += s.duration;
  }
}

}  // namespace rptdem::tools
