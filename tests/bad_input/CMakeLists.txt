# The bad-input corpus: every line of cases.txt is a ctest `bad_input_NAME` that runs one
# program on bad input (a config file, a CSV, an output folder, a command line) and checks
# its exit code, the first line of its error and that nothing was written (run_case.cmake).
# Line format, fields separated by " | ":
#   NAME | EXIT CODE | SETUP (a folder here copied into the work directory, or -) |
#   PROGRAM ARGUMENTS... | FIRST LINE OF STDERR
# In the arguments and the expected line, @CORPUS@ is this folder, @WORK@ the case's work
# directory, @UCMCT_TOML@ the UCMCT's config file. Cases of a program not built are skipped.
set(_corpus ${CMAKE_CURRENT_SOURCE_DIR})
set(_programs rptdem_ucmct rptdem_engine_run rptdem_creep_signature rptdem_history_mean)
# Read as text, brackets and semicolons masked: in a CMake list an unbalanced '[' would
# join the lines that follow it.
file(READ ${_corpus}/cases.txt _text)
string(REPLACE "[" "@LB@" _text "${_text}")
string(REPLACE "]" "@RB@" _text "${_text}")
string(REPLACE ";" "@SC@" _text "${_text}")
string(REPLACE "\n" ";" _lines "${_text}")
set(_count 0)
foreach(_line IN LISTS _lines)
  if(_line MATCHES "^#" OR _line STREQUAL "")
    continue()
  endif()
  set(_fields "")
  set(_rest "${_line}")
  foreach(_i RANGE 3)
    string(FIND "${_rest}" " | " _at)
    if(_at EQUAL -1)
      message(FATAL_ERROR "tests/bad_input/cases.txt: malformed line: ${_line}")
    endif()
    string(SUBSTRING "${_rest}" 0 ${_at} _f)
    math(EXPR _next "${_at} + 3")
    string(SUBSTRING "${_rest}" ${_next} -1 _rest)
    list(APPEND _fields "${_f}")
  endforeach()
  list(GET _fields 0 _name)
  list(GET _fields 1 _exit)
  list(GET _fields 2 _setup)
  list(GET _fields 3 _command)
  set(_work ${CMAKE_CURRENT_BINARY_DIR}/${_name})
  foreach(_v _command _rest)
    string(REPLACE "@LB@" "[" ${_v} "${${_v}}")
    string(REPLACE "@RB@" "]" ${_v} "${${_v}}")
    string(REPLACE "@CORPUS@" "${_corpus}" ${_v} "${${_v}}")
    string(REPLACE "@WORK@" "${_work}" ${_v} "${${_v}}")
    string(REPLACE "@UCMCT_TOML@" "${PROJECT_SOURCE_DIR}/examples/ucmct/ucmct.toml" ${_v} "${${_v}}")
  endforeach()
  string(REPLACE " " ";" _args "${_command}")
  list(POP_FRONT _args _program)
  if(NOT _program IN_LIST _programs)
    message(FATAL_ERROR "tests/bad_input/cases.txt: unknown program '${_program}' in ${_name}")
  endif()
  if(NOT TARGET ${_program})
    continue()
  endif()
  string(REPLACE ";" "|" _args "${_args}")
  set(_setup_dir "")
  if(NOT _setup STREQUAL "-")
    set(_setup_dir ${_corpus}/${_setup})
  endif()
  # The expected line goes through a file: on a command line its ';' would split it.
  string(REPLACE "@SC@" ";" _rest "${_rest}")
  file(WRITE ${_work}.expected "${_rest}")
  add_test(NAME bad_input_${_name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:${_program}>|${_args}"
                   -DEXIT=${_exit} -DFIRST_FILE=${_work}.expected -DWORK=${_work}
                   -DSETUP=${_setup_dir} -P ${_corpus}/run_case.cmake)
  set_tests_properties(bad_input_${_name} PROPERTIES LABELS bad_input TIMEOUT 60)
  math(EXPR _count "${_count} + 1")
endforeach()
message(STATUS "rptdem: ${_count} bad-input cases (tests/bad_input)")
