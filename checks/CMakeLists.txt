add_library(ocpaudit_checks
  src/check_result.cpp
  src/audit_settings.cpp
  src/check_registry.cpp
  src/audit.cpp
  src/feasibility.cpp
  src/control_bounds.cpp
  src/hamiltonian_checks.cpp
  src/second_order.cpp
  src/steering_law.cpp
  src/adjoint.cpp
  src/costate_reconstruction.cpp
  src/costate_reconstruction_check.cpp)
add_library(ocpaudit::checks ALIAS ocpaudit_checks)
target_include_directories(ocpaudit_checks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ocpaudit_checks PUBLIC ocpaudit::core ocpaudit::propagator PRIVATE fmt::fmt)
