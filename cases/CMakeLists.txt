# definitions/: the case-definition library (case files, event constraints).
# tools/: the corruption tool and the solution comparison tool (harness tools the
#         case tests and the producers' reproduction tests use).
# runner/: the ctest driver that runs ocpaudit on a case and asserts its verdict.
# cases.cmake: ctest registration of every case and corrupted variant.
# The producers of the reference files (the optimizer and the indirect generator)
# live in producers/ and register their reproduction tests there.

foreach(part definitions tools runner)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
if(OCPAUDIT_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cases.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cases.cmake)
endif()
