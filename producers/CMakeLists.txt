# The producers of the committed reference files, programs audited like any
# outside optimizer (OCPAUDIT_BUILD_PRODUCERS, root CMakeLists.txt):
# optimizer/: the reference Legendre pseudospectral optimizer (IPOPT).
# generator/: the indirect (Pontryagin) reference-solution generator.
# Each registers the reruns of its committed files (the tables in <part>/reruns.cmake).

# Reproduction of a committed file: <prefix>.<verb>.<tag> (fixture setup) runs the
# producing command given after the named arguments with --output <produced>;
# <prefix>.reproduce.<tag> compares <produced> with cases/<file> number by number
# (ocpaudit_compare_solutions, cases/tools).
function(ocpaudit_add_reproduction prefix verb tag file produced tolerance labels timeout)
  ocpaudit_test_timeout(timeout ${timeout})
  ocpaudit_test_timeout(compare_timeout 60)
  add_test(NAME ${prefix}.${verb}.${tag} COMMAND ${ARGN} --output ${produced})
  add_test(NAME ${prefix}.reproduce.${tag}
    COMMAND ocpaudit_compare_solutions ${PROJECT_SOURCE_DIR}/cases/${file} ${produced} --tolerance ${tolerance})
  set_tests_properties(${prefix}.${verb}.${tag} PROPERTIES
    LABELS "${labels}" TIMEOUT ${timeout} FIXTURES_SETUP ${prefix}_${tag})
  set_tests_properties(${prefix}.reproduce.${tag} PROPERTIES
    LABELS "${labels}" TIMEOUT ${compare_timeout} FIXTURES_REQUIRED ${prefix}_${tag})
endfunction()

add_subdirectory(generator)
add_subdirectory(optimizer)
