# The indirect (Pontryagin) reference-solution generator, the corruption tool and
# the comparison tool behind the reproduction tests. See README.md.

add_library(ocpaudit_generator STATIC
  src/extremal.cpp
  src/transfer_problem.cpp
  src/shooting.cpp
  src/direction_scan.cpp
  src/reference_solution.cpp
  src/corruption.cpp
  src/solution_compare.cpp)
add_library(ocpaudit::generator ALIAS ocpaudit_generator)
target_include_directories(ocpaudit_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ocpaudit_generator
  PUBLIC ocpaudit::core
  PRIVATE Boost::headers SUNDIALS::kinsol fmt::fmt)

add_executable(ocpaudit_generate tools/generate_main.cpp)
target_link_libraries(ocpaudit_generate PRIVATE ocpaudit::generator ocpaudit::importers CLI11::CLI11 fmt::fmt)

add_executable(ocpaudit_corrupt tools/corrupt_main.cpp)
target_link_libraries(ocpaudit_corrupt PRIVATE ocpaudit::generator ocpaudit::importers CLI11::CLI11 fmt::fmt)

add_executable(ocpaudit_compare_solutions tools/compare_main.cpp)
target_link_libraries(ocpaudit_compare_solutions
  PRIVATE ocpaudit::generator ocpaudit::importers CLI11::CLI11 fmt::fmt)
