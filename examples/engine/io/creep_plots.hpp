// io/creep_plots.hpp: the figures of a multistage creep test a rock-mechanics reader looks at
// first, every hold overlaid on one clock, the time since its settled start t_hold:
//   creep_strain_holds.png      creep strain against time, linear time
//   creep_strain_holds_log.png  the same against log time
//   creep_rate_holds.png        strain rate against time, log-log, with the decay exponent p
//                               of rate ~ t^-p in the legend
// and their data beside them (creep_strain_holds.csv, creep_rate_holds.csv,
// creep_rate_fits.csv), which gnuplot plots and a reader can re-plot.
//
// The rates and p are the creep-signature checker's (theory §7.2 conventions,
// creep_signature/log_bins.hpp): the log-binned rates of the hold's quasi-static part and the
// least-squares line of ln rate on ln t over its primary bins (up to 0.5 T_k), so the legend's
// p is the checker's, bit for bit. A case fills one hold_curve per hold (set_creep_curve from
// its own creep-strain definition, set_rate_curve from the checker's stage result) and calls
// write_creep_figures. Figures never throw: like plot_png, a failure is a warning.
//
//     rptdem::io::hold_curve h{.stage = 0, .label = "0.7 σ_{peak}"};
//     rptdem::io::set_creep_curve(h, t_lab_h, axial_strain, t_hold, t_end);
//     rptdem::io::set_rate_curve(h, verdict.stages[0]);
//     rptdem::io::write_creep_figures({h}, {.dir = out.plots_dir});
#pragma once

#include "io/plots.hpp"

#include "creep_signature/analysis.hpp"

#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace rptdem::io {

/// One hold of a creep test as the overlays draw it. Times are in the unit of the case's
/// time column (creep_figure_spec::time_unit), rates per that unit.
struct hold_curve {
  long stage = 0;         ///< stage id (the history's stage column)
  std::string label{};    ///< legend entry, gnuplot enhanced text (e.g. "0.7 σ_{peak}")
  bool failed = false;    ///< the hold ended in failure: its creep curve ends there, marked
  std::string end_note = "failure";  ///< what the mark of a failed hold's end is (legend)
  std::vector<double> t{};             ///< [time] since t_hold, from 0
  std::vector<double> creep_strain{};  ///< [-] strain - strain(t_hold), from 0
  std::vector<double> rate_t{};        ///< [time] the checker's log-bin centres since its t_hold
  std::vector<double> rate{};          ///< [1/time] binned strain rate (may be <= 0)
  double exponent = std::numeric_limits<double>::quiet_NaN();   ///< p; NaN: not fitted
  double intercept = std::numeric_limits<double>::quiet_NaN();  ///< c of ln rate = -p ln t + c
  std::size_t fit_bins = 0;  ///< the first fit_bins bins are the fit's (0: no fit)
};

/// The creep strain of one hold from its rows (`time` non-decreasing, `strain` the same
/// size): strain(t) - strain(t_hold) for t in [t_hold, t_end], as time since t_hold. The rows
/// strictly inside are kept; the two ends are the piecewise-linear interpolant of the rows
/// (as summaries and the checker measure creep strain), so the last value is the hold's
/// creep strain. Empty when !(t_end > t_hold) or there are no rows.
void set_creep_curve(hold_curve& h, const std::vector<double>& time,
                     const std::vector<double>& strain, double t_hold, double t_end);

/// The checker's log-binned rates of stage `s` and, when it fitted one (s.primary.exponent
/// finite), its power law: p, c and the bins of the fit.
void set_rate_curve(hold_curve& h, const tools::stage_result& s);

/// The fitted rate exp(c) t^-p at t; NaN without a fit.
double fitted_rate(const hold_curve& h, double t);

/// What the figures say around the curves.
struct creep_figure_spec {
  std::filesystem::path dir{};        ///< folder of the PNGs and their CSVs (DIR/plots)
  std::string time_unit = "h";        ///< the time column's unit: column names and labels
  std::string time_label = "lab time since the hold start";  ///< x axis, before the unit
  std::string strain_label = "axial creep strain";           ///< y axis of the strain figures
  std::string rate_label = "axial strain rate";              ///< y axis of the rate figure
  std::string title{};                ///< a first title line (the case and run); "" = none
  int width = 1200;                   ///< [px]
  int height = 850;                   ///< [px]
};

/// The figures' data: one row per point, long format, `stage` first:
///   creep_strain_holds.csv  stage, t_since_hold_<unit>, creep_strain
///   creep_rate_holds.csv    stage, t_since_hold_<unit>, strain_rate_per_<unit>,
///                           fit_strain_rate_per_<unit> (the fitted line at the fit's bins,
///                           nan elsewhere)
///   creep_rate_fits.csv     stage, exponent, intercept, fit_t_from_<unit>, fit_t_to_<unit>,
///                           fit_bins (one row per hold; nan where not fitted)
/// Throws io_error as history_writer does.
void write_creep_figure_data(const std::vector<hold_curve>& holds, const creep_figure_spec& spec);

/// The data above, then the three PNGs (results in file order: linear, log, rate). Never
/// throws: a file that cannot be written or a gnuplot failure is a warning and ok = false.
std::vector<plot_result> write_creep_figures(const std::vector<hold_curve>& holds,
                                             const creep_figure_spec& spec,
                                             const plot_options& options = {}) noexcept;

}  // namespace rptdem::io
