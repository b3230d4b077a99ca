add_library(ocpaudit_reports src/text_report.cpp src/json_report.cpp src/sha256.cpp)
add_library(ocpaudit::reports ALIAS ocpaudit_reports)
target_include_directories(ocpaudit_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ocpaudit_reports PUBLIC ocpaudit::checks ocpaudit::mission
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json OpenSSL::Crypto)
