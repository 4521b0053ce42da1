// io/case_config.hpp: the config file a case program is built with. In CMake,
// rptdem_case_program(TARGET FILE) compiles FILE into TARGET as io::case_config (and installs
// both); the program hands it to the command line:
//
//     return rptdem::io::run_cli(argc, argv, {..., .keys = &schema,
//                                             .builtin = rptdem::io::case_config}, run);
//
// Without --config the program then reads its own file, and --preset NAME chooses its
// [preset.NAME] tables, from any folder.
#pragma once

#include "io/config.hpp"

namespace rptdem::io {

/// The case's config file (its name and TOML text), defined by the generated source.
extern const builtin_file case_config;

}  // namespace rptdem::io
