// tool_main.hpp: the part of main every tool shares (rptdem_creep_signature,
// rptdem_history_mean): parsing, the empty-value check and the exit codes of bad input, so
// that every tool answers a usage error and bad input alike.
#pragma once

#include "cli_columns.hpp"
#include "creep_signature/history.hpp"

#include <rptdem/core/parameter_error.hpp>

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

namespace rptdem::tools {

/// Parses argv into `app` (--help: exit code 0; a usage error or an option given an empty
/// value: 2), then returns body(). Bad input (input_error) or a bad option value
/// (rptdem::parameter_error) from body, or any other std::exception, is printed as
/// "PROGRAM: what" and gives 2.
template <class Body>
int run_tool(CLI::App& app, int argc, char** argv, const char* program, Body&& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  if (const auto bad = option_with_empty_value(app); !bad.empty()) {
    std::cerr << program << ": " << bad << " was given an empty value\n";
    return 2;
  }
  try {
    return body();
  } catch (const std::exception& e) {  // input_error, parameter_error, also std::bad_alloc
    std::cerr << program << ": " << e.what() << "\n";
  }
  return 2;
}

}  // namespace rptdem::tools
