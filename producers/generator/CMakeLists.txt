# The indirect (Pontryagin) reference-solution generator. See README.md.
ocpaudit_test_timeout(timeout_120 120)

add_library(ocpaudit_generator STATIC
  src/extremal.cpp
  src/transfer_problem.cpp
  src/shooting.cpp
  src/direction_scan.cpp
  src/reference_solution.cpp
  src/newton_solve.cpp
  src/spherical_extremal.cpp
  src/orbit_transfer_problem.cpp
  src/orbit_reference.cpp
  src/double_rendezvous.cpp)
add_library(ocpaudit::generator ALIAS ocpaudit_generator)
target_include_directories(ocpaudit_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ocpaudit_generator
  PUBLIC ocpaudit::core
  PRIVATE Boost::headers SUNDIALS::kinsol fmt::fmt)

add_executable(ocpaudit_generate tools/generate_main.cpp)
target_link_libraries(ocpaudit_generate PRIVATE ocpaudit::generator ocpaudit::importers CLI11::CLI11 fmt::fmt)

include(${CMAKE_CURRENT_SOURCE_DIR}/reruns.cmake)

if(OCPAUDIT_BUILD_TESTS AND TARGET ocpaudit_compare_solutions)
  set(regenerated_dir ${CMAKE_CURRENT_BINARY_DIR}/regenerated)
  file(MAKE_DIRECTORY ${regenerated_dir})
  foreach(reference IN LISTS ocpaudit_references)
    string(REPLACE "|" ";" fields "${reference}")
    list(GET fields 0 problem)
    list(GET fields 1 nodes)
    list(GET fields 2 file)
    set(more "")
    list(LENGTH fields field_count)
    if(field_count GREATER 3)
      list(GET fields 3 more)
      separate_arguments(more UNIX_COMMAND "${more}")
    endif()
    ocpaudit_reference_tag(tag ${file})
    string(REPLACE "/" "_" regenerated "${file}")
    ocpaudit_add_reproduction(generator regenerate ${tag} ${file} ${regenerated_dir}/${regenerated}
      ${ocpaudit_reproduction_tolerance} generator 120 ocpaudit_generate ${problem} --nodes ${nodes} ${more})
  endforeach()
endif()

if(OCPAUDIT_BUILD_TESTS)
  add_executable(test_generator
    ${PROJECT_SOURCE_DIR}/tests/generator/test_extremal.cpp
    ${PROJECT_SOURCE_DIR}/tests/generator/test_reference.cpp
    ${PROJECT_SOURCE_DIR}/tests/generator/test_orbit_reference.cpp
    ${PROJECT_SOURCE_DIR}/tests/generator/test_double_rendezvous.cpp)
  target_link_libraries(test_generator PRIVATE ocpaudit::generator ocpaudit::case_tools ocpaudit::importers
    GTest::gtest_main)
  target_compile_definitions(test_generator PRIVATE
    OCPAUDIT_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
    OCPAUDIT_SHARED_DIR="${OCPAUDIT_SHARED_DIR}")
  gtest_discover_tests(test_generator PROPERTIES LABELS generator TIMEOUT ${timeout_120})
endif()

# The measurements behind README.md's "3-D problems" (not built by default):
# cmake --build build --target ocpaudit_generator_study_3d, then run it with
# earth-mars-rendezvous-3d and one of variants, nu, thesis, steps, seeds (or all).
add_executable(ocpaudit_generator_study_3d EXCLUDE_FROM_ALL study/study_3d.cpp)
target_link_libraries(ocpaudit_generator_study_3d PRIVATE ocpaudit::generator fmt::fmt)

# The measurements behind README.md's "3-D double rendezvous" (not built by default).
add_executable(ocpaudit_generator_study_double_rendezvous EXCLUDE_FROM_ALL study/study_double_rendezvous.cpp)
target_link_libraries(ocpaudit_generator_study_double_rendezvous PRIVATE ocpaudit::generator fmt::fmt)
