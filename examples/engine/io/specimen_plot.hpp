// io/specimen_plot.hpp: a 2D specimen as a PNG without ParaView: grains as filled circles
// coloured by their displacement from a reference state, broken bonds as short segments
// across their contacts, and the two small CSVs gnuplot draws it from (kept beside the PNG).
//
//   <name>_grains.csv  id, x_m, y_m, radius_m, ux_m, uy_m, displacement_m   one row per grain
//   <name>_cracks.csv  x_m, y_m, half_dx_m, half_dy_m, mode, count, id1, id2, t_rpt_s
//                      one row per crack event (engine/contact_tally.hpp): the segment runs
//                      from (x, y) - half to (x, y) + half; mode 1 tension, 2 shear; count
//                      the bonded elements that broke in it (the counts sum to the run's
//                      broken bonds)
//
// engine/specimen_view.hpp fills the rows from a simulation. Like plot_png the figure never
// throws; the writers and the reader throw io_error.
#pragma once

#include "io/plots.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace rptdem::io {

struct specimen_grain {
  std::uint64_t id = 0;
  double x = 0.0, y = 0.0;    ///< centre [m]
  double r = 0.0;             ///< radius [m]
  double ux = 0.0, uy = 0.0;  ///< displacement from the reference state [m]
  double displacement() const;  ///< |u| [m]
};

struct specimen_crack {
  double x = 0.0, y = 0.0;            ///< segment centre [m]
  double half_dx = 0.0, half_dy = 0.0;  ///< half the segment [m]
  int mode = 0;                       ///< 1 tension, 2 shear
  int count = 0;                      ///< bonded elements broken in the event
  std::uint64_t id1 = 0, id2 = 0;     ///< the grains' ids
  double t_rpt = 0.0;                 ///< when [s of RPT time]
};

/// The two files of a specimen snapshot called `name` in `dir` (dir/name_grains.csv, ...).
struct specimen_files {
  std::filesystem::path grains, cracks, png;
  specimen_files(const std::filesystem::path& dir, const std::string& name);
};

void write_specimen_grains(const std::filesystem::path& file, const std::vector<specimen_grain>& g);
void write_specimen_cracks(const std::filesystem::path& file, const std::vector<specimen_crack>& c);
/// Reads a grains file back (the reference state of a restarted run), bit for bit.
std::vector<specimen_grain> read_specimen_grains(const std::filesystem::path& file);

struct specimen_figure {
  std::string title{};  ///< gnuplot enhanced text; say what the colour's reference is
  std::string colour_label = "displacement |u| [µm]";  ///< the colour bar
  int width = 760;      ///< [px]
  int height = 1100;    ///< [px]
};

/// Draws files.grains and files.cracks into files.png (axes in mm, displacement in µm,
/// `set size ratio -1`: the specimen undistorted). Never throws.
plot_result plot_specimen(const specimen_files& files, const specimen_figure& fig,
                          const plot_options& options = {}) noexcept;

}  // namespace rptdem::io
