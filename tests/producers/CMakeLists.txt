# The producer examples of docs/producers.md, each run on the committed flyby
# extremal's numbers and audited with its case (run_example.sh). A missing
# interpreter skips its test with a message (exit 77).
# NOTE: a python3 that imports h5py: Debian's /usr/bin/python3 with
# python3-h5py, which an earlier python3 on PATH (pyenv, a venv) may lack.
ocpaudit_test_timeout(timeout_120 120)
set(OCPAUDIT_PYTHON "")
foreach(candidate /usr/bin/python3 python3)
  find_program(python_candidate NAMES ${candidate} NO_CACHE)
  if(python_candidate)
    execute_process(COMMAND ${python_candidate} -c "import h5py, numpy" RESULT_VARIABLE h5py_missing
                    OUTPUT_QUIET ERROR_QUIET)
    if(h5py_missing EQUAL 0)
      set(OCPAUDIT_PYTHON ${python_candidate})
      break()
    endif()
  endif()
  unset(python_candidate)
endforeach()
if(NOT OCPAUDIT_PYTHON)
  message(STATUS "producers.example.python-h5py will skip: no python3 with h5py (Debian python3-h5py)")
endif()

set(example_args ${PROJECT_SOURCE_DIR}/docs/producers.md)
set(example_tail $<TARGET_FILE:ocpaudit> ${PROJECT_SOURCE_DIR}/cases/earth_mars_flyby/case.json
    ${PROJECT_SOURCE_DIR}/tests/importers/fixtures/flyby_40.csv)
foreach(example python-h5py:python matlab-h5write:octave-h5 octave-save:octave)
  string(REPLACE ":" ";" parts ${example})
  list(GET parts 0 name)
  list(GET parts 1 kind)
  add_test(NAME producers.example.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_example.sh ${example_args} ${name} ${kind} ${example_tail})
  set_tests_properties(producers.example.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${timeout_120} LABELS producers
                       ENVIRONMENT "OCPAUDIT_PYTHON=${OCPAUDIT_PYTHON}")
endforeach()
