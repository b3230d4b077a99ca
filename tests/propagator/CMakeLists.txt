add_executable(test_propagator test_interpolants.cpp test_integrators.cpp test_propagate.cpp)
target_link_libraries(test_propagator PRIVATE ocpaudit::propagator ocpaudit::core GTest::gtest_main)
gtest_discover_tests(test_propagator)
