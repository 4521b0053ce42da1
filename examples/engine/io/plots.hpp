// io/plots.hpp: PNG figures from a CSV history through gnuplot (Debian gnuplot-nox; the
// pngcairo terminal if available, else png). Plotting is a convenience: it never throws and
// never aborts a run. If gnuplot is missing or fails, a one-line warning goes to stderr
// and no PNG is made; the CSV remains the result.
//
//     rptdem::io::plot_spec f;
//     f.csv = out.history_csv;  f.png = out.plots_dir / "strain_vs_time.png";
//     f.x_column = "t_dem_s";   f.x_label = "t_DEM [s]";
//     f.y = {{"axial_strain", "axial strain"}};  f.y_scale = 100; f.y_label = "strain [%]";
//     f.vlines = stage_start_times;              // stage marks
//     rptdem::io::plot_png(f);
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rptdem::io {

struct plot_series {
  std::string column{};  ///< CSV column name
  std::string label{};   ///< legend entry ("" = the column name)
};

struct plot_spec {
  std::filesystem::path csv{};   ///< input CSV (history.csv)
  std::filesystem::path png{};   ///< output PNG; the gnuplot script is kept beside it (.gp)
  std::string title{};           ///< "" = none
  std::string x_column{};        ///< CSV column on the x axis
  std::string x_label{};         ///< "" = the column name
  std::vector<plot_series> y{};  ///< one or more curves
  std::string y_label{};         ///< "" = none
  double x_scale = 1.0;          ///< plotted x = column * x_scale (e.g. 1/3600 for hours)
  double y_scale = 1.0;          ///< plotted y = column * y_scale (e.g. 100 for %, 1e-6 for MPa)
  bool log_y = false;            ///< logarithmic y axis (non-positive values are skipped)
  std::vector<double> vlines{};  ///< x positions (in column units, before x_scale) of dashed
                                 ///< vertical marks, e.g. creep-stage starts
  std::vector<std::string> vline_labels{};  ///< optional, one per vline (missing = unlabelled)
  bool points = false;           ///< draw points instead of lines
  int width = 1000;              ///< [px]
  int height = 650;              ///< [px]
};

struct plot_options {
  std::string gnuplot = "gnuplot";  ///< executable, looked up in PATH unless it has a '/'
  bool warn = true;                 ///< print the warning to stderr on failure
};

struct plot_result {
  bool ok = false;       ///< the PNG exists and is non-empty
  std::string message{};   ///< why not, when !ok (also the warning text)
};

/// Writes the gnuplot script `spec.png` with extension ".gp", runs gnuplot on it and checks
/// the PNG. Missing columns, an unreadable CSV, gnuplot not found or failing (its stderr is
/// kept in "<png>.log") give ok = false and a message; nothing throws.
plot_result plot_png(const plot_spec& spec, const plot_options& options = {}) noexcept;

/// True if `gnuplot` can be started and runs (`gnuplot --version` exits 0).
bool gnuplot_available(const std::string& gnuplot = "gnuplot") noexcept;

// The pieces plot_png is made of, for figures a column list cannot describe (overlays,
// specimen views: io/creep_plots.hpp, io/specimen_plot.hpp).

/// `s` as a gnuplot single-quoted string (a quote doubled, line breaks made spaces).
std::string gnuplot_quote(std::string_view s);
/// `s` as a gnuplot string expression that keeps its line breaks ('a'."\n".'b'), for titles.
std::string gnuplot_lines(std::string_view s);

/// The script's first lines: the pngcairo terminal if this gnuplot has it, else png, at
/// width x height pixels, `enhanced` text (sub/superscripts, t_{hold}) or plain, the
/// pngcairo font at font_size points.
std::string gnuplot_terminal(int width, int height, bool enhanced = false, int font_size = 11);

/// Writes `script` (a whole gnuplot program that sets its terminal and `set output` to `png`)
/// beside `png` with extension ".gp", runs gnuplot on it and checks the PNG, as plot_png
/// does: failures give ok = false, a message and the warning; nothing throws.
plot_result run_gnuplot(const std::string& script, const std::filesystem::path& png,
                        const plot_options& options = {}) noexcept;

}  // namespace rptdem::io
