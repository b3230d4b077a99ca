# The reference Legendre pseudospectral optimizer (IPOPT), a producer of
# solution files like any outside optimizer. See README.md.
#
# Two libraries, so the split is enforced by the link graph:
# ocpaudit::optimizer_transcription (src/transcription/): the model-generic LGL
#   transcription, the covector mapping with closure, meshes, p refinement, the one
#   acceptance rule and the steering-law derivatives by model id (control_jacobians.hpp);
#   no heuristic of any model (it never links the other);
# ocpaudit::optimizer: the fixed-mesh stages (fixed_mesh.cpp) and the sail heuristics
#   (src/sail_heuristics/: switch knots, turn brackets, wrap knots, primer brackets),
#   the thesis problems and the minimum-beta search.
ocpaudit_test_timeout(timeout_30 30)
ocpaudit_test_timeout(timeout_120 120)

find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(ocpaudit_optimizer_transcription STATIC
  src/transcription/acceptance.cpp
  src/transcription/control_jacobians.cpp
  src/transcription/costate_closure.cpp
  src/transcription/mesh_tools.cpp
  src/transcription/ps_segments.cpp
  src/transcription/pseudospectral.cpp
  src/transcription/sail2d_polar_control_jacobian.cpp
  src/transcription/sail2d_rate_control_jacobian.cpp)
add_library(ocpaudit::optimizer_transcription ALIAS ocpaudit_optimizer_transcription)
target_include_directories(ocpaudit_optimizer_transcription PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ocpaudit_optimizer_transcription
  PUBLIC ocpaudit::core
  PRIVATE ocpaudit::propagator PkgConfig::IPOPT Boost::headers fmt::fmt)

add_library(ocpaudit_optimizer STATIC
  src/fixed_mesh.cpp
  src/minimum_lightness.cpp
  src/ps_problems.cpp
  src/sail_heuristics/primer_brackets.cpp
  src/sail_heuristics/switch_knots.cpp
  src/sail_heuristics/switch_moves.cpp
  src/sail_heuristics/wrap_knots.cpp)
add_library(ocpaudit::optimizer ALIAS ocpaudit_optimizer)
target_include_directories(ocpaudit_optimizer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ocpaudit_optimizer
  PUBLIC ocpaudit::optimizer_transcription ocpaudit::core
  PRIVATE ocpaudit::propagator Boost::headers fmt::fmt)

add_executable(ocpaudit_optimize tools/optimize_main.cpp)
target_link_libraries(ocpaudit_optimize PRIVATE ocpaudit::optimizer ocpaudit::importers CLI11::CLI11 fmt::fmt)

include(${CMAKE_CURRENT_SOURCE_DIR}/reruns.cmake)

if(OCPAUDIT_BUILD_TESTS)
  foreach(args IN LISTS ocpaudit_optimizer_usage_errors)
    string(MAKE_C_IDENTIFIER "${args}" id)
    add_test(NAME optimizer.usage_exits_2.${id}
      COMMAND sh -c "\"$0\" ${args} >/dev/null 2>&1; test $? -eq 2" $<TARGET_FILE:ocpaudit_optimize>)
    set_tests_properties(optimizer.usage_exits_2.${id} PROPERTIES LABELS optimizer TIMEOUT ${timeout_30})
  endforeach()
endif()

if(OCPAUDIT_BUILD_TESTS AND TARGET ocpaudit_compare_solutions)
  set(rerun_dir ${CMAKE_CURRENT_BINARY_DIR}/rerun)
  file(MAKE_DIRECTORY ${rerun_dir})
  foreach(entry IN LISTS ocpaudit_optimizer_files)
    string(REPLACE "|" ";" fields "${entry}")
    list(GET fields 0 problem)
    list(GET fields 1 options)
    list(GET fields 2 file)
    list(GET fields 3 timeout)
    list(GET fields 4 labels)
    string(REPLACE "," ";" labels "${labels}")
    separate_arguments(options UNIX_COMMAND "${options}")
    get_filename_component(stem ${file} NAME_WE)
    ocpaudit_add_reproduction(optimizer rerun ${stem} ${file} ${rerun_dir}/${stem}.h5
      ${ocpaudit_optimizer_tolerance} "${labels}" ${timeout} ocpaudit_optimize ${problem} ${options})
  endforeach()
endif()

if(OCPAUDIT_BUILD_TESTS)
  add_executable(test_optimizer
    ${PROJECT_SOURCE_DIR}/tests/optimizer/test_pseudospectral.cpp
    ${PROJECT_SOURCE_DIR}/tests/optimizer/test_control_jacobians.cpp)
  target_link_libraries(test_optimizer PRIVATE ocpaudit::optimizer ocpaudit::importers GTest::gtest_main)
  target_compile_definitions(test_optimizer PRIVATE OCPAUDIT_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
  gtest_discover_tests(test_optimizer PROPERTIES LABELS optimizer TIMEOUT ${timeout_120})
  add_executable(test_minimum_lightness ${PROJECT_SOURCE_DIR}/tests/optimizer/test_minimum_lightness.cpp)
  target_link_libraries(test_minimum_lightness PRIVATE ocpaudit::optimizer GTest::gtest_main)
  gtest_discover_tests(test_minimum_lightness PROPERTIES LABELS optimizer TIMEOUT ${timeout_120})
endif()
