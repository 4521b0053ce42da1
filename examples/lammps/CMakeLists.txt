# rptdem inside LAMMPS: pair styles built against the system's liblammps, and an executable
# (rptdem_lmp) that registers them. Needs LAMMPS (liblammps-dev) and MPI; the LAMMPS headers
# liblammps-dev does not ship are fetched from Debian's source package at build time
# (cmake/fetch_lammps_headers.sh), never kept in this repository (LAMMPS is GPL-2).
option(RPTDEM_LAMMPS "Build the LAMMPS pair styles and rptdem_lmp" OFF)
if(NOT RPTDEM_LAMMPS)
  return()
endif()

find_package(MPI COMPONENTS CXX QUIET)
find_package(LAMMPS QUIET)
if(NOT MPI_CXX_FOUND OR NOT TARGET LAMMPS::lammps)
  message(WARNING "RPTDEM_LAMMPS=ON but LAMMPS or MPI was not found (install liblammps-dev, "
                  "libopenmpi-dev, openmpi-bin): the LAMMPS adapter and its tests are skipped")
  return()
endif()

set(RPTDEM_LAMMPS_HEADERS_DIR ${CMAKE_CURRENT_BINARY_DIR}/lammps-headers)
message(STATUS "rptdem LAMMPS: fetching the LAMMPS source headers (Debian source package)")
execute_process(
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake/fetch_lammps_headers.sh
          ${RPTDEM_LAMMPS_HEADERS_DIR}
  RESULT_VARIABLE _fetch_rc)
if(NOT _fetch_rc EQUAL 0)
  message(FATAL_ERROR "rptdem LAMMPS: could not fetch LAMMPS headers matching the installed "
                      "liblammps-dev (see the message above)")
endif()

add_executable(rptdem_lmp src/rptdem_lmp_main.cpp src/pair_rptdem_base.cpp
                          src/pair_rptdem_linear.cpp
                          src/rptdem_lammps_coeff.cpp src/pair_rptdem_hybrid.cpp
                          src/rptdem_lammps_hybrid_coeff.cpp src/rptdem_install_command.cpp)
target_include_directories(rptdem_lmp SYSTEM PRIVATE ${RPTDEM_LAMMPS_HEADERS_DIR}/include)
target_compile_definitions(rptdem_lmp PRIVATE LAMMPS_SMALLBIG)
target_link_libraries(rptdem_lmp PRIVATE rptdem::rptdem LAMMPS::lammps MPI::MPI_CXX
                      rptdem_project_options)

if(RPTDEM_BUILD_TESTS)
  find_program(RPTDEM_MPIRUN NAMES mpirun mpiexec)
  set(_t ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  add_test(NAME lammps_parity
           COMMAND bash ${_t}/parity.sh $<TARGET_FILE:rptdem_lmp> ${_t})
  add_test(NAME lammps_ranks
           COMMAND bash ${_t}/ranks.sh $<TARGET_FILE:rptdem_lmp> ${_t} ${RPTDEM_MPIRUN})
  add_test(NAME lammps_relaxation
           COMMAND bash ${_t}/relaxation.sh $<TARGET_FILE:rptdem_lmp> ${_t})
  add_test(NAME lammps_errors
           COMMAND bash ${_t}/errors.sh $<TARGET_FILE:rptdem_lmp> ${_t})
  add_test(NAME lammps_example
           COMMAND bash ${_t}/example.sh $<TARGET_FILE:rptdem_lmp> ${_t} ${RPTDEM_MPIRUN})
  add_test(NAME lammps_hybrid
           COMMAND bash ${_t}/hybrid.sh $<TARGET_FILE:rptdem_lmp> ${_t} ${RPTDEM_MPIRUN})
  set_tests_properties(lammps_parity lammps_ranks lammps_relaxation lammps_errors lammps_example
                       lammps_hybrid
                       PROPERTIES TIMEOUT 300 LABELS lammps)
endif()
