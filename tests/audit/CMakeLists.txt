# The audit pipeline called as a library: audit() on committed reference files
# with their cases, the check registry against README.md, the renderers.
ocpaudit_test_timeout(timeout_120 120)
add_executable(test_audit test_audit_cases.cpp test_check_registry.cpp test_reports.cpp)
target_link_libraries(test_audit PRIVATE ocpaudit::audit ocpaudit::reports ocpaudit::test_support
  nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_audit PRIVATE OCPAUDIT_README="${PROJECT_SOURCE_DIR}/README.md")
gtest_discover_tests(test_audit PROPERTIES TIMEOUT ${timeout_120})
