// creep_signature/stress_trends.hpp: the trends across stages of theory §7.2.2, over the
// stages whose load steps are equal (a first stage loaded from the genesis stress is exempt
// when its step differs) and that held (a failed stage's creep is cut short):
// (i')  creep strain per MPa of load step rises with stage stress, last / first >= 1.5;
// (ii') the log-creep coefficient dε/d ln t per MPa of load step follows sigma^n, n >= 2
//       (the least-squares line of its log against ln sigma over >= stress_stages_min holds).
// The equal step is the median step of the stages after the first; a step within
// step_tolerance of it is equal. Stresses are converted to MPa with stress_per_mpa.
#pragma once

#include "creep_signature/analysis.hpp"

#include <vector>

namespace rptdem::tools {

/// Over the analysed stages whose ids are in `only` (every stage when empty); the stages'
/// stress, load_step, creep_strain and log_creep_coefficient must be set.
stress_trend_result stress_trends(const std::vector<stage_result>& stages,
                                  const analysis_options& opt,
                                  const std::vector<long>& only = {});

}  // namespace rptdem::tools
