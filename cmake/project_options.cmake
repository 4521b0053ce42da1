# Options for the project's own code (tests, examples, benchmarks); never for consumers.
add_library(rptdem_project_options INTERFACE)
target_compile_options(rptdem_project_options INTERFACE -Wall -Wextra -Wpedantic -Werror)
if(RPTDEM_SANITIZE)
  target_compile_options(rptdem_project_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(rptdem_project_options INTERFACE -fsanitize=address,undefined)
endif()
# Third-party headers are system headers: their warnings are not ours.
set(CMAKE_NO_SYSTEM_FROM_IMPORTED OFF)
