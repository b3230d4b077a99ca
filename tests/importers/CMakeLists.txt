ocpaudit_test_timeout(timeout_120 120)
ocpaudit_test_timeout(timeout_900 900)
add_library(ocpaudit_test_mat_files STATIC mat_files.cpp)
target_include_directories(ocpaudit_test_mat_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ocpaudit_test_mat_files PUBLIC ocpaudit::core PkgConfig::matio)

# The numbers of a reference solution in the other producers' layouts
# (fixtures/make_fixtures.sh makes the committed fixtures with it).
add_executable(ocpaudit_fixture_export fixture_export.cpp)
target_link_libraries(ocpaudit_fixture_export PRIVATE ocpaudit_test_mat_files ocpaudit::importers fmt::fmt)

add_executable(test_importers
  test_files.cpp
  test_valid_files.cpp
  test_malformed_files.cpp
  test_sandbox.cpp
  test_sandbox_worker.cpp
  test_sandbox_supervisor.cpp
  test_hostile_files.cpp
  test_reader_registry.cpp
  test_other_formats.cpp
  test_fuzz_regressions.cpp)
# NOTE: the tests reach into importers/src for the RAII HDF5 handle (to write
# malformed files), the sandbox and the codec, which have no public header.
target_include_directories(test_importers PRIVATE ${PROJECT_SOURCE_DIR}/importers/src)
target_link_libraries(test_importers PRIVATE
  ocpaudit::importers ocpaudit_test_mat_files hdf5::hdf5 fmt::fmt nlohmann_json::nlohmann_json GTest::gmock GTest::gtest_main)
target_compile_definitions(test_importers PRIVATE OCPAUDIT_SHARED_DIR="${OCPAUDIT_SHARED_DIR}"
  OCPAUDIT_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  OCPAUDIT_FUZZ_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regressions")
gtest_discover_tests(test_importers
  TEST_FILTER "-hostile_files.*:solution_reader_process.hostile_*"
  PROPERTIES TIMEOUT ${timeout_120} LABELS importers)
# NOTE: a hanging file costs its whole 5 s timeout; the reproducers that hang
# HDF5 1.10.8 are few, so the suite stays far below this bound.
gtest_discover_tests(test_importers
  TEST_FILTER "hostile_files.*:solution_reader_process.hostile_*"
  PROPERTIES TIMEOUT ${timeout_900} LABELS "importers;hostile")
