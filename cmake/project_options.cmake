# Options for the project's own code (tests, examples, benchmarks); never for consumers.
add_library(rptdem_project_options INTERFACE)
target_compile_options(rptdem_project_options INTERFACE -Wall -Wextra -Wpedantic)
# Warnings as errors: off for users (a newer compiler's new warning must not break their
# build), on in scripts/run_tests.sh, which keeps the code warning-free.
option(RPTDEM_WERROR "Treat warnings in the project's own code as errors" OFF)
if(RPTDEM_WERROR)
  target_compile_options(rptdem_project_options INTERFACE -Werror)
  # GCC 12 at -O3 reports -Wrestrict inside libstdc++'s own std::string code wherever a
  # string is built by concatenation (GCC bug 105329, fixed in GCC 13): not an error.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(rptdem_project_options INTERFACE -Wno-error=restrict)
  endif()
endif()
# No fused multiply-add contraction: where the CPU has FMA the compiler would fuse a * b + c
# by its own choice, so builds for different CPUs or flags would round differently, and a
# chaotic DEM run would then differ from step one. With it off, -march=native (below), -O2 and
# -O3 give bit-identical runs (docs/engine.md, Determinism).
target_compile_options(rptdem_project_options INTERFACE -ffp-contract=off)
option(RPTDEM_NATIVE "Tune the project's own binaries for the building CPU (-march=native)" OFF)
if(RPTDEM_NATIVE)
  target_compile_options(rptdem_project_options INTERFACE -march=native)
endif()
if(RPTDEM_SANITIZE)
  target_compile_options(rptdem_project_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(rptdem_project_options INTERFACE -fsanitize=address,undefined)
endif()
# Third-party headers are system headers: their warnings are not ours.
set(CMAKE_NO_SYSTEM_FROM_IMPORTED OFF)
