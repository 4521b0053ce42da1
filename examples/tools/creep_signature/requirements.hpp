// creep_signature/requirements.hpp: the --require specs the CLI checks against an analysis.
// Grammar: [no-]SIGNATURE[:STAGES], SIGNATURE = primary | secondary | tertiary | failure |
// crack-burst | damage-correlation | hold-coupling (per stage, theory §7.2.1 and the holds'
// coupling of 7.2.2; STAGES required) or creep-per-step | stress-exponent (across stages,
// theory §7.2.2 (i'), (ii'); without STAGES over every stage, with STAGES over those).
// STAGES = comma list of N, N-M, first, last, all (stage ids of the stage column). Example:
// primary:0-3 tertiary:4 failure:last no-failure:0-3 stress-exponent:1-3. The first
// criteria's stress-dependence and creep-strain-increasing are retired: naming one is an
// error that names its replacement.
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
  hold_coupling,
  creep_per_step,
  stress_exponent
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
  /// A signature across stages restricted to STAGES: the trends over those stages.
  std::optional<stress_trend_result> trend;
};

requirement_result check(const requirement& r, const analysis_result& a);

}  // namespace rptdem::tools
