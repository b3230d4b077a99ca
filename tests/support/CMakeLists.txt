# Test solutions with exactly known properties, shared by tests and benchmarks.
add_library(ocpaudit_test_support INTERFACE)
add_library(ocpaudit::test_support ALIAS ocpaudit_test_support)
target_include_directories(ocpaudit_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ocpaudit_test_support INTERFACE ocpaudit::core ocpaudit::importers)
target_compile_definitions(ocpaudit_test_support INTERFACE OCPAUDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
