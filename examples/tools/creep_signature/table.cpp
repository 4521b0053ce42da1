// creep_signature/table.cpp: see table.hpp.
#include "creep_signature/table.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace rptdem::tools {
namespace {

// Three significant digits: a table is read, not parsed.
std::string g3(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "n/a";
  std::ostringstream os;
  os << std::setprecision(3) << v;
  return os.str();
}

std::string yes_no(bool b) { return b ? "yes" : "no"; }

std::string ids(const std::vector<long>& v) {
  std::string s;
  for (long id : v) s += (s.empty() ? "" : ",") + std::to_string(id);
  return s.empty() ? "none" : s;
}

std::string failure_figure(const stage_result& s) {
  if (!s.failure.failed) return "no failure";
  std::string f = std::string(to_string(s.failure.cause)) + " at t_f = " +
                  g3(s.failure.time_to_failure) + " from the stage start";
  const auto& c = s.quasi_static.collapse;
  if (!c.present) return f;
  f += ", quasi-static for " + g3(s.quasi_static.time) + " (creep strain " + g3(s.creep_strain) +
       "), then " + g3(c.duration) + " not quasi-static (strain " + g3(c.strain) + ")";
  if (c.dynamic)
    f += ", of it " + g3(c.floor_duration) + " a dynamic collapse at the kappa floor (strain " +
         g3(c.floor_strain) + ")";
  return f;
}

std::string line(const std::string& stage, const std::string& spec, const std::string& verdict,
                 const std::string& fig) {
  std::ostringstream os;
  os << std::left << std::setw(7) << stage << std::setw(26) << spec << std::setw(9) << verdict
     << fig;
  return os.str();
}

std::string spec_name(const requirement& r) {
  return std::string(r.negated ? "no-" : "") + to_string(r.sig);
}

bool contains(const std::vector<long>& v, long id) {
  return std::find(v.begin(), v.end(), id) != v.end();
}

}  // namespace

std::string figure(signature sig, const stage_result& s, const analysis_options& opt) {
  if (!s.analysed && sig != signature::failure) return "not analysed (see notes)";
  switch (sig) {
    case signature::primary: {
      const auto& p = s.primary;
      if (!p.evaluated) return "not judged (see notes)";
      return "ratio " + (p.ratio_infinite ? std::string("inf") : g3(p.ratio)) + " (>= " +
             g3(opt.primary_ratio_min) + "), rho " + g3(p.rank_correlation) + " (<= " +
             g3(opt.primary_rank_max) + "), p " + g3(p.exponent) + " (>= " +
             g3(opt.primary_exponent_min) + ")";
    }
    case signature::secondary:
      if (!s.secondary.evaluated) return "not judged (see notes)";
      return "band over " + g3(s.secondary.length_fraction) + " of " +
             (s.failure.failed ? "the quasi-static t_f" : "T_k") + " (>= " +
             g3(opt.secondary_length_min) + ")";
    case signature::tertiary:
      if (!s.tertiary.evaluated) return "not judged (see notes)";
      return "rise " + g3(s.tertiary.rise_ratio) + "x eps_min (>= " + g3(opt.tertiary_rise_min) +
             "), rising at the end: " + yes_no(s.tertiary.accelerating) +
             ", quasi-static " + g3(s.quasi_static.time) + " of " + g3(s.duration);
    case signature::failure: return failure_figure(s);
    case signature::crack_burst:
      if (!s.cracks.evaluated) return "no crack column";
      return "crack-rate burst " + g3(s.cracks.burst_ratio) + "x (>= " + g3(opt.burst_factor) + ")";
    case signature::damage_correlation:
    case signature::hold_coupling:
      if (!s.coupling.evaluated) return "not judged (no crack column or < 3 bins)";
      return "rho(rate, dN/dt) " + g3(s.coupling.rank_correlation) + " (>= " +
             g3(sig == signature::hold_coupling ? opt.hold_coupling_min : opt.rank_correlation_min) +
             ") on " + std::to_string(s.coupling.bins) + " bins";
    default: return {};
  }
}

