// creep_signature/creep_phases.hpp: the per-run criteria of theory §7.2.1 on a stage's
// quasi-static part, from the hold's settled start t_hold to the part's end:
// - primary: on log bins up to primary_mid x T_k, rate(0.05 T_k) / rate(0.5 T_k) >= 3,
//   Spearman(ln t, ln rate) <= -0.8 and the fitted p of rate ~ t^-p >= 0.5 (local rises
//   from crack bursts are allowed: no monotone test);
// - secondary: the longest interval of the part's linear view (2 % moving window) whose
//   rate stays within +-30 % of its mean, >= 20 % of T_k (of the quasi-static time to
//   failure in a failed stage);
// - tertiary: the linear view's rate at the part's end >= 10x ε̇_min (the minimum binned
//   rate) and rising through the last 10 % of the part;
// - damage-strain coupling: Spearman(binned rate, binned dN/dt);
// and the log-creep coefficient dε/d ln t over the bins (theory §7.2.2 (ii')).
#pragma once

#include "creep_signature/analysis.hpp"

namespace rptdem::tools {

/// Fills r.bins, binned_rate_min, log_creep_coefficient, primary, secondary, tertiary and
/// coupling from the rows of `s` (sorted) in [r.t_hold, r.quasi_static.t_end]; r.duration
/// (T_k), r.t_hold, r.failure and r.quasi_static must be set. Notes what it cannot judge.
void judge_creep_phases(const stage_rows& s, const analysis_options& opt, stage_result& r);

}  // namespace rptdem::tools
