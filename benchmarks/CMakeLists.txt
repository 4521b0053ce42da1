find_package(benchmark REQUIRED)
# Contact-kernel microbenchmarks: every benchmarks/kernels/*.cpp joins one binary.
file(GLOB RPTDEM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.cpp)
add_executable(rptdem_bench_kernels ${RPTDEM_BENCH_SOURCES})
target_link_libraries(rptdem_bench_kernels PRIVATE rptdem::rptdem benchmark::benchmark_main
                      rptdem_project_options)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/engine/CMakeLists.txt AND TARGET rptdem_engine)
  add_subdirectory(engine)
endif()
