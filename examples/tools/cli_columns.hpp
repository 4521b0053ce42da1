// cli_columns.hpp: the history-column and hold-start options shared by the tools' command
// lines (rptdem_creep_signature, rptdem_history_mean), so that both name them alike, and the
// check both make after parsing.
#pragma once

#include "creep_signature/history.hpp"

#include <CLI/CLI.hpp>

#include <cstddef>
#include <string>

namespace rptdem::tools {

/// --time and --strain (required), --stage (default "stage"), --failure-column, --cracks,
/// --stress, --stress-target, --unbalanced.
inline void add_column_options(CLI::App& app, column_names& cols) {
  cols.stage = "stage";
  app.add_option("--time", cols.time, "time column (any unit; rates are per that unit)")
      ->required();
  app.add_option("--strain", cols.strain, "strain column (dimensionless)")->required();
  app.add_option("--stage", cols.stage, "stage column (integer ids)")->capture_default_str();
  app.add_option("--failure-column", cols.failure_flag,
                 "failure flag column (non-zero = failed)");
  app.add_option("--cracks", cols.cracks, "cumulative crack count column");
  app.add_option("--stress", cols.stress, "stress column (stage stress)");
  app.add_option("--stress-target", cols.stress_target, "servo target column of the stress");
  app.add_option("--unbalanced", cols.unbalanced,
                 "unbalanced-force ratio column R_u (for --static-ratio)");
}

/// --hold-tolerance and --static-ratio: where a stage's hold starts, the checker's one
/// definition (creep_signature/analysis.hpp load_on_time(), settled_time()). `placed` says
/// what the tool places there, `otherwise` where without --hold-tolerance.
inline void add_hold_start_options(CLI::App& app, double& hold_tolerance, double& static_ratio,
                                   const std::string& placed, const std::string& otherwise) {
  app.add_option("--hold-tolerance", hold_tolerance,
                 placed + " at the first row with |stress - target| <= this x |target| (needs "
                 "--stress and --stress-target; 0: " + otherwise + ")")
      ->capture_default_str();
  app.add_option("--static-ratio", static_ratio,
                 "the hold starts later, at the first row from there with the --unbalanced "
                 "column <= this: settled under the load (0: at the load on)")
      ->capture_default_str();
}

/// A count option that refuses a value outside [lo, hi] as given, before it is converted:
/// CLI11 would otherwise turn "-1" into 2^64 - 1 for an unsigned target.
inline CLI::Option* add_count_option(CLI::App& app, const std::string& name, std::size_t& count,
                                     const std::string& description, std::size_t lo,
                                     std::size_t hi) {
  CLI::Validator range = CLI::Range(static_cast<long long>(lo), static_cast<long long>(hi));
  range.description("");
  return app.add_option(name, count, description + " [" + std::to_string(lo) + ", " +
                                         std::to_string(hi) + "]")
      ->check(range)
      ->capture_default_str();
}

/// The first option given an empty value ("--static-ratio ''"), as "--name", or "" if none.
/// CLI11 takes an empty string as "not set", so a script's missing value would otherwise
/// run silently on the default.
inline std::string option_with_empty_value(const CLI::App& app) {
  for (const CLI::Option* o : app.get_options())
    if (o->get_type_size_min() > 0)
      for (const auto& r : o->results())
        if (r.empty()) return o->get_name();
  return {};
}

}  // namespace rptdem::tools
