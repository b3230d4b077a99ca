add_executable(bench_propagator bench_propagator.cpp)
# The flyby phase builder is shared with the propagator tests.
target_include_directories(bench_propagator PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/propagator)
target_link_libraries(bench_propagator PRIVATE ocpaudit::propagator ocpaudit::core benchmark::benchmark fmt::fmt)
