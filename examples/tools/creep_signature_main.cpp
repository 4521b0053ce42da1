// rptdem_creep_signature: checks a history CSV for the creep-stage signatures of
// theory §7.2 and prints the verdict as JSON (or, with --table, as a short table); with
// --tally, counts several runs' JSON verdicts instead. Exit codes: 0 every --require met (or
// none given), 1 at least one not met, 2 bad usage or input. Documented in
// docs/creep_signature.md.
#include "cli_columns.hpp"
#include "tool_main.hpp"
#include "creep_signature/analysis.hpp"
#include "creep_signature/history.hpp"
#include "creep_signature/report.hpp"
#include "creep_signature/requirements.hpp"
#include "creep_signature/table.hpp"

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

// --tally: every requirement of the verdicts `files`, met in at least min_met of them.
int run_tally(const std::vector<std::string>& files, std::size_t min_met) {
  std::vector<nlohmann::json> verdicts;
  for (const auto& f : files) {
    std::ifstream in(f);
    if (!in) throw input_error("cannot open verdict file '" + f + "'");
    try {
      verdicts.push_back(nlohmann::json::parse(in));
    } catch (const nlohmann::json::exception& e) {
      throw input_error("'" + f + "' is not a JSON verdict: " + e.what());
    }
  }
  const std::size_t n = verdicts.size();
  if (min_met == 0) min_met = (4 * n + 4) / 5;  // theory §7.2.2: 4 of 5
  if (min_met > n)
    throw input_error("--min-met " + std::to_string(min_met) + " exceeds the " +
                      std::to_string(n) + " verdicts given");
  return write_tally(std::cout, tally(verdicts, files), n, min_met) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Creep-stage signatures (primary, secondary, tertiary, failure) of a history "
               "CSV, after theory §7.2; verdict as JSON (or --table) on stdout. --tally counts "
               "several runs' verdicts."};
  std::vector<std::string> inputs;
  column_names cols;
  bool single_stage = false, quiet = false, table = false, tally_mode = false;
  std::size_t min_met = 0;
  std::string output;
  std::vector<std::string> require;
  analysis_options opt;

  app.add_option("history", inputs,
                 "history CSV (header line, comma-separated); with --tally, verdict JSON files")
      ->required();
  add_column_options(app, cols);
  // --tally reads verdicts, not a history: the columns are checked in the body.
  for (const char* name : {"--time", "--strain"}) app.get_option(name)->required(false);
  app.add_option("--kappa", cols.kappa,
                 "kappa column: rows at --kappa-floor are not quasi-static (theory §7.2.0)");
  app.add_option("--kappa-floor", opt.kappa_floor,
                 "the run's lowest allowed kappa (needed with --kappa)");
  app.add_option("--quasi-static-ratio", opt.quasi_static_ratio,
                 "rows with the --unbalanced column above this are not quasi-static")
      ->capture_default_str();
  app.add_option("--stress-per-mpa", opt.stress_per_mpa,
                 "1 MPa in the stress column's unit (1e6 for Pa): trends per MPa of load step")
      ->capture_default_str();
  app.add_option("--bins-per-decade", opt.bins_per_decade, "log bins per decade (>= 5)")
      ->capture_default_str();
  app.add_flag("--table", table, "print the verdict as a table on stdout instead of JSON");
  app.add_flag("--tally", tally_mode,
               "the inputs are verdicts (-o files): count each requirement over them");
  app.add_option("--min-met", min_met,
                 "with --tally: runs in which each requirement must be met (default 4 of 5)");
  app.add_flag("--single-stage", single_stage, "no stage column: the history is stage 0");
  app.add_option("--failure-strain", opt.failure_strain, "strain that counts as failure");
  app.add_option("--require", require,
                 "SIGNATURE[:STAGES], e.g. primary:0-3 tertiary:4 failure:last no-failure:0-3 "
                 "stress-exponent:1-3 (repeatable)");
  app.add_option("--output,-o", output, "also write the JSON verdict to this file");
  app.add_flag("--quiet,-q", quiet, "no summary on stderr");
  app.add_option("--window-fraction", opt.window_fraction,
                 "smoothing window of the linear-time views / their span")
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
    if (tally_mode) return run_tally(inputs, min_met);
    if (inputs.size() != 1)
      throw input_error("one history CSV expected, " + std::to_string(inputs.size()) +
                        " given (several verdicts are counted with --tally)");
    const std::string& file = inputs.front();
    for (const auto* col : {&cols.time, &cols.strain})
      if (col->empty())
        throw input_error(std::string(col == &cols.time ? "--time" : "--strain") +
                          " is required (the history's column)");
    if (!cols.kappa.empty() && std::isnan(opt.kappa_floor))
      throw input_error("--kappa " + cols.kappa + " needs --kappa-floor, the run's lowest "
                        "allowed kappa (the UCMCT's kappa.hold_min)");
    if (single_stage) cols.stage.clear();
    opt.validate();
    std::vector<requirement> reqs;
    for (const auto& r : require) reqs.push_back(parse_requirement(r));
    const history h = make_history(read_csv_file(file), cols);
    const analysis_result a = analyse(h, opt);
    std::vector<requirement_result> results;
    for (const auto& r : reqs) results.push_back(check(r, a));
    const auto j = make_report({file, cols}, opt, a, results);
    if (table) {
      write_table(std::cout, a, results);
    } else {
      std::cout << j.dump(2) << "\n";
    }
    if (!output.empty()) {
      std::ofstream f(output);
      if (!f) throw input_error("cannot write '" + output + "'");
      f << j.dump(2) << "\n";
    }
    if (!quiet) summary(std::cerr, a, results);
    return j["verdict"] == "pass" ? 0 : 1;
  });
}
