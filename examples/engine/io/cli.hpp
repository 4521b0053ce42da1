// io/cli.hpp: the command line every engine program shares, parsed with CLI11.
//
//     prog [--config FILE] [--preset NAME] [--set key=value]... [--out DIR]
//          [--restart FILE] [--force] [--threads N] [--quiet] [--progress-interval S]
//          [--keys] [--list-presets] [--help]
//
//     int main(int argc, char** argv) {
//       const auto schema = my_schema();
//       return rptdem::io::run_cli(argc, argv, {.program = "ucmct",
//                                               .description = "UCMCT on slate",
//                                               .default_out = "out/ucmct",
//                                               .keys = &schema,
//                                               .builtin = rptdem::io::case_config},
//                                  [](const rptdem::io::config& cfg,
//                                     const rptdem::io::cli_options& opt) { ...; return 0; });
//     }
#pragma once

#include "io/config.hpp"
#include "io/progress.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace rptdem::io {

/// What the user asked for.
struct cli_options {
  std::filesystem::path config_file{};  ///< --config FILE ("" = none)
  std::string preset{};                ///< --preset NAME ("" = none)
  std::vector<std::string> overrides{};  ///< --set key=value, in command-line order (repeatable)
  std::filesystem::path out_dir{};     ///< --out DIR (default: cli_info::default_out)
  std::filesystem::path restart{};     ///< --restart FILE: a checkpoint to resume ("" = none)
  int threads = 0;                     ///< --threads N (N >= 1); 0 = not given, host default
  bool quiet = false;                  ///< --quiet: no progress line
  /// --progress-interval: seconds between progress lines when stderr is not a terminal [s]
  double progress_interval_s = 10.0;
  bool force = false;  ///< --force: replace the run in --out (moved to DIR.previous; run_folder.hpp)
  builtin_file builtin{};  ///< the program's own config file (cli_info::builtin)

  /// The config layers these options name (preset, file or built-in file, overrides), for
  /// config::resolve.
  config_sources sources() const { return {preset, config_file, overrides, builtin}; }
  /// The progress line these options ask for (--quiet, --progress-interval), on stderr.
  progress::options progress_options() const {
    return {.quiet = quiet, .plain_interval_s = progress_interval_s};
  }
};

/// Program-specific text and defaults for the parser.
struct cli_info {
  std::string program = "rptdem";                  ///< name shown in the usage line
  std::string description{};                       ///< paragraph shown by --help
  std::filesystem::path default_out = "out";       ///< --out when not given
  /// If set, --keys lists its keys and the presets, --list-presets the presets.
  const schema* keys = nullptr;
  /// The program's own config file (io/case_config.hpp): the file layer when --config is not
  /// given, and the presets --preset chooses from.
  builtin_file builtin{};
  /// If set, the integer key that gives the thread count when --threads is not given.
  std::string threads_key{};
};

/// Outcome of parsing. When `should_exit` is true the program should print `message`
/// (to stdout if exit_code == 0: --help, --keys, --list-presets; to stderr otherwise: a usage
/// error, or a config file --keys or --list-presets cannot read) and return `exit_code`.
/// Parsing never prints and never throws for user errors.
struct cli_result {
  cli_options options{};
  bool should_exit = false;
  int exit_code = 0;
  std::string message{};
};

/// Parses argv. Errors (unknown option, missing argument, `--set` without '=' or with an
/// empty key, `--threads` not a positive integer, `--progress-interval` not a positive
/// number of seconds, stray positional arguments) give
/// should_exit, a non-zero exit_code (CLI11's code for the kind of error, e.g. 109 for an
/// unknown option) and a message that names the offending argument and ends with
/// "Run with --help for more information.".
cli_result parse_cli(int argc, const char* const* argv, const cli_info& info = {});

/// A whole program's main: parses argv (printing --help, --keys, --list-presets or a usage
/// error and returning its exit code), resolves the config of info.keys (required) from the
/// options, sets the OpenMP thread count (--threads, else info.threads_key if set, else
/// OpenMP's default; opt.threads is then the count set, or 0), runs body and returns its exit
/// code; an exception from resolving or from body is printed as "PROGRAM: what" on stderr
/// and gives exit code 1.
int run_cli(int argc, const char* const* argv, const cli_info& info,
            const std::function<int(const config&, const cli_options&)>& body);

}  // namespace rptdem::io
