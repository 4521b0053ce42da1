// The creep-hold overlays: data files and gnuplot scripts (see io/creep_plots.hpp).
#include "io/creep_plots.hpp"

#include "io/files.hpp"
#include "io/history.hpp"

#include "creep_signature/smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

namespace rptdem::io {

namespace fs = std::filesystem;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double strain_scale = 1e3;  // the strain figures plot in 10^-3

// Okabe-Ito colours (distinguishable with colour-blindness), in stage order.
const char* colour(std::size_t k) {
  static const char* c[] = {"#0072B2", "#E69F00", "#009E73", "#D55E00",
                            "#CC79A7", "#56B4E9", "#000000", "#F0E442"};
  return c[k % (sizeof c / sizeof c[0])];
}

std::string num(double v, int digits = 3) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

fs::path strain_csv(const creep_figure_spec& s) { return s.dir / "creep_strain_holds.csv"; }
fs::path rate_csv(const creep_figure_spec& s) { return s.dir / "creep_rate_holds.csv"; }

// The lines every figure starts with, up to its axes.
std::string preamble(const creep_figure_spec& s, const fs::path& png, const std::string& what) {
  std::string g = "set encoding utf8\n" + gnuplot_terminal(s.width, s.height, true, 14);
  g += "set output " + gnuplot_quote(png.string()) + "\n";
  g += "set datafile separator comma\n";
  g += "set title " + gnuplot_lines(s.title.empty() ? what : s.title + "\n" + what) + "\n";
  g += "set xlabel " + gnuplot_quote(s.time_label + ", t − t_{hold} [" + s.time_unit + "]") + "\n";
  // Below the graph, never over a curve; the grid light, behind the data.
  g += "set key bmargin center horizontal Left reverse maxrows 3 samplen 4 spacing 1.3 width 2\n";
  g += "set grid xtics ytics mxtics mytics linecolor rgb 'gray85', linecolor rgb 'gray93'\n";
  g += "set border linewidth 1.2\nset tics out\n";
  return g;
}

// A frame that says so, for a figure with nothing to draw (gnuplot refuses an empty plot).
std::string nothing_to_draw() {
  return "unset logscale\nset xrange [0:1]\nset yrange [0:1]\n"
         "set label 'no hold to draw' at graph 0.5, 0.5 center\nplot -1 notitle\n";
}

// `using` of column `col` of stage k's rows (the others undefined), times `scale`.
std::string of_stage(const hold_curve& h, int col, double scale = 1.0) {
  return "using 2:(column(1) == " + std::to_string(h.stage) + " ? column(" + std::to_string(col) +
         ")" + (scale == 1.0 ? "" : " * " + format_double(scale)) + " : NaN)";
}

// Linear or log time: the creep strain of every hold, a cross at each failed hold's end.
std::string strain_script(const std::vector<hold_curve>& holds, const creep_figure_spec& s,
                          const fs::path& png, bool log_time) {
  std::string g = preamble(s, png, log_time ? "creep strain of each hold, log time"
                                            : "creep strain of each hold");
  g += "set ylabel " + gnuplot_quote(s.strain_label + ", ε − ε(t_{hold}) [10^{−3}]") + "\n";
  double t_first = inf, t_last = 0.0;
  for (const auto& h : holds) {
    if (h.t.empty()) continue;
    t_last = std::max(t_last, h.t.back());
    for (double t : h.t)
      if (t > 0.0) {
        t_first = std::min(t_first, t);
        break;
      }
  }
  if (log_time) {
    // From the first sample after a hold start, not from 0.
    g += "set logscale x\nset format x '10^{%L}'\n";
    if (std::isfinite(t_first) && t_last > t_first)
      g += "set xrange [" + format_double(0.8 * t_first) + ":" + format_double(1.25 * t_last) + "]\n";
  } else if (t_last > 0.0) {
    g += "set xrange [0:" + format_double(t_last) + "]\n";
  }
  std::string plots;
  for (std::size_t k = 0; k < holds.size(); ++k) {
    const auto& h = holds[k];
    if (h.t.empty()) continue;
    if (h.failed)
      g += "set label " + std::to_string(k + 1) + " '' at " + format_double(h.t.back()) + "," +
           format_double(h.creep_strain.back() * strain_scale) + " point pointtype 2 pointsize 2.5" +
           " linewidth 2 linecolor rgb '" + colour(k) + "' front\n";
    plots += std::string(plots.empty() ? "plot " : ", \\\n     ") +
             gnuplot_quote(strain_csv(s).string()) + " skip 1 " + of_stage(h, 3, strain_scale) +
             " with lines linewidth 2.5 linecolor rgb '" + colour(k) + "' title " +
             gnuplot_quote(h.label + (h.failed ? " (× " + h.end_note + ")" : ""));
  }
  if (plots.empty()) return g + nothing_to_draw();
  return g + plots + "\n";
}

std::string rate_legend(const hold_curve& h) {
  return h.label + (h.fit_bins > 0 ? ":  p = " + num(h.exponent) : ":  p not fitted");
}

// Log-log: the binned rates of every hold, points joined, and its fitted line dashed.
std::string rate_script(const std::vector<hold_curve>& holds, const creep_figure_spec& s,
                        const fs::path& png) {
  std::string g = preamble(s, png, "strain rate of each hold (log bins), rate ∝ t^{−p}");
  g += "set ylabel " + gnuplot_quote(s.rate_label + ", dε/dt [" + s.time_unit + "^{−1}]") + "\n";
  g += "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\n";
  double t_first = inf, t_last = 0.0;
  for (const auto& h : holds)
    for (double t : h.rate_t) {
      t_first = std::min(t_first, t);
      t_last = std::max(t_last, t);
    }
  if (std::isfinite(t_first) && t_last > t_first)
    g += "set xrange [" + format_double(0.7 * t_first) + ":" + format_double(1.4 * t_last) + "]\n";
  std::string plots;
  for (std::size_t k = 0; k < holds.size(); ++k) {
    const auto& h = holds[k];
    if (h.rate_t.empty()) continue;
    const std::string csv = gnuplot_quote(rate_csv(s).string()), lc = std::string(" linecolor rgb '") + colour(k) + "'";
    plots += std::string(plots.empty() ? "plot " : ", \\\n     ") + csv + " skip 1 " + of_stage(h, 3) +
             " with linespoints pointtype 7 pointsize 1.1 linewidth 1.5" + lc + " title " +
             gnuplot_quote(rate_legend(h));
    if (h.fit_bins > 0)
      plots += ", \\\n     " + csv + " skip 1 " + of_stage(h, 4) +
               " with lines dashtype 2 linewidth 2.5" + lc + " notitle";
  }
  if (plots.empty()) return g + nothing_to_draw();
  return g + plots + ", \\\n     NaN with lines dashtype 2 linewidth 2.5 linecolor rgb 'gray40' " +
         "title 'least squares of ln dε/dt on ln t, bins to 0.5 T_k'\n";
}

}  // namespace

