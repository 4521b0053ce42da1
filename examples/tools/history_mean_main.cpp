// rptdem_history_mean: the stage-wise mean of several realisations' history CSVs, written as
// a history the creep-signature checker reads (creep_signature/ensemble.hpp,
// docs/creep_signature.md "Ensemble mean"). Exit codes: 0 written, 2 bad usage or input.
#include "cli_columns.hpp"
#include "tool_main.hpp"
#include "creep_signature/ensemble.hpp"
#include "creep_signature/history.hpp"

#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>

int main(int argc, char** argv) {
  using namespace rptdem::tools;
  CLI::App app{"Stage-wise mean of several history CSVs of the same protocol (realisations), "
               "each stage aligned where its load comes on (or where it settles under it); "
               "output is a history CSV."};
  std::vector<std::string> files;
  column_names cols;
  ensemble_options opt;
  std::string output;
  app.add_option("histories", files, "history CSVs (two or more)")->required();
  add_column_options(app, cols);
  add_hold_start_options(app, opt.hold_tolerance, opt.static_ratio,
                         "each run's stage is aligned where its load is on:", "at the stage's first row");
  add_count_option(app, "--points", opt.uniform_points,
                   "grid points per stage, evenly spaced in time", 2, max_grid_points);
  add_count_option(app, "--log-points", opt.geometric_points,
                   "further grid points per stage, evenly spaced in log time", 0, max_grid_points);
  app.add_option("--output,-o", output, "output CSV (default: stdout)");
  return run_tool(app, argc, argv, "rptdem_history_mean", [&] {
    std::vector<history> runs;
    for (const auto& f : files) runs.push_back(make_history(read_csv_file(f), cols));
    const ensemble_result m = ensemble_mean(runs, opt);
    if (m.stages.empty()) throw input_error("no stage is common to all histories and unfailed");
    for (const auto& n : m.notes) std::cerr << "rptdem_history_mean: " << n << "\n";
    if (output.empty()) {
      write_ensemble_csv(std::cout, m, cols, files);
    } else {
      std::ofstream f(output);
      if (!f) throw input_error("cannot write '" + output + "'");
      write_ensemble_csv(f, m, cols, files);
    }
    return 0;
  });
}
