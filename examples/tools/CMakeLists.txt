# The creep-signature checker shared by the paper's cases (theory §7.2); see
# docs/creep_signature.md.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_library(rptdem_creep_signature_lib STATIC
  creep_signature/history.cpp
  creep_signature/smoothing.cpp
  creep_signature/linear_view.cpp
  creep_signature/stats.cpp
  creep_signature/log_bins.cpp
  creep_signature/quasi_static.cpp
  creep_signature/creep_phases.cpp
  creep_signature/stress_trends.cpp
  creep_signature/table.cpp
  creep_signature/analysis.cpp
  creep_signature/requirements.cpp
  creep_signature/report.cpp
  creep_signature/ensemble.cpp)
target_include_directories(rptdem_creep_signature_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(rptdem_creep_signature_lib PUBLIC cxx_std_20)
# rptdem::rptdem for core/parameter_error.hpp (option validation, as every law's validate()).
target_link_libraries(rptdem_creep_signature_lib
  PUBLIC rptdem::rptdem nlohmann_json::nlohmann_json
  PRIVATE rptdem_project_options)

add_executable(rptdem_creep_signature creep_signature_main.cpp)
target_link_libraries(rptdem_creep_signature PRIVATE rptdem_creep_signature_lib CLI11::CLI11
                      rptdem_project_options)

# The stage-wise mean of several realisations, as a history the checker reads.
add_executable(rptdem_history_mean history_mean_main.cpp)
target_link_libraries(rptdem_history_mean PRIVATE rptdem_creep_signature_lib CLI11::CLI11
                      rptdem_project_options)
rptdem_install_programs(rptdem_creep_signature rptdem_history_mean)

if(RPTDEM_BUILD_TESTS)
  # The CLI on a synthetic multistage history: exact exit codes (0 met, 1 not met, 2 bad input).
  add_executable(rptdem_creep_signature_synth synth_history_main.cpp)
  target_link_libraries(rptdem_creep_signature_synth PRIVATE rptdem_creep_signature_lib
                        rptdem_project_options)
  set(_csv ${CMAKE_CURRENT_BINARY_DIR}/synthetic_history.csv)
  set(_noisy ${CMAKE_CURRENT_BINARY_DIR}/synthetic_history_noisy.csv)
  add_test(NAME creep_signature_fixture
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:rptdem_creep_signature_synth>|${_csv}
                   -DEXPECT=0 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/expect_exit.cmake)
  add_test(NAME creep_signature_fixture_noisy
           COMMAND ${CMAKE_COMMAND}
                   -DCMD=$<TARGET_FILE:rptdem_creep_signature_synth>|${_noisy}|1e-7
                   -DEXPECT=0 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/expect_exit.cmake)
  set_tests_properties(creep_signature_fixture creep_signature_fixture_noisy
                       PROPERTIES FIXTURES_SETUP creep_signature_csv)

  # rptdem_cli_test(name expected_exit_code args...): the CLI on one of the CSVs above.
  # A verdict printed as JSON must agree with the exit code; with --table or --tally (no
  # JSON) the last argument after OUTPUT is a regular expression stdout must match.
  function(rptdem_cli_test name rc)
    set(_cmd ${ARGN})
    set(_match "")
    list(FIND _cmd OUTPUT _at)
    if(_at GREATER -1)
      math(EXPR _next "${_at} + 1")
      list(GET _cmd ${_next} _match)
      list(SUBLIST _cmd 0 ${_at} _cmd)
    endif()
    string(REPLACE ";" "|" _args "${_cmd}")
    set(_json OFF)
    if(rc LESS 2 AND _match STREQUAL "")
      set(_json ON)  # a verdict is printed: check it is JSON and agrees with the exit code
    endif()
    add_test(NAME creep_signature_cli_${name}
             COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:rptdem_creep_signature>|${_args}"
                     -DEXPECT=${rc} -DJSON=${_json} "-DMATCH=${_match}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/expect_exit.cmake)
    set_tests_properties(creep_signature_cli_${name} PROPERTIES
                         FIXTURES_REQUIRED creep_signature_csv)
  endfunction()
  set(_base --time time_s --strain strain --stage stage --failure-column failed
            --cracks cracks --stress stress_MPa --quiet)
  set(_good --require primary:0-3 --require secondary:all --require tertiary:4
            --require failure:4 --require no-failure:0-3 --require no-tertiary:0-3
            --require crack-burst:4 --require damage-correlation:4 --require hold-coupling:0-3
            --require stress-exponent --require creep-per-step)
  rptdem_cli_test(met 0 ${_csv} ${_base} ${_good})
  rptdem_cli_test(met_noisy 0 ${_noisy} ${_base} ${_good})
  rptdem_cli_test(no_requirement 0 ${_csv} ${_base})
  rptdem_cli_test(unmet_tertiary 1 ${_csv} ${_base} --require tertiary:0)
  rptdem_cli_test(unmet_failure_early 1 ${_csv} ${_base} --require no-failure:all)
  rptdem_cli_test(unmet_missing_stage 1 ${_csv} ${_base} --require primary:0-7)
  rptdem_cli_test(unmet_one_of_many 1 ${_csv} ${_base} ${_good} --require tertiary:3)
  rptdem_cli_test(missing_column 2 ${_csv} --time time_s --strain axial_strain --quiet)
  rptdem_cli_test(missing_file 2 ${_csv}.absent --time time_s --strain strain --quiet)
  rptdem_cli_test(bad_requirement 2 ${_csv} ${_base} --require primery:0)
  rptdem_cli_test(bad_option 2 ${_csv} ${_base} --window-fraction -1)
  rptdem_cli_test(no_arguments 2)
  # The first criteria's names are retired: an error naming the replacement.
  rptdem_cli_test(retired_requirement 2 ${_csv} ${_base} --require stress-dependence)
  rptdem_cli_test(kappa_without_floor 2 ${_csv} ${_base} --kappa stage)
  rptdem_cli_test(two_histories 2 ${_csv} ${_noisy} ${_base})
  # The table: one line per stage and signature, then the verdict.
  rptdem_cli_test(table_met 0 ${_csv} ${_base} ${_good} --table
                  OUTPUT "4      tertiary +met +rise [0-9.]+x eps_min.*verdict: pass \\(11 of 11")
  rptdem_cli_test(table_unmet 1 ${_csv} ${_base} --require tertiary:0 --table
                  OUTPUT "0      tertiary +NOT MET.*verdict: fail \\(0 of 1")
  # The tally of several runs' verdicts (theory §7.2.2: >= 4 of 5 seeds).
  set(_v1 ${CMAKE_CURRENT_BINARY_DIR}/verdict_met.json)
  set(_v2 ${CMAKE_CURRENT_BINARY_DIR}/verdict_unanalysed.json)
  rptdem_cli_test(verdict_met 0 ${_csv} ${_base} ${_good} -o ${_v1})
  # Too few rows to analyse any stage: every per-stage requirement is unmet.
  rptdem_cli_test(verdict_unanalysed 1 ${_noisy} ${_base} ${_good} --min-rows 1000 -o ${_v2})
  set_tests_properties(creep_signature_cli_verdict_met creep_signature_cli_verdict_unanalysed
                       PROPERTIES FIXTURES_SETUP creep_signature_verdicts)
  rptdem_cli_test(tally_met 0 ${_v1} ${_v1} --tally
                  OUTPUT "stress-exponent +met +2 of 2 \\(>= 2\\).*verdict: pass")
  rptdem_cli_test(tally_one_of_two 1 ${_v1} ${_v2} --tally
                  OUTPUT "primary:0-3 +NOT MET +1 of 2 \\(>= 2\\); not in [^ ]*verdict_unanalysed.json")
  rptdem_cli_test(tally_one_enough 0 ${_v1} ${_v2} --tally --min-met 1 OUTPUT "verdict: pass")
  rptdem_cli_test(tally_min_met_too_large 2 ${_v1} ${_v2} --tally --min-met 3)
  foreach(_t tally_met tally_one_of_two tally_one_enough tally_min_met_too_large)
    set_tests_properties(creep_signature_cli_${_t} PROPERTIES
                         FIXTURES_REQUIRED "creep_signature_csv;creep_signature_verdicts")
  endforeach()

  # rptdem_history_mean on the two CSVs above (stage 4 failed in both, so it is left out);
  # the checker then finds the mean's hold stages still primary and secondary.
  set(_mean ${CMAKE_CURRENT_BINARY_DIR}/synthetic_mean.csv)
  set(_mean_cols --time time_s --strain strain --stage stage --failure-column failed
                 --cracks cracks --stress stress_MPa)
  function(rptdem_mean_test name rc)
    string(REPLACE ";" "|" _args "${ARGN}")
    add_test(NAME history_mean_cli_${name}
             COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:rptdem_history_mean>|${_args}"
                     -DEXPECT=${rc} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/expect_exit.cmake)
    set_tests_properties(history_mean_cli_${name} PROPERTIES
                         FIXTURES_REQUIRED creep_signature_csv)
  endfunction()
  rptdem_mean_test(two 0 ${_csv} ${_noisy} ${_mean_cols} -o ${_mean})
  set_tests_properties(history_mean_cli_two PROPERTIES FIXTURES_SETUP history_mean_csv)
  rptdem_mean_test(one_history 2 ${_csv} ${_mean_cols})
  rptdem_mean_test(missing_column 2 ${_csv} ${_noisy} --time time_s --strain eps)
  rptdem_cli_test(mean_met 0 ${_mean} ${_base} --require primary:0-3 --require secondary:0-3
                  --require no-tertiary:all --require hold-coupling:0-3
                  --require creep-per-step --require stress-exponent)
  set_tests_properties(creep_signature_cli_mean_met PROPERTIES
                       FIXTURES_REQUIRED "creep_signature_csv;history_mean_csv")
endif()