void set_creep_curve(hold_curve& h, const std::vector<double>& time,
                     const std::vector<double>& strain, double t_hold, double t_end) {
  h.t.clear();
  h.creep_strain.clear();
  if (time.empty() || time.size() != strain.size() || !(t_end > t_hold)) return;
  const double e0 = tools::interpolate_linear(time, strain, t_hold);
  h.t.push_back(0.0);
  h.creep_strain.push_back(0.0);
  for (std::size_t i = 0; i < time.size(); ++i)
    if (time[i] > t_hold && time[i] < t_end && std::isfinite(strain[i])) {
      h.t.push_back(time[i] - t_hold);
      h.creep_strain.push_back(strain[i] - e0);
    }
  h.t.push_back(t_end - t_hold);
  h.creep_strain.push_back(tools::interpolate_linear(time, strain, t_end) - e0);
}

void set_rate_curve(hold_curve& h, const tools::stage_result& s) {
  h.rate_t = s.bins.t;
  h.rate = s.bins.rate;
  const bool fitted = std::isfinite(s.primary.exponent) && std::isfinite(s.primary.exponent_intercept);
  h.exponent = fitted ? s.primary.exponent : nan;
  h.intercept = fitted ? s.primary.exponent_intercept : nan;
  h.fit_bins = fitted ? std::min(s.primary.bins, s.bins.size()) : 0;
}

double fitted_rate(const hold_curve& h, double t) {
  if (h.fit_bins == 0 || !(t > 0.0)) return nan;
  return std::exp(h.intercept - h.exponent * std::log(t));
}

void write_creep_figure_data(const std::vector<hold_curve>& holds, const creep_figure_spec& spec) {
  const std::string u = spec.time_unit;
  history_writer strain(strain_csv(spec), {"stage", "t_since_hold_" + u, "creep_strain"});
  history_writer rate(rate_csv(spec), {"stage", "t_since_hold_" + u, "strain_rate_per_" + u,
                                       "fit_strain_rate_per_" + u});
  history_writer fits(spec.dir / "creep_rate_fits.csv",
                      {"stage", "exponent", "intercept", "fit_t_from_" + u, "fit_t_to_" + u, "fit_bins"});
  for (const auto& h : holds) {
    const auto id = static_cast<double>(h.stage);
    for (std::size_t i = 0; i < h.t.size(); ++i) strain.row({id, h.t[i], h.creep_strain[i]});
    for (std::size_t j = 0; j < h.rate_t.size(); ++j)
      rate.row({id, h.rate_t[j], h.rate[j], j < h.fit_bins ? fitted_rate(h, h.rate_t[j]) : nan});
    const bool fit = h.fit_bins > 0;
    fits.row({id, h.exponent, h.intercept, fit ? h.rate_t.front() : nan,
              fit ? h.rate_t[h.fit_bins - 1] : nan, static_cast<double>(h.fit_bins)});
  }
}

std::vector<plot_result> write_creep_figures(const std::vector<hold_curve>& holds,
                                             const creep_figure_spec& spec,
                                             const plot_options& options) noexcept {
  const fs::path pngs[] = {spec.dir / "creep_strain_holds.png",
                           spec.dir / "creep_strain_holds_log.png", spec.dir / "creep_rate_holds.png"};
  try {
    write_creep_figure_data(holds, spec);
  } catch (const std::exception& e) {
    if (options.warn) std::fprintf(stderr, "rptdem: warning: no creep figures: %s\n", e.what());
    return std::vector<plot_result>(3, {false, e.what()});
  }
  std::vector<plot_result> r;
  try {
    r.push_back(run_gnuplot(strain_script(holds, spec, pngs[0], false), pngs[0], options));
    r.push_back(run_gnuplot(strain_script(holds, spec, pngs[1], true), pngs[1], options));
    r.push_back(run_gnuplot(rate_script(holds, spec, pngs[2]), pngs[2], options));
  } catch (const std::exception& e) {  // building a script ran out of memory
    r.resize(3, {false, e.what()});
  }
  return r;
}

}  // namespace rptdem::io
