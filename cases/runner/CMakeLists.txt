add_library(ocpaudit_case_runner_lib STATIC src/spawn.cpp src/expectation.cpp)
target_include_directories(ocpaudit_case_runner_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ocpaudit_case_runner_lib PUBLIC nlohmann_json::nlohmann_json PRIVATE fmt::fmt)

add_executable(ocpaudit_case_runner src/main.cpp)
target_link_libraries(ocpaudit_case_runner PRIVATE ocpaudit_case_runner_lib ocpaudit::cases fmt::fmt CLI11::CLI11)

if(OCPAUDIT_BUILD_TESTS)
  add_executable(test_case_runner tests/test_case_runner.cpp)
  target_link_libraries(test_case_runner PRIVATE ocpaudit_case_runner_lib GTest::gtest_main)
  gtest_discover_tests(test_case_runner)
endif()
