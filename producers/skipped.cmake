# Included by the root CMakeLists.txt instead of add_subdirectory(producers) when
# OCPAUDIT_BUILD_PRODUCERS is off: names, from the producers' own tables, the
# tests that are then not registered, and why. Nothing here looks for IPOPT.

include(${CMAKE_CURRENT_LIST_DIR}/optimizer/reruns.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/generator/reruns.cmake)

set(ocpaudit_skipped_stems "")
foreach(entry IN LISTS ocpaudit_optimizer_files)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 2 file)
  get_filename_component(stem ${file} NAME_WE)
  list(APPEND ocpaudit_skipped_stems ${stem})
endforeach()
set(ocpaudit_skipped_tags "")
foreach(entry IN LISTS ocpaudit_references)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 2 file)
  ocpaudit_reference_tag(tag ${file})
  list(APPEND ocpaudit_skipped_tags ${tag})
endforeach()
list(LENGTH ocpaudit_skipped_stems n_optimizer)
list(LENGTH ocpaudit_skipped_tags n_generator)
list(LENGTH ocpaudit_optimizer_usage_errors n_usage)
list(JOIN ocpaudit_skipped_stems ", " stems)
list(JOIN ocpaudit_skipped_tags ", " tags)
message(STATUS "producers: OCPAUDIT_BUILD_PRODUCERS is OFF: producers/ not built (no IPOPT search), so the tests "
  "that rerun a producer are not registered: optimizer.rerun.* and optimizer.reproduce.* (${n_optimizer}: ${stems}); "
  "generator.regenerate.* and generator.reproduce.* (${n_generator}: ${tags}); optimizer.usage_exits_2.* (${n_usage}); "
  "the suites test_optimizer, test_minimum_lightness and test_generator. The committed reference files are still "
  "audited (case.*, corrupted.*).")
