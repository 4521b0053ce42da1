// creep_signature/analysis.hpp: the checker's options and results, and the per-stage
// analysis of a history (history.hpp) for the creep-stage signatures of theory §7.2.
//
// Per stage, on its own clock: T_k is the stage's data span (first row to last row, or to
// failure); t is the time since the hold's settled start t_hold. The criteria of theory
// §7.2.1 are judged on the stage's quasi-static part (quasi_static.hpp, theory §7.2.0):
// primary creep on log-spaced time bins (log_bins.hpp), secondary and tertiary creep on the
// linear-time view of that part (linear_view.hpp: the 2 % moving window), ε̇_min the
// minimum binned rate (creep_phases.hpp). The whole stage's linear view (the first
// criteria, informative) is kept in `linear`. Failure follows theory §5.6 item 4 and the
// servo criterion of 5.4; the trends across stages of theory §7.2.2 (i'), (ii') are in
// stress_trends.hpp. Times are in the unit of the time column; rates in 1/(that unit);
// strain is dimensionless.
#pragma once

#include "creep_signature/history.hpp"
#include "creep_signature/log_bins.hpp"
#include "creep_signature/quasi_static.hpp"
#include "creep_signature/stats.hpp"

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace rptdem::tools {

/// Thresholds (theory §7.2 [PROPOSED] values as defaults) and numerical choices.
/// Upper bounds of the options' counts: min_rows and stress_stages_min [-], grid_intervals.
inline constexpr std::size_t max_count = 1000000000;
inline constexpr std::size_t max_grid_intervals = 1000000;

struct analysis_options {
  double window_fraction = 0.02;       ///< [-] moving-average window / T_k (full width)
  double primary_early = 0.05;         ///< [-] early time of the primary ratio / T_k
  double primary_mid = 0.5;            ///< [-] late time of the primary ratio / T_k
  double primary_ratio_min = 3.0;      ///< [-] rate(early) / rate(mid) at least this
  double secondary_length_min = 0.2;   ///< [-] secondary interval / T_k (or / t_f) at least
  double secondary_band = 0.3;         ///< [-] rate within +-band of its interval mean
  double tertiary_rise_min = 10.0;     ///< [-] rate at failure / stage minimum at least
  double tertiary_tail = 0.1;          ///< [-] accelerating over this last part of t_f
  double monotone_tolerance = 0.05;    ///< [-] allowed counter-trend, fraction of the rate scale
  double divergence_factor = 100.0;    ///< [-] theory §5.6 4(i): rate > this * minimum
  double failure_strain = std::numeric_limits<double>::infinity();  ///< [-] 5.6 4(iii)
  double servo_ratio = 0.9;            ///< [-] 5.4: stress below this * target...
  double servo_time_fraction = 0.01;   ///< [-] ...for longer than this * T_k is failure
  double ramp_fraction = 0.02;         ///< [-] loading ramp / T_k, excluded from creep strain
  /// [-] > 0: a stage's load is on from its first row with |stress - target| <= this x
  /// |target| (needs the stress and stress-target columns); 0: after ramp_fraction x T_k.
  double hold_tolerance = 0.0;
  /// [-] > 0: the hold then starts at the first row, from the load on, whose unbalanced-force
  /// ratio is at most this (needs the unbalanced column): the specimen has settled under the
  /// load, so the load step's rate-independent response (its bond-break cascade, its
  /// overshoot) counts as instantaneous strain, not creep. 0: the hold starts at the load on.
  double static_ratio = 0.0;
  double burst_factor = 10.0;          ///< [-] crack rate near failure / secondary value
  double rank_correlation_min = 0.7;   ///< [-] Spearman(rate, crack rate) at least
  double stress_r2_min = 0.9;          ///< [-] R^2 of ln(rate_min) vs stress at least
  std::size_t stress_stages_min = 3;   ///< stages needed for the stress fit, [2, 1e9]
  std::size_t min_rows = 5;            ///< fewer rows: the stage is reported, not analysed, [3, 1e9]
  std::size_t grid_intervals = 200;    ///< analysis grid per stage (window = 4 intervals), [20, 1e6]
  // Log-binned rates and the primary criterion of theory §7.2.1.
  double bins_per_decade = 5.0;        ///< [1/decade] log bins at least this dense (>= 5)
  double bin_start = 1e-3;             ///< [-] first bin edge / T_k, from t_hold
  std::size_t min_bin_rows = 2;        ///< rows a bin must hold, else it joins the next
  double primary_rank_max = -0.8;      ///< [-] Spearman(ln t, ln rate) at most this
  double primary_exponent_min = 0.5;   ///< [-] fitted p of rate ~ t^-p at least this
  // The quasi-static part of theory §7.2.0.
  double quasi_static_ratio = 1e-3;    ///< [-] R_u at most this (needs the unbalanced column)
  /// [-] the run's lowest allowed kappa (needs the kappa column); NaN: kappa not judged.
  double kappa_floor = std::numeric_limits<double>::quiet_NaN();
  // Theory §7.2.2.
  double hold_coupling_min = 0.5;      ///< [-] Spearman(binned rate, dN/dt) in the holds
  double step_tolerance = 0.1;         ///< [-] load steps within this share are equal
  double creep_step_ratio_min = 1.5;   ///< [-] (i'): last / first creep per MPa of step
  double stress_exponent_min = 2.0;    ///< [-] (ii'): n of the log-creep coefficient ~ sigma^n
  double stress_per_mpa = 1.0;         ///< [stress unit] 1 MPa in the stress column's unit

  /// Throws rptdem::parameter_error naming the option, its value and unit.
  void validate() const;
};

enum class failure_cause { none, flag, servo, failure_strain, non_finite_strain, divergence };
const char* to_string(failure_cause c);

struct primary_result {
  bool evaluated = false;
  bool pass = false;
  double rate_early = std::numeric_limits<double>::quiet_NaN();  ///< at primary_early * T_k
  double rate_mid = std::numeric_limits<double>::quiet_NaN();    ///< at primary_mid * T_k
  double ratio = std::numeric_limits<double>::quiet_NaN();  ///< NaN when rate_mid <= 0
  bool ratio_infinite = false;  ///< rate_mid <= 0 < rate_early: creep stopped
  bool monotone = false;        ///< decreasing over [early, mid] T_k
};

struct secondary_result {
  bool evaluated = false;
  bool pass = false;
  double t_begin = std::numeric_limits<double>::quiet_NaN();  ///< longest band interval
  double t_end = std::numeric_limits<double>::quiet_NaN();
  double length_fraction = 0.0;  ///< its length / T_k (or / t_f)
  double mean_rate = std::numeric_limits<double>::quiet_NaN();
};

struct tertiary_result {
  bool evaluated = false;
  bool pass = false;
  double rate_end = std::numeric_limits<double>::quiet_NaN();  ///< at failure (or stage end)
  double rise_ratio = std::numeric_limits<double>::quiet_NaN();  ///< rate_end / rate_min
  bool accelerating = false;  ///< rate increasing over the last tertiary_tail of t_f
};

struct failure_result {
  bool failed = false;
  failure_cause cause = failure_cause::none;
  double time = std::numeric_limits<double>::quiet_NaN();             ///< absolute
  double time_to_failure = std::numeric_limits<double>::quiet_NaN();  ///< from stage start
};

struct crack_result {
  bool evaluated = false;
  double rank_correlation = std::numeric_limits<double>::quiet_NaN();  ///< Spearman
  bool correlated = false;
  double secondary_rate = std::numeric_limits<double>::quiet_NaN();  ///< reference dN/dt
  double peak_rate = std::numeric_limits<double>::quiet_NaN();  ///< max dN/dt, last tail
  double burst_ratio = std::numeric_limits<double>::quiet_NaN();  ///< NaN if reference is 0
  bool burst = false;
};

/// The whole stage's linear-time view, as the first criteria judged it (informative).
struct linear_criteria {
  primary_result primary;      ///< ratio and monotone decrease of the smoothed rate
  secondary_result secondary;  ///< over the whole stage
  tertiary_result tertiary;    ///< rise at the stage's end against its smoothed minimum
};

/// Primary creep on log bins up to primary_mid x T_k (theory §7.2.1).
struct log_primary_result {
  bool evaluated = false;  ///< enough bins, and the quasi-static part reaches primary_mid x T_k
  bool pass = false;
  std::size_t bins = 0;    ///< bins up to primary_mid x T_k
  double rate_early = std::numeric_limits<double>::quiet_NaN();  ///< at primary_early x T_k
  double rate_mid = std::numeric_limits<double>::quiet_NaN();    ///< at primary_mid x T_k
  double ratio = std::numeric_limits<double>::quiet_NaN();  ///< NaN when rate_mid <= 0
  bool ratio_infinite = false;  ///< rate_mid <= 0 < rate_early: creep stopped
  double rank_correlation = std::numeric_limits<double>::quiet_NaN();  ///< Spearman(ln t, rate)
  double exponent = std::numeric_limits<double>::quiet_NaN();  ///< p of rate ~ t^-p (fit)
  double exponent_r2 = std::numeric_limits<double>::quiet_NaN();  ///< R^2 of ln rate on ln t
  /// c of the same fit, ln rate = -p ln t + c (t since t_hold): the line a figure draws.
  double exponent_intercept = std::numeric_limits<double>::quiet_NaN();
};

/// Damage-strain coupling on the log bins of the quasi-static part (theory §7.2.1, 7.2.2).
struct coupling_result {
  bool evaluated = false;  ///< a crack column and >= 3 bins
  std::size_t bins = 0;
  double rank_correlation = std::numeric_limits<double>::quiet_NaN();  ///< Spearman(rate, dN/dt)
  bool correlated = false;    ///< >= rank_correlation_min (the failure stage, 7.2.1)
  bool hold_coupled = false;  ///< >= hold_coupling_min (the holds of a mean, 7.2.2)
};

struct stage_result {
  long id = 0;
  std::size_t rows = 0;
  bool analysed = false;  ///< false: too few rows or no time span (see notes)
  double t_begin = std::numeric_limits<double>::quiet_NaN();
  double t_end = std::numeric_limits<double>::quiet_NaN();  ///< last row used (failure cut)
  double duration = std::numeric_limits<double>::quiet_NaN();  ///< T_k (or t_f) used
  double window = std::numeric_limits<double>::quiet_NaN();    ///< full width used
  double rate_min = std::numeric_limits<double>::quiet_NaN();
  double t_rate_min = std::numeric_limits<double>::quiet_NaN();
  double t_load = std::numeric_limits<double>::quiet_NaN();  ///< load on (absolute time)
  bool hold_from_stress = false;  ///< t_load from the stress column, not ramp_fraction
  double t_hold = std::numeric_limits<double>::quiet_NaN();  ///< hold start: t_load or settled
  bool hold_settled = false;      ///< t_hold is the first settled row (static_ratio)
  /// From t_hold to the end of the quasi-static part (a collapse's strain is not creep).
  double creep_strain = std::numeric_limits<double>::quiet_NaN();
  double stress = std::numeric_limits<double>::quiet_NaN();  ///< median from t_hold
  /// stress - the previous stage's (the first stage: - its first row's), set by analyse().
  double load_step = std::numeric_limits<double>::quiet_NaN();
  quasi_static_result quasi_static;  ///< theory §7.2.0 (whole stage when no column given)
  log_bins bins;                     ///< rates from bin_start x T_k to the part's end
  double binned_rate_min = std::numeric_limits<double>::quiet_NaN();  ///< ε̇_min
  double t_binned_rate_min = std::numeric_limits<double>::quiet_NaN();  ///< absolute time
  double log_creep_coefficient = std::numeric_limits<double>::quiet_NaN();  ///< dε/d ln t
  log_primary_result primary;  ///< theory §7.2.1, log bins
  secondary_result secondary;  ///< theory §7.2.1, linear view of the quasi-static part
  tertiary_result tertiary;    ///< theory §7.2.1, ditto, rise against ε̇_min
  coupling_result coupling;    ///< theory §7.2.1, log bins
  linear_criteria linear;      ///< the whole stage's linear view (informative)
  failure_result failure;
  crack_result cracks;
  std::vector<std::string> notes;
};

/// The first criteria's stress fit of ln(rate_min), rate_min the linear view's (informative:
/// theory §7.2.4 explains why it is no criterion of this model).
struct stress_dependence_result {
  bool evaluated = false;  ///< a stress column was given
  std::size_t stages_used = 0;
  std::vector<long> stage_ids;  ///< the stages in the fit
  double slope = std::numeric_limits<double>::quiet_NaN();  ///< d ln(rate_min) / d stress
  double intercept = std::numeric_limits<double>::quiet_NaN();
  double r2 = std::numeric_limits<double>::quiet_NaN();
  bool pass = false;  ///< >= stress_stages_min stages, slope > 0, R^2 >= stress_r2_min
  bool creep_strain_increasing = false;  ///< strictly increasing with stress (unfailed stages)
  std::vector<std::string> notes;
};

/// Theory §7.2.2 (i') and (ii') over the equal-step stages (stress_trends.hpp).
struct stress_trend_result {
  bool evaluated = false;       ///< a stress column was given
  double reference_step = std::numeric_limits<double>::quiet_NaN();  ///< [MPa] equal step
  std::vector<long> stage_ids;  ///< equal-step stages that held, by stress
  std::vector<double> stress;   ///< [MPa] their stresses
  std::vector<double> creep_per_step;  ///< [1/MPa] creep strain / load step
  std::vector<double> log_coefficient_per_step;  ///< [1/MPa] dε/d ln t / load step
  double creep_ratio = std::numeric_limits<double>::quiet_NaN();  ///< last / first
  bool creep_increasing = false;  ///< strictly, with stress
  bool creep_pass = false;        ///< (i'): increasing and creep_ratio >= creep_step_ratio_min
  double exponent = std::numeric_limits<double>::quiet_NaN();  ///< n of ln y = n ln sigma + c
  double intercept = std::numeric_limits<double>::quiet_NaN();
  double r2 = std::numeric_limits<double>::quiet_NaN();
  bool exponent_pass = false;     ///< (ii'): >= stress_stages_min holds, n >= exponent_min
  std::vector<std::string> notes;
};

struct analysis_result {
  std::vector<stage_result> stages;  ///< sorted by stage id
  stress_dependence_result stress;   ///< over every stage (stress_dependence() below)
  stress_trend_result trends;        ///< over every stage (stress_trends.hpp)
  analysis_options options;          ///< the thresholds used (requirements refit subsets)
  std::size_t rows_read = 0, rows_dropped = 0, malformed_rows = 0;
};

/// Analyses one stage given its rows (any order; sorted here). Empty optional vectors mean
/// the column was not given. Exposed for tests; analyse() calls it per stage.
struct stage_rows {
  long id = 0;
  std::vector<double> time, strain, failure_flag, cracks, stress, stress_target, unbalanced,
      kappa;
};
stage_result analyse_stage(const stage_rows& rows, const analysis_options& opt);

/// The rows in time order (stable); the optional columns follow their rows.
stage_rows sorted_by_time(const stage_rows& rows);

/// The history's rows grouped by stage, sorted by stage id (rows in file order).
std::vector<stage_rows> split_stages(const history& h);

/// The first time a stage's load is on: the first row whose stress is within
/// hold_tolerance x |target| of the target, the median of the target column (so a target
/// that follows the ramp gives the same time as one that holds the stage value). NaN when
/// hold_tolerance is 0, a column is missing, or the stress never comes within it.
double load_on_time(const stage_rows& s, double hold_tolerance);

/// The first time in [t_from, t_to] at which the stage is settled: the first row there whose
/// unbalanced-force ratio is at most static_ratio (PFC's equilibrium test on the mean ratio).
/// NaN when static_ratio is 0, the column is missing, or no row in the interval qualifies.
double settled_time(const stage_rows& s, double t_from, double t_to, double static_ratio);

/// The first criteria's stress dependence over the analysed stages whose ids are in `only`
/// (every stage when empty): the least-squares line of ln(rate_min) (the linear view's)
/// against stress, and whether creep strain increases with stress (unfailed stages).
stress_dependence_result stress_dependence(const std::vector<stage_result>& stages,
                                           const analysis_options& opt,
                                           const std::vector<long>& only = {});

/// Splits the history by stage, analyses each stage, sets the load steps, then the stress
/// fit and the trends across stages. Throws input_error for a kappa column without
/// kappa_floor.
analysis_result analyse(const history& h, const analysis_options& opt);

}  // namespace rptdem::tools
