include(${PROJECT_SOURCE_DIR}/cmake/example_programs.cmake)

# Each example folder builds if present; the engine comes first (the cases use it).
foreach(dir embed engine tools ucmct dsct tunnel lammps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
