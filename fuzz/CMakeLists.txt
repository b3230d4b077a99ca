# libFuzzer targets (OCPAUDIT_BUILD_FUZZERS, clang only; the top-level
# CMakeLists instruments every library with -fsanitize=fuzzer-no-link,address,undefined).
# fuzz/run_fuzzers.sh BUILD_DIR SECONDS_EACH runs them; fuzz/README.md says how.

set(ocpaudit_fuzz_targets hdf5_reader reply_decoder case_loader mat_reader csv_reader)
foreach(target IN LISTS ocpaudit_fuzz_targets)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  # NOTE: the HDF5 and reply targets reach the raw reader, the codec and the
  # reply framing, which have no public header (as tests/importers does).
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/importers/src)
  target_link_libraries(fuzz_${target} PRIVATE ocpaudit::importers hdf5::hdf5)
endforeach()
target_link_libraries(fuzz_case_loader PRIVATE ocpaudit::cases)

add_executable(fuzz_make_reply_seeds make_reply_seeds.cpp)
target_include_directories(fuzz_make_reply_seeds PRIVATE ${PROJECT_SOURCE_DIR}/importers/src)
target_link_libraries(fuzz_make_reply_seeds PRIVATE ocpaudit::importers hdf5::hdf5)

add_custom_target(ocpaudit_fuzzers DEPENDS
  fuzz_hdf5_reader fuzz_reply_decoder fuzz_case_loader fuzz_mat_reader fuzz_csv_reader fuzz_make_reply_seeds)
