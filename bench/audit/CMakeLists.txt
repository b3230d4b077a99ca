add_executable(bench_audit bench_audit.cpp)
target_link_libraries(bench_audit PRIVATE ocpaudit::checks ocpaudit::audit ocpaudit::reports ocpaudit::test_support benchmark::benchmark)
