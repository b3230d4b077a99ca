add_executable(test_checks test_checks.cpp)
target_link_libraries(test_checks PRIVATE ocpaudit::checks ocpaudit::reports ocpaudit::test_support nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(test_checks PROPERTIES TIMEOUT 120)
