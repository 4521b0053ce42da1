// io/output.hpp: the layout of an output directory (`--out DIR`), the contract the case
// programs, plots and reviewers rely on:
//
//     DIR/history.csv      CSV history (history.hpp)
//     DIR/summary.json     scalar results (summary.hpp)
//     DIR/config.toml      the fully resolved configuration (config::to_toml)
//     DIR/vtk/*.vtp        snapshots, DIR/vtk/*.pvd time series for ParaView (vtk.hpp)
//     DIR/plots/*.png      figures (plots.hpp; absent when gnuplot is missing)
//     DIR/restart.ckpt     latest checkpoint (checkpoint.hpp), if the host writes one
#pragma once

#include <filesystem>

namespace rptdem::io {

struct output_layout {
  /// Creates DIR, DIR/vtk and DIR/plots (io_error if impossible) and fills in the paths.
  explicit output_layout(const std::filesystem::path& dir);

  std::filesystem::path root;
  std::filesystem::path history_csv;
  std::filesystem::path summary_json;
  std::filesystem::path config_toml;
  std::filesystem::path vtk_dir;
  std::filesystem::path plots_dir;
  std::filesystem::path checkpoint;
};

}  // namespace rptdem::io
