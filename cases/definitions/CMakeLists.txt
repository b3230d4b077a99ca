find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(MUPARSER IMPORTED_TARGET muparser)
endif()
if(TARGET PkgConfig::MUPARSER)
  set(ocpaudit_muparser PkgConfig::MUPARSER)
else()
  find_library(MUPARSER_LIBRARY NAMES muparser REQUIRED)
  find_path(MUPARSER_INCLUDE_DIR NAMES muParser.h REQUIRED)
  add_library(ocpaudit_muparser_lib UNKNOWN IMPORTED)
  set_target_properties(ocpaudit_muparser_lib PROPERTIES
    IMPORTED_LOCATION ${MUPARSER_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${MUPARSER_INCLUDE_DIR})
  set(ocpaudit_muparser ocpaudit_muparser_lib)
endif()

add_library(ocpaudit_cases
  src/event_constraint.cpp
  src/event_variables.cpp
  src/event_functions.cpp
  src/event_program.cpp
  src/load_case.cpp
  src/check_event_constraints.cpp)
add_library(ocpaudit::cases ALIAS ocpaudit_cases)
target_include_directories(ocpaudit_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# NOTE: the checks library gives check_result and the threshold names a case
# file may set, so the names live in one place (audit_settings.cpp); mission
# gives the mission_settings a case file's /mission section fills.
target_link_libraries(ocpaudit_cases
  PUBLIC ocpaudit::core ocpaudit::checks ocpaudit::mission Eigen3::Eigen
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json ${ocpaudit_muparser})

if(OCPAUDIT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
