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

if(OCPAUDIT_BUILD_TESTS)
  # Reproduction of every committed reference: regenerate into the build tree
  # (fixture setup), then compare number by number with the committed file.
  # NOTE: 1e-9 absolute. On this build the regenerated file is bit-identical; on
  # another compiler or libm, rounding moves the Newton iterate within its noise
  # floor: converged attempts from different scan seeds differ by up to 2e-11 in
  # lambda(0), and rerunning with a 10x tighter step tolerance (1e-14) moves the
  # node values by at most 1.3e-10 (costates of the rendezvous, |lambda| ~ 46).
  # 1e-9 is above both, and far below every defect ocpaudit_corrupt introduces.
  set(ocpaudit_reproduction_tolerance 1e-9)
  set(ocpaudit_references
    "earth-mars-flyby|16|earth_mars_flyby/flyby_16.h5"
    "earth-mars-flyby|40|earth_mars_flyby/flyby_40.h5"
    "earth-mars-rendezvous|40|earth_mars_rendezvous/rendezvous_40.h5"
    "earth-mars-rendezvous|60|earth_mars_rendezvous/rendezvous_60.h5"
    "mars-earth-rendezvous|40|mars_earth_rendezvous/rendezvous_40.h5")
  set(regenerated_dir ${CMAKE_CURRENT_BINARY_DIR}/regenerated)
  file(MAKE_DIRECTORY ${regenerated_dir})
  foreach(reference IN LISTS ocpaudit_references)
    string(REPLACE "|" ";" fields "${reference}")
    list(GET fields 0 problem)
    list(GET fields 1 nodes)
    list(GET fields 2 file)
    string(REPLACE "/" "." tag "${file}")
    string(REPLACE ".h5" "" tag "${tag}")
    string(REPLACE "/" "_" regenerated "${file}")
    ocpaudit_add_reproduction(generator regenerate ${tag} ${file} ${regenerated_dir}/${regenerated}
      ${ocpaudit_reproduction_tolerance} generator 120 ocpaudit_generate ${problem} --nodes ${nodes})
  endforeach()

  add_executable(test_generator
    ${PROJECT_SOURCE_DIR}/tests/generator/test_extremal.cpp
    ${PROJECT_SOURCE_DIR}/tests/generator/test_reference.cpp
    ${PROJECT_SOURCE_DIR}/tests/generator/test_corruption.cpp
    ${PROJECT_SOURCE_DIR}/tests/generator/test_solution_compare.cpp)
  target_link_libraries(test_generator PRIVATE ocpaudit::generator ocpaudit::importers GTest::gtest_main)
  target_compile_definitions(test_generator PRIVATE
    OCPAUDIT_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
    OCPAUDIT_SHARED_DIR="${OCPAUDIT_SHARED_DIR}")
  gtest_discover_tests(test_generator PROPERTIES LABELS generator TIMEOUT 120)
endif()
