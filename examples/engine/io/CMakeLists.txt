# The example engine's I/O layer: config, CLI, CSV, JSON, VTK, plots, checkpoint, progress.
# Headers are included as "io/<name>.hpp" (include root: examples/engine).
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)  # run_cli sets the thread count

add_library(rptdem_engine_io STATIC
  src/checkpoint.cpp
  src/cli.cpp
  src/config.cpp
  src/files.cpp
  src/history.cpp
  src/output.cpp
  src/plots.cpp
  src/progress.cpp
  src/run_folder.cpp
  src/specimen_plot.cpp
  src/summary.cpp
  src/vtk.cpp)
target_include_directories(rptdem_engine_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(rptdem_engine_io PUBLIC cxx_std_20)
# json appears in summary.hpp; toml++ and CLI11 stay inside the sources.
target_link_libraries(rptdem_engine_io
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus CLI11::CLI11 OpenMP::OpenMP_CXX)
# The warnings (-Werror with RPTDEM_WERROR) and the sanitizers for our own sources, whenever
# the project defines them.
if(TARGET rptdem_project_options)
  target_link_libraries(rptdem_engine_io PRIVATE rptdem_project_options)
endif()

# The creep-hold figures (io/creep_plots.hpp) draw the creep-signature checker's rates and fit,
# so they are a library of their own: the I/O layer stays free of the checker.
add_library(rptdem_creep_plots STATIC src/creep_plots.cpp)
target_link_libraries(rptdem_creep_plots PUBLIC rptdem_engine_io rptdem_creep_signature_lib)
if(TARGET rptdem_project_options)
  target_link_libraries(rptdem_creep_plots PRIVATE rptdem_project_options)
endif()
