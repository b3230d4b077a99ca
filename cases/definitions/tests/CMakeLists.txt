add_executable(test_cases_definitions
  test_event_constraints.cpp
  test_load_case.cpp
  test_case_files.cpp
  test_multi_phase.cpp
  test_orbit_events.cpp)
target_link_libraries(test_cases_definitions PRIVATE ocpaudit::cases ocpaudit::core GTest::gtest_main fmt::fmt)
target_compile_definitions(test_cases_definitions PRIVATE
  OCPAUDIT_CASES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
gtest_discover_tests(test_cases_definitions)
