ocpaudit_test_timeout(timeout_120 120)
ocpaudit_test_timeout(timeout_240 240)
add_executable(test_checks test_checks.cpp)
target_link_libraries(test_checks PRIVATE ocpaudit::checks ocpaudit::reports ocpaudit::test_support nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(test_checks PROPERTIES TIMEOUT ${timeout_120})

# Costates reconstructed for primal-only files: the committed extremals with their
# costates removed, corrupted controls, the Mayer scale and sign rule.
add_executable(test_costate_reconstruction test_costate_reconstruction.cpp)
target_link_libraries(test_costate_reconstruction PRIVATE ocpaudit::checks ocpaudit::audit ocpaudit::cases
  ocpaudit::case_tools ocpaudit::test_support GTest::gtest_main)
gtest_discover_tests(test_costate_reconstruction PROPERTIES TIMEOUT ${timeout_240})

# An exact 3-D extremal (sail3d-spherical) integrated in the test, and its single defects.
add_executable(test_sail3d_extremal test_sail3d_extremal.cpp)
target_link_libraries(test_sail3d_extremal PRIVATE ocpaudit::checks ocpaudit::propagator GTest::gtest_main)
gtest_discover_tests(test_sail3d_extremal PROPERTIES TIMEOUT ${timeout_240})
