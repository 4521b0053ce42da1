# Runs CMD ('|'-separated program and arguments) and fails unless its exit code is EXPECT.
# ctest's WILL_FAIL accepts any non-zero code; the checker's codes (1 vs 2) mean different
# things, so they are compared exactly. With JSON=ON stdout must be a JSON verdict that
# agrees with the code ("pass" for 0, "fail" for 1). With MATCH stdout must match that
# regular expression.
string(REPLACE "|" ";" _cmd "${CMD}")
execute_process(COMMAND ${_cmd} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
if(NOT "${_rc}" STREQUAL "${EXPECT}")
  message(FATAL_ERROR "exit code ${_rc}, expected ${EXPECT}\ncommand: ${_cmd}\n"
                      "stdout:\n${_out}\nstderr:\n${_err}")
endif()
if(JSON)
  set(_want fail)
  if(EXPECT STREQUAL "0")
    set(_want pass)
  endif()
  string(JSON _verdict ERROR_VARIABLE _jerr GET "${_out}" verdict)
  if(_jerr)
    message(FATAL_ERROR "stdout is not a JSON verdict: ${_jerr}\n${_out}")
  endif()
  if(NOT _verdict STREQUAL _want)
    message(FATAL_ERROR "verdict '${_verdict}', expected '${_want}'")
  endif()
endif()
if(NOT "${MATCH}" STREQUAL "")
  string(REPLACE "\n" " " _flat "${_out}")
  if(NOT _flat MATCHES "${MATCH}")
    message(FATAL_ERROR "stdout does not match '${MATCH}':\n${_out}")
  endif()
endif()
message(STATUS "exit code ${_rc} as expected: ${_err}")
