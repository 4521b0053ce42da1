# The example programs a user runs, and the case programs that know their own configuration.
# Installed by the `examples` component only (cmake --install BUILD --component examples),
# never by the default install, which is the library's.
set(RPTDEM_EMBED_CONFIG_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_config.cmake)

# rptdem_install_programs(TARGET...): into bin/ of the `examples` component.
function(rptdem_install_programs)
  if(RPTDEM_INSTALL)
    install(TARGETS ${ARGN} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
            COMPONENT examples EXCLUDE_FROM_ALL)
  endif()
endfunction()

# rptdem_case_program(TARGET CONFIG): CONFIG, the case's TOML file, is compiled into TARGET
# as io::case_config (io/case_config.hpp; regenerated whenever CONFIG changes), so that the
# program runs its presets without --config. TARGET is installed as above and CONFIG into
# share/rptdem/CASE/, CASE being the calling folder's name (examples/ucmct: ucmct).
function(rptdem_case_program target config)
  get_filename_component(_in ${config} ABSOLUTE)
  get_filename_component(_case ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/${target}_case_config.cpp)
  add_custom_command(OUTPUT ${_out}
    COMMAND ${CMAKE_COMMAND} -DIN=${_in} -DOUT=${_out} -P ${RPTDEM_EMBED_CONFIG_SCRIPT}
    DEPENDS ${_in} ${RPTDEM_EMBED_CONFIG_SCRIPT}
    COMMENT "Compiling ${config} into ${target}" VERBATIM)
  target_sources(${target} PRIVATE ${_out})
  rptdem_install_programs(${target})
  if(RPTDEM_INSTALL)
    install(FILES ${_in} DESTINATION ${CMAKE_INSTALL_DATADIR}/rptdem/${_case}
            COMPONENT examples EXCLUDE_FROM_ALL)
  endif()
endfunction()
