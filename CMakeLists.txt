cmake_minimum_required(VERSION 3.20)
project(rptdem VERSION 0.1.0 DESCRIPTION "Rate-process contact laws for DEM rock creep"
        LANGUAGES CXX)

# Tests, examples and benchmarks only when rptdem is the top-level project.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(RPTDEM_MAIN_PROJECT ON)
else()
  set(RPTDEM_MAIN_PROJECT OFF)
endif()
option(RPTDEM_BUILD_TESTS "Build rptdem's tests" ${RPTDEM_MAIN_PROJECT})
option(RPTDEM_BUILD_EXAMPLES "Build rptdem's examples" ${RPTDEM_MAIN_PROJECT})
option(RPTDEM_BUILD_BENCHMARKS "Build rptdem's benchmarks" ${RPTDEM_MAIN_PROJECT})
option(RPTDEM_SANITIZE "Build the project's own code with ASan + UBSan" OFF)
option(RPTDEM_INSTALL "Generate the install target" ON)

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The library: header only, C++20, Eigen.
add_library(rptdem INTERFACE)
add_library(rptdem::rptdem ALIAS rptdem)
target_include_directories(rptdem INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(rptdem INTERFACE cxx_std_20)
target_link_libraries(rptdem INTERFACE Eigen3::Eigen)

# Boost.Units constructors at the API boundary: a separate target, so hosts that do not
# want Boost never see it.
find_package(Boost 1.71 QUIET)
if(Boost_FOUND)
  add_library(rptdem_units INTERFACE)
  add_library(rptdem::units ALIAS rptdem_units)
  set_target_properties(rptdem_units PROPERTIES EXPORT_NAME units)
  target_link_libraries(rptdem_units INTERFACE rptdem Boost::headers)
endif()

if(RPTDEM_INSTALL)
  include(CMakePackageConfigHelpers)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set(_targets rptdem)
  if(TARGET rptdem_units)
    list(APPEND _targets rptdem_units)
  endif()
  install(TARGETS ${_targets} EXPORT rptdemTargets)
  set(RPTDEM_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/rptdem)
  install(EXPORT rptdemTargets NAMESPACE rptdem:: DESTINATION ${RPTDEM_CMAKE_DIR})
  configure_package_config_file(cmake/rptdemConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/rptdemConfig.cmake INSTALL_DESTINATION ${RPTDEM_CMAKE_DIR})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rptdemConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rptdemConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/rptdemConfigVersion.cmake
          DESTINATION ${RPTDEM_CMAKE_DIR})
endif()

if(RPTDEM_BUILD_TESTS OR RPTDEM_BUILD_EXAMPLES OR RPTDEM_BUILD_BENCHMARKS)
  include(cmake/project_options.cmake)
endif()
if(RPTDEM_BUILD_TESTS)
  enable_testing()
endif()
if(RPTDEM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(RPTDEM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(RPTDEM_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
