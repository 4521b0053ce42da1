// creep_signature/stress_trends.cpp: see stress_trends.hpp.
#include "creep_signature/stress_trends.hpp"

#include "creep_signature/format.hpp"

#include <algorithm>
#include <cmath>

namespace rptdem::tools {
namespace {

struct candidate {
  const stage_result* s;
  double step;  // [MPa]
};

// The analysed, selected stages with a stress and a positive load step, by id.
std::vector<candidate> candidates(const std::vector<stage_result>& stages,
                                  const analysis_options& opt, const std::vector<long>& only,
                                  std::vector<std::string>& notes) {
  std::vector<candidate> c;
  for (const auto& s : stages) {
    if (!only.empty() && std::find(only.begin(), only.end(), s.id) == only.end()) continue;
    const std::string name = "stage " + std::to_string(s.id);
    if (!s.analysed || !std::isfinite(s.stress) || !std::isfinite(s.load_step)) {
      notes.push_back(name + " left out: not analysed, or no stress or load step");
    } else if (!(s.load_step > 0.0)) {
      notes.push_back(name + " left out: its load step " + fmt(s.load_step / opt.stress_per_mpa) +
                      " MPa is not positive");
    } else {
      c.push_back({&s, s.load_step / opt.stress_per_mpa});
    }
  }
  return c;
}

}  // namespace

stress_trend_result stress_trends(const std::vector<stage_result>& stages,
                                  const analysis_options& opt, const std::vector<long>& only) {
  stress_trend_result t;
  t.evaluated = true;
  const auto all = candidates(stages, opt, only, t.notes);
  if (all.empty()) return t;
  std::vector<double> steps;
  for (std::size_t i = all.size() > 1 ? 1 : 0; i < all.size(); ++i) steps.push_back(all[i].step);
  t.reference_step = median(steps);
  std::vector<candidate> used;
  for (const auto& c : all) {
    const std::string name = "stage " + std::to_string(c.s->id);
    if (std::abs(c.step - t.reference_step) > opt.step_tolerance * t.reference_step)
      t.notes.push_back(name + " left out: its load step " + fmt(c.step) + " MPa is not the equal step " +
                        fmt(t.reference_step) + " MPa");
    else if (c.s->failure.failed)
      t.notes.push_back(name + " left out: it failed (its creep is cut short)");
    else
      used.push_back(c);
  }
  std::sort(used.begin(), used.end(),
            [](const candidate& a, const candidate& b) { return a.s->stress < b.s->stress; });
  std::vector<double> ln_sigma, ln_coef;
  for (const auto& c : used) {
    t.stage_ids.push_back(c.s->id);
    t.stress.push_back(c.s->stress / opt.stress_per_mpa);
    t.creep_per_step.push_back(c.s->creep_strain / c.step);
    t.log_coefficient_per_step.push_back(c.s->log_creep_coefficient / c.step);
    if (t.log_coefficient_per_step.back() > 0.0) {
      ln_sigma.push_back(std::log(t.stress.back()));
      ln_coef.push_back(std::log(t.log_coefficient_per_step.back()));
    } else {
      t.notes.push_back("stage " + std::to_string(c.s->id) +
                        " left out of the sigma^n fit: log-creep coefficient not positive");
    }
  }
  // (i'): strictly rising with stress, and by creep_step_ratio_min from the first to the last.
  const auto& c = t.creep_per_step;
  t.creep_increasing = c.size() >= 2;
  for (std::size_t i = 1; i < c.size(); ++i)
    if (!(c[i] > c[i - 1] && t.stress[i] > t.stress[i - 1])) t.creep_increasing = false;
  if (c.size() >= 2 && c.front() > 0.0) t.creep_ratio = c.back() / c.front();
  t.creep_pass = t.creep_increasing && t.creep_ratio >= opt.creep_step_ratio_min;
  // (ii')
  const line_fit f = fit_line(ln_sigma, ln_coef);
  t.exponent = f.slope;
  t.intercept = f.intercept;
  t.r2 = f.r2;
  t.exponent_pass = ln_sigma.size() >= opt.stress_stages_min && t.exponent >= opt.stress_exponent_min;
  if (used.size() < 2) t.notes.push_back("fewer than 2 equal-step stages that held: no trend");
  return t;
}

}  // namespace rptdem::tools
