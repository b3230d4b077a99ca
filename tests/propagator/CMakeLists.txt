add_executable(test_propagator test_interpolants.cpp test_phase_polynomial.cpp test_piecewise_chebyshev.cpp
  test_integrators.cpp test_propagate.cpp test_time_budget.cpp test_small_nvector.cpp
  test_small_dense_solver.cpp test_inline_state.cpp)
# The internal piecewise_chebyshev, small_nvector, small_dense_solver, inline_state and SUNDIALS integrators
# (propagator/src) are tested directly.
target_include_directories(test_propagator PRIVATE ${PROJECT_SOURCE_DIR}/propagator/src)
# Separate binary: it replaces the global operator new.
add_executable(test_propagator_allocation test_no_allocation.cpp)
target_link_libraries(test_propagator_allocation PRIVATE ocpaudit::propagator ocpaudit::core GTest::gtest_main)
gtest_discover_tests(test_propagator_allocation)
target_link_libraries(test_propagator PRIVATE ocpaudit::propagator ocpaudit::core GTest::gtest_main fmt::fmt
  SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
gtest_discover_tests(test_propagator)