std::string figure(signature sig, const stress_trend_result& t, const analysis_options& opt) {
  if (!t.evaluated) return "no stress column";
  const std::string over = "over stages " + ids(t.stage_ids);
  if (sig == signature::creep_per_step)
    return over + ": last/first " + g3(t.creep_ratio) + " (>= " + g3(opt.creep_step_ratio_min) +
           "), rising: " + yes_no(t.creep_increasing);
  return over + ": n " + g3(t.exponent) + " (>= " + g3(opt.stress_exponent_min) + "), R^2 " +
         g3(t.r2);
}

void write_table(std::ostream& os, const analysis_result& a,
                 const std::vector<requirement_result>& reqs) {
  os << line("stage", "signature", "verdict", "figure") << "\n";
  // Stage by stage, in the requirements' order within a stage; then what no stage carries.
  for (const auto& s : a.stages)
    for (const auto& r : reqs) {
      if (is_global(r.req.sig) || !contains(r.stages, s.id)) continue;
      const bool bad = contains(r.failed_stages, s.id) || contains(r.unanalysed_stages, s.id);
      os << line(std::to_string(s.id), spec_name(r.req), bad ? "NOT MET" : "met",
                 figure(r.req.sig, s, a.options))
         << "\n";
    }
  std::size_t met = 0;
  for (const auto& r : reqs) {
    met += r.met ? 1 : 0;
    for (long id : r.missing_stages)
      os << line(std::to_string(id), spec_name(r.req), "NOT MET", "no such stage in the history")
         << "\n";
    if (is_global(r.req.sig))
      os << line(r.req.stages.empty() ? "all" : ids(r.stages), spec_name(r.req),
                 r.met ? "met" : "NOT MET", figure(r.req.sig, r.trend ? *r.trend : a.trends, a.options))
         << "\n";
  }
  os << "verdict: " << (met == reqs.size() ? "pass" : "fail") << " (" << met << " of "
     << reqs.size() << " requirements met)\n";
}

std::vector<tally_row> tally(const std::vector<nlohmann::json>& verdicts,
                             const std::vector<std::string>& names) {
  std::vector<tally_row> rows;
  if (verdicts.empty()) return rows;
  const auto& first = verdicts.front();
  if (!first.contains("requirements") || !first.at("requirements").is_array())
    throw input_error(names.front() + ": no \"requirements\" in the verdict");
  for (const auto& req : first.at("requirements")) rows.push_back({req.at("spec").get<std::string>(), 0, {}});
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    const auto& v = verdicts[i];
    if (!v.contains("requirements") || !v.at("requirements").is_array())
      throw input_error(names[i] + ": no \"requirements\" in the verdict");
    for (auto& row : rows) {
      bool met = false;
      for (const auto& req : v.at("requirements"))
        if (req.at("spec") == row.spec) met = req.at("met").get<bool>();
      if (met) {
        ++row.met;
      } else {
        row.unmet.push_back(names[i]);
      }
    }
  }
  return rows;
}

bool write_tally(std::ostream& os, const std::vector<tally_row>& rows, std::size_t runs,
                 std::size_t min_met) {
  os << std::left << std::setw(34) << "requirement" << std::setw(9) << "verdict"
     << "met in\n";
  bool all = true;
  for (const auto& r : rows) {
    const bool ok = r.met >= min_met;
    all = all && ok;
    os << std::left << std::setw(34) << r.spec << std::setw(9) << (ok ? "met" : "NOT MET")
       << r.met << " of " << runs << " (>= " << min_met << ")";
    if (!r.unmet.empty()) {
      os << "; not in";
      for (const auto& n : r.unmet) os << " " << n;
    }
    os << "\n";
  }
  os << "verdict: " << (all ? "pass" : "fail") << " (each requirement in >= " << min_met
     << " of " << runs << " runs)\n";
  return all;
}

}  // namespace rptdem::tools
