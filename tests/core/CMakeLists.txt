add_executable(test_core test_lgl.cpp test_node_sets.cpp test_sail2d_polar.cpp test_dynamics_jacobian.cpp test_validate_solution.cpp test_sail3d_spherical.cpp test_sail2d_rate.cpp test_orbit.cpp)
target_link_libraries(test_core PRIVATE ocpaudit::core GTest::gtest_main)
gtest_discover_tests(test_core)
