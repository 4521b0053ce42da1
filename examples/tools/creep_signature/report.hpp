// creep_signature/report.hpp: the verdict as JSON (structure documented in
// docs/creep_signature.md). Non-finite numbers are written as null.
#pragma once

#include "creep_signature/analysis.hpp"
#include "creep_signature/requirements.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rptdem::tools {

struct report_input {
  std::string file;
  column_names columns;
};

nlohmann::json to_json(const stage_result& s);
nlohmann::json to_json(const stress_dependence_result& s);
nlohmann::json to_json(const stress_trend_result& t);
nlohmann::json to_json(const requirement_result& r);
nlohmann::json to_json(const analysis_options& o);

/// The whole verdict: input, criteria, stages, stress dependence, requirements and
/// "verdict": "pass" iff every requirement is met (also "pass" with no requirement).
nlohmann::json make_report(const report_input& in, const analysis_options& opt,
                           const analysis_result& a,
                           const std::vector<requirement_result>& reqs);

}  // namespace rptdem::tools
