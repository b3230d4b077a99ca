# Renderers of the audit document (audit/audit_document.hpp), one file per
# format and one line each in src/renderer_registry.cpp; the input's SHA-256.
add_library(ocpaudit_reports src/renderer_registry.cpp src/text_renderer.cpp src/json_renderer.cpp src/junit_renderer.cpp src/sha256.cpp)
add_library(ocpaudit::reports ALIAS ocpaudit_reports)
target_include_directories(ocpaudit_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ocpaudit_reports PUBLIC ocpaudit::audit
  PRIVATE ocpaudit::core Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json OpenSSL::Crypto)
