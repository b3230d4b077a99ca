add_executable(bench_memory bench_memory.cpp)
target_link_libraries(bench_memory PRIVATE ocpaudit::importers ocpaudit::audit ocpaudit::reports fmt::fmt)
