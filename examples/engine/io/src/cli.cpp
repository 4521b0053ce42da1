// The shared command line, parsed with CLI11; messages are returned, never printed.
#include "io/cli.hpp"

#include <omp.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace rptdem::io {

namespace {

// The layers as --help states them: the config file is --config FILE, else the built-in one.
std::string layers_footer(const cli_info& info) {
  const bool builtin = !info.builtin.name.empty();
  std::string text = "Configuration layers, later winning: schema defaults < --preset < ";
  if (builtin)
    text += "config file < --set.\nThe config file is --config FILE, else the built-in " +
            std::string(info.builtin.name) + " (--config replaces it).\n";
  else
    text += "--config file < --set.\n";
  return text +
         "--preset NAME takes the config file's [preset.NAME] table, else the program's own\n"
         "preset of that name; --list-presets lists them.\n"
         "Values given to --set are TOML: --set sample.width=0.05 --set stages.ratio=[0.5,0.6]\n"
         "--set case.name=slate (an unquoted word is accepted for string keys).";
}

// --progress-interval: a positive, finite number of seconds.
std::string check_interval(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) return "'" + s + "' is not a number of seconds";
  if (!std::isfinite(v) || v <= 0.0)
    return s + " s is invalid: must be a positive number of seconds";
  return {};
}

}  // namespace

cli_result parse_cli(int argc, const char* const* argv, const cli_info& info) {
  cli_result r;
  cli_options& o = r.options;
  o.out_dir = info.default_out;
  std::string config_file, out_dir = info.default_out.string(), restart;
  bool list_keys = false, list_presets_flag = false;

  CLI::App app{info.description, info.program};
  app.footer(layers_footer(info));
  app.get_formatter()->column_width(34);  // room for "--progress-interval SECONDS=10"
  // Validators with an empty description, so --help shows "FILE", not "FILE:FILE".
  CLI::Validator existing_file = CLI::ExistingFile;
  existing_file.description("");
  CLI::Validator thread_count = CLI::Range(1, 4096);
  thread_count.description("");
  app.add_option("--config", config_file, "TOML configuration file")
      ->check(existing_file)
      ->type_name("FILE");
  app.add_option("--preset", o.preset, "named preset: [preset.NAME] in the config file or built in")
      ->type_name("NAME");
  const CLI::Validator key_value(
      [](std::string& s) -> std::string {
        const auto eq = s.find('=');
        if (eq == std::string::npos) return "'" + s + "' is not key=value";
        if (s.find_first_not_of(" \t") == eq) return "'" + s + "' has an empty key";
        return {};
      },
      "");
  app.add_option("--set", o.overrides, "override one config key (repeatable), value in TOML")
      ->allow_extra_args(false)
      ->check(key_value)
      ->type_name("KEY=VALUE");
  app.add_option("--out", out_dir, "output directory")->type_name("DIR")->capture_default_str();
  app.add_option("--restart", restart, "resume from this checkpoint")
      ->check(existing_file)
      ->type_name("FILE");
  app.add_option("--threads", o.threads, "number of OpenMP threads (default: the runtime's)")
      ->check(thread_count)
      ->type_name("N");
  app.add_flag("--quiet,-q", o.quiet, "no progress line");
  app.add_option("--progress-interval", o.progress_interval_s,
                 "seconds between progress lines when stderr is not a terminal (a log, a pipe)")
      ->check(CLI::Validator(check_interval, ""))
      ->type_name("SECONDS")
      ->capture_default_str();
  app.add_flag("--force", o.force,
               "replace the run that --out holds (it is moved to DIR.previous); with --restart, "
               "continue a finished run");
  if (info.keys) {
    app.add_flag("--keys", list_keys, "list the configuration keys and presets, then exit");
    app.add_flag("--list-presets", list_presets_flag, "list the presets, one line each, then exit");
  }

  std::ostringstream out, err;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    r.should_exit = true;
    r.exit_code = app.exit(e, out, err);
    r.message = r.exit_code == 0 ? out.str() : err.str();
    if (r.exit_code != 0 && r.message.find("--help") == std::string::npos)
      r.message += "Run with --help for more information.\n";
    return r;
  }
  o.config_file = config_file;
  o.out_dir = out_dir;
  o.restart = restart;
  o.builtin = info.builtin;
  if (list_keys || list_presets_flag) {
    r.should_exit = true;
    try {
      const auto presets = list_presets(*info.keys, o.sources());
      r.message = list_keys ? info.keys->describe(presets) : describe_presets(presets);
      r.exit_code = 0;
    } catch (const std::exception& e) {  // a config file that does not read
      r.message = info.program + ": " + e.what() + "\n";
      r.exit_code = 1;
    }
  }
  return r;
}

int run_cli(int argc, const char* const* argv, const cli_info& info,
            const std::function<int(const config&, const cli_options&)>& body) {
  if (info.keys == nullptr) throw std::logic_error("run_cli: cli_info::keys (the schema) is required");
  const auto cl = parse_cli(argc, argv, info);
  if (cl.should_exit) {
    (cl.exit_code ? std::cerr : std::cout) << cl.message;
    return cl.exit_code;
  }
  try {
    const config cfg = config::resolve(*info.keys, cl.options.sources());
    cli_options opt = cl.options;
    if (opt.threads == 0 && !info.threads_key.empty()) opt.threads = cfg.get<int>(info.threads_key);
    if (opt.threads > 0) omp_set_num_threads(opt.threads);
    return body(cfg, opt);
  } catch (const std::exception& e) {
    std::cerr << info.program << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace rptdem::io
