# rptdem_ucmct as a user meets it: in an empty folder, without --config (its built-in
# ucmct.toml), stderr to a file (no terminal). Fails unless
#   * --list-presets lists default and quick and exits 0,
#   * a tiny quick run (shrunk with --set) exits 0 and its log holds plain progress lines,
#     one per --progress-interval: stage, %, steps/s, ETA, ended by '\n', no '\r',
#   * its config.toml names the built-in file, and a rerun with --config DIR/config.toml
#     alone writes the same history byte for byte.
# cmake -DEXE=rptdem_ucmct -DWORK=DIR -P builtin_run.cmake
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
function(fail what)
  message(FATAL_ERROR "${what}")
endfunction()

execute_process(COMMAND "${EXE}" --list-presets WORKING_DIRECTORY "${WORK}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^default  [^\n]+\nquick  [^\n]+\n$")
  fail("--list-presets: exit code ${rc}, stdout:\n${out}\nstderr:\n${err}")
endif()

# 171 grains, no short-term test, one short creep stage: a few seconds.
set(tiny --set sample.width=0.006 --set sample.height=0.012 --set sample.grow_steps=1000
         --set sample.pack_steps=3000 --set short.run=false --set creep.peak_override=1e8
         --set creep.ratios=[0.7] --set creep.stage_lab_h=0.5)
execute_process(COMMAND "${EXE}" --preset quick ${tiny} --threads 1 --progress-interval 0.2
                        --out run
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_QUIET
                ERROR_FILE "${WORK}/log.txt")
file(READ "${WORK}/log.txt" log)
if(NOT rc EQUAL 0)
  fail("the tiny quick run: exit code ${rc}, stderr:\n${log}")
endif()
string(FIND "${log}" "\r" cr)
if(NOT cr EQUAL -1)
  fail("the log holds a carriage return:\n${log}")
endif()
string(REGEX MATCHALL "[^\n]*steps/s[^\n]*\n" progress "${log}")
list(LENGTH progress lines)
if(lines LESS 5)
  fail("${lines} progress lines with steps/s, expected at least 5:\n${log}")
endif()
foreach(pattern "genesis: [a-z0-9 ]+ +[0-9.]+%  step [0-9]+  [0-9.e+]+ steps/s"
                "creep 1/1 +[0-9.]+%  strain [^\n]+steps/s  ETA [0-9]+:[0-9][0-9]:[0-9][0-9]\n")
  if(NOT log MATCHES "${pattern}")
    fail("no progress line matches '${pattern}':\n${log}")
  endif()
endforeach()

file(READ "${WORK}/run/config.toml" config)
if(NOT config MATCHES "\\(preset 'quick' in built-in file 'ucmct.toml'\\)")
  fail("run/config.toml does not name the built-in file:\n${config}")
endif()
execute_process(COMMAND "${EXE}" --config run/config.toml --threads 1 --quiet --out again
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  fail("the rerun from run/config.toml: exit code ${rc}, stderr:\n${err}")
endif()
file(SHA256 "${WORK}/run/history.csv" a)
file(SHA256 "${WORK}/again/history.csv" b)
if(NOT a STREQUAL b)
  fail("the rerun from run/config.toml wrote another history.csv")
endif()
message(STATUS "${lines} progress lines, no carriage return; the rerun's history is identical")
