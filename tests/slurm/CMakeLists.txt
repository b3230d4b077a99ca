# A batch split over a Slurm job array on a single-node Slurm the script starts on
# localhost and stops (issue 21, item 4). Label `slurm`, out of the default set
# (README's test command excludes it); skipped (77) without Slurm and MUNGE.
ocpaudit_test_timeout(timeout_300 300)
add_test(NAME slurm.job_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_job_array.sh $<TARGET_FILE:ocpaudit> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm.job_array PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT ${timeout_300} RUN_SERIAL TRUE)
