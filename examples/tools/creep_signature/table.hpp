// creep_signature/table.hpp: the verdict as a short table for a reader: one line per
// requirement and stage it covers (met or not, with the figure it was judged on), one per
// requirement across stages, and the overall verdict; and the tally of several runs'
// verdicts (theory §7.2.2: "for >= 4 of 5 seeds").
#pragma once

#include "creep_signature/requirements.hpp"

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <string>
#include <vector>

namespace rptdem::tools {

/// The figure a per-stage signature is judged on, e.g. "ratio 8.5 (>= 3), rho -0.99 (<= -0.8),
/// p 0.68 (>= 0.5)".
std::string figure(signature sig, const stage_result& s, const analysis_options& opt);

/// The figure of a signature across stages, from its trends.
std::string figure(signature sig, const stress_trend_result& t, const analysis_options& opt);

/// The table of `reqs` against `a`, ending in "verdict: pass|fail (M of N met)".
void write_table(std::ostream& os, const analysis_result& a,
                 const std::vector<requirement_result>& reqs);

/// One requirement over several runs' JSON verdicts (make_report()).
struct tally_row {
  std::string spec;
  std::size_t met = 0;              ///< runs in which it is met
  std::vector<std::string> unmet;   ///< the runs in which it is not (or absent)
};

/// Every requirement of the first verdict (in its order), counted over all; `names` name
/// the runs (same size as `verdicts`). Throws input_error for a verdict without requirements.
std::vector<tally_row> tally(const std::vector<nlohmann::json>& verdicts,
                             const std::vector<std::string>& names);

/// The tally as a table: "met in K of N (>= min_met)" per requirement, then the verdict.
/// Returns whether every requirement is met in at least min_met runs.
bool write_tally(std::ostream& os, const std::vector<tally_row>& rows, std::size_t runs,
                 std::size_t min_met);

}  // namespace rptdem::tools
