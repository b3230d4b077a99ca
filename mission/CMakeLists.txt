# Multi-phase mission checks: zero-sphere patched-conic swingby geometry
# (Stevens 2002, III.D.3) and the knot checks of docs/solution-format.md.
add_library(ocpaudit_mission
  src/swingby.cpp
  src/mission_settings.cpp
  src/mission_checks.cpp
  src/corner_conditions.cpp
  src/knot_jumps.cpp
  src/encounter_misses.cpp
  src/chained_drift.cpp
  src/mission_audit.cpp)
add_library(ocpaudit::mission ALIAS ocpaudit_mission)
target_include_directories(ocpaudit_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# NOTE: checks gives check_result, the plain-data outcome every check returns.
target_link_libraries(ocpaudit_mission
  PUBLIC ocpaudit::core ocpaudit::checks ocpaudit::propagator Eigen3::Eigen
  PRIVATE Boost::headers fmt::fmt)
