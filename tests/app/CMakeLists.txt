# NOTE: script (util-linux) gives a command a pseudo-terminal: the progress meter's terminal test.
ocpaudit_test_timeout(timeout_60 60)
ocpaudit_test_timeout(timeout_120 120)
find_program(OCPAUDIT_SCRIPT NAMES script DOC "util-linux script, a pty for the progress test")
if(NOT OCPAUDIT_SCRIPT)
  set(OCPAUDIT_SCRIPT "")
endif()

add_executable(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE ocpaudit::importers nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_cli PRIVATE OCPAUDIT_EXE="$<TARGET_FILE:ocpaudit>"
  OCPAUDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" OCPAUDIT_SHARED_DIR="${OCPAUDIT_SHARED_DIR}")
add_dependencies(test_cli ocpaudit)
gtest_discover_tests(test_cli PROPERTIES TIMEOUT ${timeout_120})

add_executable(test_cli_mission test_cli_mission.cpp)
target_link_libraries(test_cli_mission PRIVATE ocpaudit::importers ocpaudit::mission Boost::headers
  nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_cli_mission PRIVATE OCPAUDIT_EXE="$<TARGET_FILE:ocpaudit>")
add_dependencies(test_cli_mission ocpaudit)
gtest_discover_tests(test_cli_mission PROPERTIES TIMEOUT ${timeout_120})

add_executable(test_cli_formats test_cli_formats.cpp)
target_link_libraries(test_cli_formats PRIVATE ocpaudit::importers nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_cli_formats PRIVATE OCPAUDIT_EXE="$<TARGET_FILE:ocpaudit>"
  OCPAUDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_formats ocpaudit)
gtest_discover_tests(test_cli_formats PROPERTIES TIMEOUT ${timeout_120} LABELS formats)

add_executable(test_cli_batch test_cli_batch.cpp)
target_link_libraries(test_cli_batch PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
# NOTE: OCPAUDIT_XMLLINT is found by tests/reports (configured before app).
target_compile_definitions(test_cli_batch PRIVATE OCPAUDIT_EXE="$<TARGET_FILE:ocpaudit>"
  OCPAUDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" OCPAUDIT_XMLLINT="${OCPAUDIT_XMLLINT}")
add_dependencies(test_cli_batch ocpaudit)
gtest_discover_tests(test_cli_batch PROPERTIES TIMEOUT ${timeout_120})

add_executable(test_cli_report test_cli_report.cpp)
target_link_libraries(test_cli_report PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_cli_report PRIVATE OCPAUDIT_EXE="$<TARGET_FILE:ocpaudit>"
  OCPAUDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_report ocpaudit)
gtest_discover_tests(test_cli_report PROPERTIES TIMEOUT ${timeout_120})

add_executable(test_cli_converge test_cli_converge.cpp)
target_link_libraries(test_cli_converge PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_cli_converge PRIVATE OCPAUDIT_EXE="$<TARGET_FILE:ocpaudit>"
  OCPAUDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" OCPAUDIT_SCRIPT="${OCPAUDIT_SCRIPT}")
add_dependencies(test_cli_converge ocpaudit)
gtest_discover_tests(test_cli_converge PROPERTIES TIMEOUT ${timeout_120})

# NOTE: the meter is part of the executable, not of a library: its source is compiled in.
add_executable(test_progress_meter test_progress_meter.cpp ${PROJECT_SOURCE_DIR}/app/src/progress_meter.cpp)
target_include_directories(test_progress_meter PRIVATE ${PROJECT_SOURCE_DIR}/app/src)
target_link_libraries(test_progress_meter PRIVATE fmt::fmt Threads::Threads GTest::gtest_main)
gtest_discover_tests(test_progress_meter PROPERTIES TIMEOUT ${timeout_60})
