# optimizer/: the reference Legendre pseudospectral optimizer (IPOPT), a producer.
# generator/: the indirect (Pontryagin) reference-solution generator and the
#             corruption tool, both programs.
# definitions/: the case-definition library (case files, event constraints).
# runner/: the ctest driver that runs ocpaudit on a case and asserts its verdict.
# cases.cmake: ctest registration of every case and corrupted variant.
foreach(part generator optimizer definitions runner)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
if(OCPAUDIT_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cases.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cases.cmake)
endif()
