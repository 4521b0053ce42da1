// The specimen view: its two CSVs and its gnuplot script (see io/specimen_plot.hpp).
#include "io/specimen_plot.hpp"

#include "io/errors.hpp"
#include "io/history.hpp"

#include <cmath>

namespace rptdem::io {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> grain_columns{"id",   "x_m",  "y_m",           "radius_m",
                                             "ux_m", "uy_m", "displacement_m"};

// Plot lengths in mm, displacements in µm.
std::string script(const specimen_files& f, const specimen_figure& fig) {
  const std::string grains = gnuplot_quote(f.grains.string()), cracks = gnuplot_quote(f.cracks.string());
  std::string g = "set encoding utf8\n" + gnuplot_terminal(fig.width, fig.height, true, 13);
  g += "set output " + gnuplot_quote(f.png.string()) + "\n";
  g += "set datafile separator comma\n";
  if (!fig.title.empty()) g += "set title " + gnuplot_lines(fig.title) + "\n";
  g += "set size ratio -1\n";  // 1 mm across = 1 mm up: the specimen undistorted
  // The axes end at the outermost grains' edges.
  g += "stats " + grains + " skip 1 using (($2-$4)*1e3):(($3-$4)*1e3) name 'LO' nooutput\n";
  g += "stats " + grains + " skip 1 using (($2+$4)*1e3):(($3+$4)*1e3) name 'HI' nooutput\n";
  g += "set xrange [LO_min_x:HI_max_x]\nset yrange [LO_min_y:HI_max_y]\n";
  g += "set xlabel 'x [mm]'\nset ylabel 'y [mm]'\nset tics out\nset border linewidth 1.2\n";
  g += "set cblabel " + gnuplot_quote(fig.colour_label) + "\n";
  // A light-to-dark sequential scale (small displacements pale), so the cracks drawn over
  // it stay visible everywhere.
  g += "set palette defined (0 '#f7fbff', 0.25 '#c6dbef', 0.5 '#6baed6', 0.75 '#2171b5', "
       "1 '#08306b')\n";
  g += "set style fill solid 1.0 noborder\n";
  g += "set key bmargin center horizontal\nset bmargin 5.5\n";
  g += "plot " + grains + " skip 1 using ($2*1e3):($3*1e3):($4*1e3):($7*1e6) with circles " +
       "linecolor palette notitle, \\\n";
  // Cracks: (centre - half) to (centre + half); tension red, shear black.
  const auto seg = [&](int mode, const char* colour, const char* title) {
    return "     " + cracks + " skip 1 using (($1-$3)*1e3):(($2-$4)*1e3):($3*2e3):(column(5) == " +
           std::to_string(mode) + " ? $4*2e3 : NaN) with vectors nohead linewidth 1.6 " +
           "linecolor rgb '" + colour + "' title '" + title + "'";
  };
  g += seg(1, "#d7191c", "broken bond, tension") + ", \\\n" + seg(2, "#111111", "broken bond, shear") + "\n";
  return g;
}

}  // namespace

double specimen_grain::displacement() const { return std::hypot(ux, uy); }

specimen_files::specimen_files(const fs::path& dir, const std::string& name)
    : grains(dir / (name + "_grains.csv")),
      cracks(dir / (name + "_cracks.csv")),
      png(dir / (name + ".png")) {}

void write_specimen_grains(const fs::path& file, const std::vector<specimen_grain>& g) {
  history_writer w(file, grain_columns);
  for (const auto& p : g)
    w.row({static_cast<double>(p.id), p.x, p.y, p.r, p.ux, p.uy, p.displacement()});
}

void write_specimen_cracks(const fs::path& file, const std::vector<specimen_crack>& c) {
  history_writer w(file, {"x_m", "y_m", "half_dx_m", "half_dy_m", "mode", "count", "id1", "id2",
                          "t_rpt_s"});
  for (const auto& k : c)
    w.row({k.x, k.y, k.half_dx, k.half_dy, static_cast<double>(k.mode),
           static_cast<double>(k.count), static_cast<double>(k.id1), static_cast<double>(k.id2),
           k.t_rpt});
}

std::vector<specimen_grain> read_specimen_grains(const fs::path& file) {
  const history_table t = read_history(file);
  if (t.columns != grain_columns)
    throw io_error("rptdem specimen: '" + file.string() + "' is not a grains file (its header " +
                   "is not id,x_m,y_m,radius_m,ux_m,uy_m,displacement_m)");
  std::vector<specimen_grain> g;
  g.reserve(t.rows.size());
  for (const auto& r : t.rows)
    g.push_back({static_cast<std::uint64_t>(r[0]), r[1], r[2], r[3], r[4], r[5]});
  return g;
}

plot_result plot_specimen(const specimen_files& files, const specimen_figure& fig,
                          const plot_options& options) noexcept {
  std::string text;
  try {
    text = script(files, fig);
  } catch (const std::exception& e) {
    return {false, e.what()};
  }
  return run_gnuplot(text, files.png, options);
}

}  // namespace rptdem::io
