# NOTE: matio (Debian libmatio-dev) reads MAT-files of versions 5 to 7.3; it
# ships a pkg-config file, no CMake package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(matio REQUIRED IMPORTED_TARGET GLOBAL matio)
find_package(ZLIB REQUIRED)

add_library(ocpaudit_importers
  src/hdf5_handle.cpp
  src/sandbox.cpp
  src/sandbox_supervisor.cpp
  src/sandbox_support.cpp
  src/sandbox_worker.cpp
  src/solution_codec.cpp
  src/reader_registry.cpp
  src/mat_reader.cpp
  src/csv_reader.cpp
  src/solution_reader.cpp
  src/solution_writer.cpp)
add_library(ocpaudit::importers ALIAS ocpaudit_importers)
target_include_directories(ocpaudit_importers
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ocpaudit_importers
  PUBLIC ocpaudit::core
  PRIVATE hdf5::hdf5 PkgConfig::matio ZLIB::ZLIB fmt::fmt nlohmann_json::nlohmann_json)
