// creep_signature/ensemble.hpp: the stage-wise mean of several realisations of one test (the
// same protocol on differently seeded samples). A small sample creeps in bursts, bond breaks
// that come a few at a time; the mean over independent realisations is the estimate of the
// expected creep curve that a larger specimen would show, and the checker (analysis.hpp)
// can then be run on it like on any history (docs/creep_signature.md, "Ensemble mean").
//
// Each run's stage is put on its own clock tau = t - t_start, where t_start is the time its
// load comes on (load_on_time, with the stress columns) or else the stage's first row, or,
// with static_ratio, the first row from there at which it has settled (settled_time); the
// strain, crack count and stresses are interpolated linearly (as the checker does) onto a
// common grid of tau in [0, the shortest run's stage duration] and averaged. A stage in
// which any run failed has no common duration, so it is left out with a note.
#pragma once

#include "creep_signature/history.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace rptdem::tools {

/// Largest grid of one stage (each option) [points].
inline constexpr std::size_t max_grid_points = 1000000;

struct ensemble_options {
  /// [-] > 0: align every run at the row where its load comes on (needs the stress and
  /// stress-target columns); 0: at the stage's first row.
  double hold_tolerance = 0.0;
  /// [-] > 0: then at its first row from there whose unbalanced-force ratio is at most this
  /// (settled_time; needs the unbalanced column), as the checker starts its hold.
  double static_ratio = 0.0;
  std::size_t uniform_points = 2000;    ///< grid points evenly spaced in tau, [2, 1e6]
  std::size_t geometric_points = 400;   ///< more, spaced evenly in ln tau (early creep), [0, 1e6]
  void validate() const;                ///< throws rptdem::parameter_error
};

/// One stage of the mean history, on tau (the time since the aligned start).
struct ensemble_stage {
  long id = 0;
  double duration = 0;                  ///< the shortest run's span from its aligned start
  std::vector<double> start_times;      ///< per run, the aligned start (absolute time)
  std::vector<double> tau, strain;      ///< the grid, the mean strain
  std::vector<double> cracks, stress, stress_target, unbalanced;  ///< empty when not in inputs
};

struct ensemble_result {
  std::size_t runs = 0;
  std::vector<ensemble_stage> stages;   ///< stages present in every run, none failed
  std::vector<std::string> notes;       ///< every stage left out, and why
};

/// The mean of `runs` (>= 2, read with the same column names). Throws input_error when
/// fewer than two runs are given or they do not carry the same optional columns.
ensemble_result ensemble_mean(const std::vector<history>& runs, const ensemble_options& opt);

/// Writes `m` as a history CSV the checker reads: one row per grid point, stage after stage
/// on one time axis (stage k starts where stage k-1 ended), columns named as in `names`
/// (failure flag all 0, plus `runs`). Comment lines record the inputs and the notes.
void write_ensemble_csv(std::ostream& os, const ensemble_result& m, const column_names& names,
                        const std::vector<std::string>& sources);

}  // namespace rptdem::tools
