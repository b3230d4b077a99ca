add_library(ocpaudit_core
  src/body.cpp
  src/orbit.cpp
  src/solution.cpp
  src/validate_solution.cpp
  src/input_error.cpp
  src/lgl.cpp
  src/node_sets.cpp
  src/model.cpp
  src/model_registry.cpp
  src/sail2d_polar.cpp
  src/sail3d_spherical.cpp
  src/sail2d_rate.cpp
  src/units.cpp)
add_library(ocpaudit::core ALIAS ocpaudit_core)
target_include_directories(ocpaudit_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ocpaudit_core PUBLIC Eigen3::Eigen PRIVATE Boost::headers fmt::fmt)
