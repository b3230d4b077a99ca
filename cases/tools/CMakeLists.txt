# Harness tools the case tests need with or without the producers: the corruption
# tool (ocpaudit_corrupt, cases.cmake's corrupted variants) and the number-by-number
# comparison of two solution files (ocpaudit_compare_solutions, the producers'
# reproduction tests).
ocpaudit_test_timeout(timeout_120 120)

add_library(ocpaudit_case_tools STATIC
  src/corruption.cpp
  src/solution_compare.cpp)
add_library(ocpaudit::case_tools ALIAS ocpaudit_case_tools)
target_include_directories(ocpaudit_case_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ocpaudit_case_tools PUBLIC ocpaudit::core PRIVATE fmt::fmt)

add_executable(ocpaudit_corrupt main/corrupt_main.cpp)
target_link_libraries(ocpaudit_corrupt PRIVATE ocpaudit::case_tools ocpaudit::importers CLI11::CLI11 fmt::fmt)

add_executable(ocpaudit_compare_solutions main/compare_main.cpp)
target_link_libraries(ocpaudit_compare_solutions
  PRIVATE ocpaudit::case_tools ocpaudit::importers CLI11::CLI11 fmt::fmt)

if(OCPAUDIT_BUILD_TESTS)
  add_executable(test_case_tools tests/test_corruption.cpp tests/test_solution_compare.cpp)
  target_link_libraries(test_case_tools PRIVATE ocpaudit::case_tools GTest::gtest_main)
  gtest_discover_tests(test_case_tools PROPERTIES LABELS case_tools TIMEOUT ${timeout_120})
endif()
