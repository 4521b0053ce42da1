// rptdem_creep_signature: checks a history CSV for the creep-stage signatures of
// theory §7.2 and prints the verdict as JSON. Exit codes: 0 every --require met (or none
// given), 1 at least one not met, 2 bad usage or input. Documented in docs/creep_signature.md.
#include "cli_columns.hpp"
#include "tool_main.hpp"
#include "creep_signature/analysis.hpp"
#include "creep_signature/history.hpp"
#include "creep_signature/report.hpp"
#include "creep_signature/requirements.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace {

using namespace rptdem::tools;

std::string yes_no(bool b) { return b ? "yes" : "no"; }

void summary(std::ostream& os, const analysis_result& a,
             const std::vector<requirement_result>& reqs) {
  for (const auto& s : a.stages) {
    os << "stage " << s.id << " (" << s.rows << " rows)";
    if (!s.analysed) {
      os << ": not analysed" << (s.failure.failed ? ", failed" : "") << "\n";
      continue;
    }
    os << ": primary " << yes_no(s.primary.pass) << ", secondary " << yes_no(s.secondary.pass)
       << ", tertiary " << yes_no(s.tertiary.pass) << ", failure "
       << (s.failure.failed ? std::string("yes (") + to_string(s.failure.cause) + ")" : "no")
       << "\n";
  }
  for (const auto& r : reqs) os << (r.met ? "met:     " : "NOT MET: ") << r.req.spec << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Creep-stage signatures (primary, secondary, tertiary, failure) of a history "
               "CSV, after theory §7.2; verdict as JSON on stdout."};
  std::string file;
  column_names cols;
  bool single_stage = false, quiet = false;
  std::string output;
  std::vector<std::string> require;
  analysis_options opt;

  app.add_option("history", file, "history CSV (header line, comma-separated)")->required();
  add_column_options(app, cols);
  app.add_flag("--single-stage", single_stage, "no stage column: the history is stage 0");
  app.add_option("--failure-strain", opt.failure_strain, "strain that counts as failure");
  app.add_option("--require", require,
                 "SIGNATURE[:STAGES], e.g. primary:0-3 tertiary:4 failure:last no-failure:0-3 "
                 "stress-dependence (repeatable)");
  app.add_option("--output,-o", output, "also write the JSON verdict to this file");
  app.add_flag("--quiet,-q", quiet, "no summary on stderr");
  app.add_option("--window-fraction", opt.window_fraction, "smoothing window / T_k")
      ->capture_default_str();
  app.add_option("--monotone-tolerance", opt.monotone_tolerance,
                 "allowed counter-trend in monotone checks, fraction of the rate scale")
      ->capture_default_str();
  app.add_option("--divergence-factor", opt.divergence_factor,
                 "strain divergence: rate > this x stage minimum, still accelerating")
      ->capture_default_str();
  app.add_option("--ramp-fraction", opt.ramp_fraction, "loading ramp / T_k")
      ->capture_default_str();
  add_hold_start_options(app, opt.hold_tolerance, opt.static_ratio,
                         "the load is on", "after --ramp-fraction");
  add_count_option(app, "--min-rows", opt.min_rows, "fewer rows: stage not analysed", 3, max_count);

  return run_tool(app, argc, argv, "rptdem_creep_signature", [&] {
    if (single_stage) cols.stage.clear();
    opt.validate();
    std::vector<requirement> reqs;
    for (const auto& r : require) reqs.push_back(parse_requirement(r));
    const history h = make_history(read_csv_file(file), cols);
    const analysis_result a = analyse(h, opt);
    std::vector<requirement_result> results;
    for (const auto& r : reqs) results.push_back(check(r, a));
    const auto j = make_report({file, cols}, opt, a, results);
    std::cout << j.dump(2) << "\n";
    if (!output.empty()) {
      std::ofstream f(output);
      if (!f) throw input_error("cannot write '" + output + "'");
      f << j.dump(2) << "\n";
    }
    if (!quiet) summary(std::cerr, a, results);
    return j["verdict"] == "pass" ? 0 : 1;
  });
}
