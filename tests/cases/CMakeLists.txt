# The paper's cases end to end (label `case`), once their executables exist.
if(TARGET rptdem_ucmct AND TARGET rptdem_creep_signature)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(rptdem_case_tests main.cpp test_ucmct.cpp)
  target_include_directories(rptdem_case_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples/ucmct
                             ${PROJECT_SOURCE_DIR}/examples/engine)
  target_link_libraries(rptdem_case_tests PRIVATE nlohmann_json::nlohmann_json doctest::doctest
                        rptdem_creep_signature_lib rptdem_project_options)
  target_compile_definitions(rptdem_case_tests PRIVATE
    UCMCT_EXE="$<TARGET_FILE:rptdem_ucmct>"
    UCMCT_TOML="${PROJECT_SOURCE_DIR}/examples/ucmct/ucmct.toml"
    CHECKER_EXE="$<TARGET_FILE:rptdem_creep_signature>"
    CASE_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out")
  add_dependencies(rptdem_case_tests rptdem_ucmct rptdem_creep_signature)
  # Fast checks of the per-stage numbers against closed forms.
  add_test(NAME ucmct_stage_stats COMMAND rptdem_case_tests --test-suite=ucmct_stats)
  # The quick preset: short-term test, two creep stages, failure, signatures (< 5 min, 2 cores).
  add_test(NAME ucmct_quick COMMAND rptdem_case_tests --test-suite=ucmct_quick)
  # Creep stopped at checkpoints, restarted, compared byte for byte with an uninterrupted
  # run (a reduced quick run: about 80 s, two genesis runs, 2 cores).
  add_test(NAME ucmct_restart COMMAND rptdem_case_tests --test-suite=ucmct_restart)
  # Keys of an older configuration (the kappas before the [kappa] table) are named errors.
  add_test(NAME ucmct_keys COMMAND rptdem_case_tests --test-suite=ucmct_keys)
  set_tests_properties(ucmct_stage_stats ucmct_keys PROPERTIES LABELS case TIMEOUT 60)
  if(RPTDEM_SANITIZE)  # ASan + UBSan make the engine several times slower
    set_tests_properties(ucmct_quick ucmct_restart PROPERTIES LABELS case TIMEOUT 1200)
  else()
    set_tests_properties(ucmct_quick ucmct_restart PROPERTIES LABELS case TIMEOUT 300)
  endif()
endif()

# rptdem_ucmct from an empty folder without --config (the built-in ucmct.toml): the presets,
# a tiny run's progress in a log, and a rerun from its config.toml (about 15 s).
if(TARGET rptdem_ucmct)
  add_test(NAME ucmct_builtin_config
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:rptdem_ucmct>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/builtin_config
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/builtin_run.cmake)
  set_tests_properties(ucmct_builtin_config PROPERTIES LABELS case TIMEOUT 120)
endif()

# scripts/seed_ensemble.sh: its argument errors, and a creep-only rerun (--peaks-from) that
# reproduces the full run (one reduced quick seed; about 1 min on 2 cores).
if(TARGET rptdem_ucmct AND TARGET rptdem_creep_signature AND TARGET rptdem_history_mean)
  add_test(NAME ucmct_seed_ensemble
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/seed_ensemble_script.sh
                   ${PROJECT_SOURCE_DIR}/examples/ucmct/scripts/seed_ensemble.sh
                   ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/seed_ensemble)
  set_tests_properties(ucmct_seed_ensemble PROPERTIES LABELS case TIMEOUT 600)
endif()
