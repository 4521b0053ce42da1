# Engine benchmarks: time per step per particle and per contact (docs/engine.md). The
# side-by-side comparison with LAMMPS is run_engine_bench.sh.
add_executable(rptdem_bench_engine bench_engine.cpp)
target_link_libraries(rptdem_bench_engine PRIVATE rptdem_engine benchmark::benchmark
                      rptdem_project_options)
