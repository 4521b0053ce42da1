# Case 1 of the paper: the uniaxial compression multistage creep test on slate
# (docs/ucmct.md). Needs the example engine with its I/O layer, and the creep-signature
# checker's library (where a hold starts: stage_stats.hpp).
if(TARGET rptdem_engine AND TARGET rptdem_engine_io)
  add_executable(rptdem_ucmct ucmct_main.cpp)
  target_link_libraries(rptdem_ucmct PRIVATE rptdem_engine rptdem_creep_signature_lib
                        rptdem_creep_plots rptdem_project_options)
  rptdem_case_program(rptdem_ucmct ucmct.toml)
endif()
