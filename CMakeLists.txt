cmake_minimum_required(VERSION 3.25)
project(ocpaudit VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(ocpaudit_top_level ON)
else()
  set(ocpaudit_top_level OFF)
endif()
option(OCPAUDIT_BUILD_TESTS "Build the GoogleTest suite and the cases" ${ocpaudit_top_level})
option(OCPAUDIT_BUILD_BENCHMARKS "Build the Google Benchmark targets" ${ocpaudit_top_level})
option(OCPAUDIT_BUILD_PRODUCERS "Build the reference producers (producers/: the IPOPT optimizer, the indirect generator) and their reruns" ON)

# NOTE: every test's TIMEOUT is a guard against a hang, set at the speed of a
# normal build. Under ASan+UBSan at -O1 (tools/sanitize.sh) the same tests run
# 7 to 30 times slower (measured 2026-12-17, test_generator: 1.6 s -> 49 s,
# 63 s -> 428 s), so that build multiplies every TIMEOUT by this factor rather
# than dropping a test or a check. Default 1: no other build changes.
set(OCPAUDIT_TEST_TIMEOUT_SCALE 1 CACHE STRING "Factor on every test's TIMEOUT (tools/sanitize.sh sets it)")
# ocpaudit_test_timeout(VAR SECONDS): VAR = SECONDS * OCPAUDIT_TEST_TIMEOUT_SCALE.
function(ocpaudit_test_timeout var seconds)
  math(EXPR scaled "${seconds} * ${OCPAUDIT_TEST_TIMEOUT_SCALE}")
  set(${var} ${scaled} PARENT_SCOPE)
endfunction()

option(OCPAUDIT_BUILD_FUZZERS "Build the libFuzzer targets (fuzz/; clang only)" OFF)
if(OCPAUDIT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OCPAUDIT_BUILD_FUZZERS needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # NOTE: every library the targets reach is instrumented for coverage and the
  # sanitizers; UB stops the run (no recovery), so it counts as a finding.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode arkode kinsol nvecserial)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

add_compile_options(-Wall -Wextra)

add_subdirectory(core)
add_subdirectory(importers)
add_subdirectory(propagator)
add_subdirectory(checks)
add_subdirectory(mission)
add_subdirectory(audit)
add_subdirectory(reports)
add_subdirectory(app)

# Directory holding the CEO's shared material (solution-format.md, samples/,
# hostile-hdf5/). Tests that need it skip with a message when it is absent.
set(OCPAUDIT_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Optional shared test material")

if(OCPAUDIT_BUILD_TESTS OR OCPAUDIT_BUILD_BENCHMARKS)
  add_subdirectory(tests/support)
endif()
if(OCPAUDIT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
# The case tools are programs; the cases register ctest tests only when
# OCPAUDIT_BUILD_TESTS is on. The producers of the reference files (IPOPT) are
# optional: without them the auditor and every case test build and run.
add_subdirectory(cases)
if(OCPAUDIT_BUILD_PRODUCERS)
  add_subdirectory(producers)
else()
  include(producers/skipped.cmake)
endif()
if(OCPAUDIT_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(OCPAUDIT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
