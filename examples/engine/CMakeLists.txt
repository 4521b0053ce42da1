# The example DEM engine (docs/engine.md): header-only, templated on Dim and on the laws.
find_package(OpenMP REQUIRED COMPONENTS CXX)

option(RPTDEM_ENGINE_WITH_IO "Build the engine with its I/O layer (examples/engine/io)" ON)
if(RPTDEM_ENGINE_WITH_IO AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/io/CMakeLists.txt)
  add_subdirectory(io)
endif()

add_library(rptdem_engine INTERFACE)
target_include_directories(rptdem_engine INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rptdem_engine INTERFACE rptdem::rptdem OpenMP::OpenMP_CXX)
if(TARGET rptdem_engine_io)
  target_link_libraries(rptdem_engine INTERFACE rptdem_engine_io)
  target_compile_definitions(rptdem_engine INTERFACE RPTDEM_ENGINE_HAVE_IO=1)
endif()

# A small driver that runs a configured sample (genesis, installation, loading stages).
if(TARGET rptdem_engine_io AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/run_main.cpp)
  add_executable(rptdem_engine_run run_main.cpp)
  target_link_libraries(rptdem_engine_run PRIVATE rptdem_engine rptdem_project_options)
  rptdem_install_programs(rptdem_engine_run)
endif()
