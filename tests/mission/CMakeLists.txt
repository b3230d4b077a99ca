add_executable(test_mission
  test_swingby.cpp
  test_mission_checks.cpp
  test_mission_case.cpp
  test_mission_audit.cpp
  test_chained.cpp
  test_chained_stm.cpp
  test_chained_drift.cpp)
target_link_libraries(test_mission PRIVATE
  ocpaudit::mission ocpaudit::cases ocpaudit::core Boost::headers fmt::fmt GTest::gtest_main)
gtest_discover_tests(test_mission)
