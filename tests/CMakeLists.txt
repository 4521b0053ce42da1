find_package(doctest REQUIRED)

# Unit and conformance tests of the library: every tests/unit/*.cpp joins one binary.
file(GLOB RPTDEM_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(rptdem_unit_tests ${RPTDEM_UNIT_SOURCES})
target_link_libraries(rptdem_unit_tests PRIVATE rptdem::rptdem doctest::doctest
                      rptdem_project_options)
if(TARGET rptdem::units)
  target_link_libraries(rptdem_unit_tests PRIVATE rptdem::units)
  target_compile_definitions(rptdem_unit_tests PRIVATE RPTDEM_HAVE_UNITS=1)
endif()
add_test(NAME unit COMMAND rptdem_unit_tests)

# The conformance suite of the host contract, over every law.
file(GLOB RPTDEM_CONFORMANCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/conformance/*.cpp)
add_executable(rptdem_conformance_tests ${RPTDEM_CONFORMANCE_SOURCES})
target_link_libraries(rptdem_conformance_tests PRIVATE rptdem::rptdem doctest::doctest
                      rptdem_project_options)
add_test(NAME conformance COMMAND rptdem_conformance_tests)

# The fuzz test of every law: random valid parameters and kinematics, results finite, no
# tension, the Coulomb bound (a few seconds; scripts/fuzz_laws.sh runs a long one).
file(GLOB RPTDEM_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*.cpp)
add_executable(rptdem_fuzz_tests ${RPTDEM_FUZZ_SOURCES})
target_link_libraries(rptdem_fuzz_tests PRIVATE rptdem::rptdem doctest::doctest
                      rptdem_project_options)
add_test(NAME fuzz COMMAND rptdem_fuzz_tests)

# Engine tests, once the example engine exists.
file(GLOB RPTDEM_ENGINE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*.cpp)
if(RPTDEM_ENGINE_TEST_SOURCES AND TARGET rptdem_engine)
  add_executable(rptdem_engine_tests ${RPTDEM_ENGINE_TEST_SOURCES})
  target_link_libraries(rptdem_engine_tests PRIVATE rptdem_engine doctest::doctest
                        rptdem_project_options)
  add_test(NAME engine COMMAND rptdem_engine_tests)
endif()

# Packaging: consume the installed package with find_package, and the tree with
# add_subdirectory (skipped under sanitizers: it rebuilds from scratch and proves nothing new);
# with the examples, install this tree's `examples` component (no rebuild) and run it.
if(NOT RPTDEM_SANITIZE)
  set(_examples OFF)
  if(TARGET rptdem_ucmct AND TARGET rptdem_engine_run AND TARGET rptdem_creep_signature)
    set(_examples ON)
  endif()
  add_test(NAME packaging
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/run.sh
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${_examples})
  set_tests_properties(packaging PROPERTIES TIMEOUT 600)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cases/CMakeLists.txt)
  add_subdirectory(cases)
endif()

# Tests of the engine's I/O layer (config, output writers, checkpoint), once it exists.
file(GLOB RPTDEM_ENGINE_IO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine_io/*.cpp)
if(RPTDEM_ENGINE_IO_TEST_SOURCES AND TARGET rptdem_engine_io)
  add_executable(rptdem_engine_io_tests ${RPTDEM_ENGINE_IO_TEST_SOURCES})
  target_link_libraries(rptdem_engine_io_tests PRIVATE rptdem_engine_io rptdem_creep_plots
                        doctest::doctest rptdem_project_options)
  add_test(NAME engine_io COMMAND rptdem_engine_io_tests)
endif()

# Tests of the example tools (creep-signature checker), once they exist.
file(GLOB RPTDEM_TOOLS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)
if(RPTDEM_TOOLS_TEST_SOURCES AND TARGET rptdem_creep_signature_lib)
  add_executable(rptdem_tools_tests ${RPTDEM_TOOLS_TEST_SOURCES})
  target_link_libraries(rptdem_tools_tests PRIVATE rptdem_creep_signature_lib doctest::doctest
                        rptdem_project_options)
  add_test(NAME tools COMMAND rptdem_tools_tests)
endif()

# The bad-input corpus of the programs (tests/bad_input/cases.txt).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/CMakeLists.txt)
  add_subdirectory(bad_input)
endif()
