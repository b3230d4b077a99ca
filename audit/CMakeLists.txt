# The audit pipeline: node checks, mission checks and chained propagation, a
# case's checks, one verdict, and the report document the renderers print.
add_library(ocpaudit_audit src/audit.cpp src/audit_document.cpp src/check_catalog.cpp src/plot_collection.cpp)
add_library(ocpaudit::audit ALIAS ocpaudit_audit)
target_include_directories(ocpaudit_audit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# NOTE: cases gives case_definition and check_case (its target is defined later
# in the root CMakeLists; a target name resolves at generation, so order is free).
target_link_libraries(ocpaudit_audit
  PUBLIC ocpaudit::checks ocpaudit::mission ocpaudit::cases ocpaudit::core
  PRIVATE Eigen3::Eigen)
