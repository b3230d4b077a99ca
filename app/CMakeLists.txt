find_package(Threads REQUIRED)
configure_file(src/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/ocpaudit/version.hpp @ONLY)
add_executable(ocpaudit src/main.cpp src/check_command.cpp src/problem_options.cpp src/convert_command.cpp src/batch_run.cpp src/output_file.cpp
  src/progress_meter.cpp src/report_command.cpp src/converge_command.cpp)
target_include_directories(ocpaudit PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(ocpaudit PRIVATE ocpaudit::core ocpaudit::importers ocpaudit::checks ocpaudit::audit ocpaudit::reports ocpaudit::cases
  fmt::fmt CLI11::CLI11 Threads::Threads)
