add_library(ocpaudit_propagator
  src/barycentric_lagrange.cpp
  src/time_budget.cpp
  src/phase_polynomial.cpp
  src/piecewise_chebyshev.cpp
  src/control_interpolant.cpp
  src/interpolant_factory.cpp
  src/interpolant_cache.cpp
  src/lagrange_interpolant.cpp
  src/linear_interpolant.cpp
  src/pchip_interpolant.cpp
  src/cubic_spline_interpolant.cpp
  src/steering_interpolant.cpp
  src/integrator_factory.cpp
  src/odeint_integrator.cpp
  src/cvode_integrator.cpp
  src/arkode_integrator.cpp
  src/small_nvector.cpp
  src/small_dense_solver.cpp
  src/propagate.cpp
  src/chained_propagation.cpp
  src/state_transition.cpp)
add_library(ocpaudit::propagator ALIAS ocpaudit_propagator)
target_include_directories(ocpaudit_propagator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ocpaudit_propagator
  PUBLIC ocpaudit::core Eigen3::Eigen
  PRIVATE Boost::headers fmt::fmt
          SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial
          SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense SUNDIALS::sunnonlinsolfixedpoint)
