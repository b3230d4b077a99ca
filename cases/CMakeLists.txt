# optimizer/: the reference Legendre pseudospectral optimizer (IPOPT), a producer.
# generator/: the indirect (Pontryagin) reference-solution generator and the
#             corruption tool, both programs.
# definitions/: the case-definition library (case files, event constraints).
# runner/: the ctest driver that runs ocpaudit on a case and asserts its verdict.
# cases.cmake: ctest registration of every case and corrupted variant.
# Reproduction of a committed file, shared by generator/ and optimizer/:
# <prefix>.<verb>.<tag> (fixture setup) runs the producing command given after
# the named arguments with --output <produced>; <prefix>.reproduce.<tag> compares
# <produced> with cases/<file> number by number (ocpaudit_compare_solutions).
function(ocpaudit_add_reproduction prefix verb tag file produced tolerance labels timeout)
  add_test(NAME ${prefix}.${verb}.${tag} COMMAND ${ARGN} --output ${produced})
  add_test(NAME ${prefix}.reproduce.${tag}
    COMMAND ocpaudit_compare_solutions ${PROJECT_SOURCE_DIR}/cases/${file} ${produced} --tolerance ${tolerance})
  set_tests_properties(${prefix}.${verb}.${tag} PROPERTIES
    LABELS "${labels}" TIMEOUT ${timeout} FIXTURES_SETUP ${prefix}_${tag})
  set_tests_properties(${prefix}.reproduce.${tag} PROPERTIES
    LABELS "${labels}" TIMEOUT 60 FIXTURES_REQUIRED ${prefix}_${tag})
endfunction()

foreach(part generator optimizer definitions runner)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
if(OCPAUDIT_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cases.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cases.cmake)
endif()
