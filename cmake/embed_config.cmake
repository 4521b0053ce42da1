# cmake -DIN=FILE -DOUT=SOURCE -P embed_config.cmake: writes SOURCE, a C++ source defining
# rptdem::io::case_config (io/case_config.hpp) with FILE's name and text.
file(READ "${IN}" text)
set(delim "rptdem_config")
string(FIND "${text}" ")${delim}\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains ')${delim}\"', which ends the raw string it is embedded in")
endif()
get_filename_component(name "${IN}" NAME)
set(source "// Generated from ${name} by cmake/embed_config.cmake; edit ${name} instead.
#include \"io/case_config.hpp\"

namespace rptdem::io {

const builtin_file case_config{\"${name}\", R\"${delim}(${text})${delim}\"};

}  // namespace rptdem::io
")
# Rewritten only when it changes, so that an unchanged file does not relink the program.
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
  if(old STREQUAL source)
    return()
  endif()
endif()
file(WRITE "${OUT}" "${source}")
