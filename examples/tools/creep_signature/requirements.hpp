// creep_signature/requirements.hpp: the --require specs the CLI checks against an analysis.
// Grammar: SIGNATURE[:STAGES], SIGNATURE = [no-]primary | secondary | tertiary | failure |
// crack-burst | damage-correlation (per stage; STAGES required) or [no-]stress-dependence |
// creep-strain-increasing (across stages; without STAGES over every stage, with STAGES over
// those: theory §7.2 asks the fit "over >= 3 stages"). STAGES = comma list of N, N-M,
// first, last, all (stage ids of the stage column). Example: primary:0-3 tertiary:4
// failure:last no-failure:0-3 stress-dependence:1-3.
#pragma once

#include "creep_signature/analysis.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rptdem::tools {

enum class signature {
  primary,
  secondary,
  tertiary,
  failure,
  crack_burst,
  damage_correlation,
  stress_dependence,
  creep_strain_increasing
};
const char* to_string(signature s);
bool is_global(signature s);

struct stage_selector {
  enum class kind { id_range, first, last, all };
  kind k = kind::all;
  long lo = 0, hi = 0;  ///< inclusive, for id_range
};

struct requirement {
  std::string spec;  ///< as written
  signature sig = signature::primary;
  bool negated = false;  ///< "no-" prefix: the signature must be absent
  std::vector<stage_selector> stages;
};

/// Parses one spec; throws input_error with the spec and what is wrong in it.
requirement parse_requirement(const std::string& spec);

struct requirement_result {
  requirement req;
  bool met = false;
  std::vector<long> stages;             ///< resolved stage ids present in the data
  std::vector<long> failed_stages;      ///< analysed, but the requirement does not hold
  std::vector<long> missing_stages;     ///< requested ids with no row in the history
  std::vector<long> unanalysed_stages;  ///< too few rows to tell: counts as not met
  /// A signature across stages restricted to STAGES: its fit over those stages.
  std::optional<stress_dependence_result> fit;
};

requirement_result check(const requirement& r, const analysis_result& a);

}  // namespace rptdem::tools
