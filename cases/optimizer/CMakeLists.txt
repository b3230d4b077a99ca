# The reference Legendre pseudospectral optimizer (IPOPT), a producer of
# solution files like any outside optimizer. See README.md.

find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(ocpaudit_optimizer STATIC
  src/ps_transfer.cpp
  src/pseudospectral.cpp)
add_library(ocpaudit::optimizer ALIAS ocpaudit_optimizer)
target_include_directories(ocpaudit_optimizer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ocpaudit_optimizer
  PUBLIC ocpaudit::core
  PRIVATE PkgConfig::IPOPT fmt::fmt)

add_executable(ocpaudit_optimize tools/optimize_main.cpp)
target_link_libraries(ocpaudit_optimize PRIVATE ocpaudit::optimizer ocpaudit::importers CLI11::CLI11 fmt::fmt)
