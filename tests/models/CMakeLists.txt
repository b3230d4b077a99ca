# The conformance suite: one test body over every registered model.
add_executable(test_models test_model_conformance.cpp)
target_link_libraries(test_models PRIVATE ocpaudit::core ocpaudit::propagator Eigen3::Eigen GTest::gtest_main)
gtest_discover_tests(test_models)
