# One subfolder per library under test; each owner keeps its own CMakeLists.
foreach(part core importers propagator checks reports app mission audit models producers slurm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
