add_executable(test_mission
  test_swingby.cpp
  test_mission_checks.cpp
  test_mission_case.cpp
  test_mission_audit.cpp
  test_chained.cpp
  test_chained_stm.cpp
  test_chained_drift.cpp
  test_corner_conditions.cpp)
target_link_libraries(test_mission PRIVATE
  ocpaudit::mission ocpaudit::cases ocpaudit::audit ocpaudit::core ocpaudit::test_support Boost::headers fmt::fmt GTest::gtest_main)
gtest_discover_tests(test_mission)
