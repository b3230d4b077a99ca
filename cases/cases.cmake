# ctest registration of the reference cases and their corrupted variants.
#
# Reference runs: every solution a case file lists (cases/<case>/case.json,
# "solutions"), with the exit status and failing / inconclusive checks written
# there, as test case.<case>.<solution stem> (LABELS case).
#
# Corrupted runs: the table below, the one place their expectations live. Each
# row makes a fixture test corrupt.<case>.<corruption> (ocpaudit_corrupt writes
# the variant into the build tree) and the test corrupted.<case>.<corruption>
# (LABELS corrupted) that asserts the exact exit status and checks.
#
# Row: case | solution corrupted | corruption | exit | failing checks (,) | inconclusive checks (,)
# NOTE: the expectations come from real runs (cases/README.md records them);
# a corruption no check catches is reported there, never expected to pass.
# Every run also asserts that the case's own checks (case_parameters and each
# event) not listed as failing or inconclusive passed, so a CLI that ignores
# --case cannot match.
set(ocpaudit_corrupted_variants
  "earth_mars_flyby|flyby_40.h5|control-5deg|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint|"
  "earth_mars_flyby|flyby_40.h5|state-1e-3|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file|"
  "earth_mars_flyby|flyby_40.h5|wrong-beta|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,adjoint,case_parameters,event:r_f:propagated|"
  "earth_mars_flyby|flyby_40.h5|time-stretch-1pct|1|feasibility,adjoint,event:r_f:propagated|"
  "earth_mars_flyby|flyby_40.h5|costate-flip|1|hamiltonian_zero,hamiltonian_file,second_order,steering_law|"
  "earth_mars_flyby|flyby_40.h5|steering-drift|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint|"
  "earth_mars_rendezvous|rendezvous_40.h5|control-5deg|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint,event:r_f:propagated,event:u_f:propagated|"
  "earth_mars_rendezvous|rendezvous_40.h5|state-1e-3|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file|"
  "earth_mars_rendezvous|rendezvous_40.h5|wrong-beta|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,adjoint,case_parameters,event:r_f:propagated,event:u_f:propagated,event:v_f:propagated|"
  "earth_mars_rendezvous|rendezvous_40.h5|time-stretch-1pct|1|feasibility,adjoint,event:r_f:propagated,event:v_f:propagated|"
  "earth_mars_rendezvous|rendezvous_40.h5|costate-flip|1|feasibility,hamiltonian_zero,hamiltonian_file,second_order,steering_law,adjoint,event:r_f:propagated,event:u_f:propagated,event:v_f:propagated|"
  "earth_mars_rendezvous|rendezvous_40.h5|steering-drift|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint,event:r_f:propagated,event:u_f:propagated,event:v_f:propagated|"
  "earth_mars_rendezvous|rendezvous_hp_10x8_lgl.h5|state-1e-3|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file|"
  "earth_mars_rendezvous|rendezvous_hp_10x8_lgl.h5|control-5deg|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint|"
  "earth_mars_rendezvous|rendezvous_hp_10x8_lgr.h5|state-1e-3|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file|"
  "earth_mars_rendezvous|rendezvous_hp_10x8_lgr.h5|control-5deg|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint|"
  "mars_earth_rendezvous|rendezvous_40.h5|control-5deg|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint,event:r_f:propagated,event:u_f:propagated,event:v_f:propagated|"
  "mars_earth_rendezvous|rendezvous_40.h5|state-1e-3|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file|"
  "mars_earth_rendezvous|rendezvous_40.h5|wrong-beta|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,adjoint,case_parameters,event:r_f:propagated,event:u_f:propagated,event:v_f:propagated|"
  "mars_earth_rendezvous|rendezvous_40.h5|time-stretch-1pct|1|feasibility,adjoint,event:r_f:propagated,event:u_f:propagated,event:v_f:propagated|"
  "mars_earth_rendezvous|rendezvous_40.h5|costate-flip|1|feasibility,hamiltonian_zero,hamiltonian_file,second_order,steering_law,adjoint,event:r_f:propagated,event:u_f:propagated,event:v_f:propagated|"
  "mars_earth_rendezvous|rendezvous_40.h5|steering-drift|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint,event:r_f:propagated,event:u_f:propagated,event:v_f:propagated|"
  "earth_mars_earth_rendezvous_elliptic|ps_double_rendezvous_elliptic_5x20_refined.h5|control-5deg|1|feasibility,hamiltonian_spread,hamiltonian_file,steering_law,adjoint,chained:final_drift,event:r_f:propagated,event:u_f:propagated,event:earth_phase_cos:propagated,event:earth_phase_sin:propagated|"
  "earth_mars_earth_rendezvous_elliptic|ps_double_rendezvous_elliptic_5x20_refined.h5|state-1e-3|1|feasibility,hamiltonian_spread,hamiltonian_file|"
  "earth_mars_earth_rendezvous_elliptic|ps_double_rendezvous_elliptic_5x20_refined.h5|wrong-beta|1|feasibility,hamiltonian_spread,hamiltonian_file,adjoint,chained:final_drift,case_parameters,event:u_f:propagated,event:v_f:propagated,event:earth_phase_cos:propagated,event:earth_phase_sin:propagated|"
  "earth_mars_earth_rendezvous_elliptic|ps_double_rendezvous_elliptic_5x20_refined.h5|time-stretch-1pct|1|feasibility,adjoint,chained:final_drift,event:earth_phase_cos,event:earth_phase_sin,event:u_f:propagated,event:v_f:propagated,event:earth_phase_cos:propagated,event:earth_phase_sin:propagated|"
  "earth_mars_earth_rendezvous_elliptic|ps_double_rendezvous_elliptic_5x20_refined.h5|costate-flip|1|hamiltonian_file,second_order,steering_law|"
  "earth_mars_earth_rendezvous_elliptic|ps_double_rendezvous_elliptic_5x20_refined.h5|steering-drift|1|feasibility,hamiltonian_spread,hamiltonian_file,steering_law,adjoint,chained:final_drift,event:r_f:propagated,event:u_f:propagated,event:v_f:propagated,event:earth_phase_cos:propagated,event:earth_phase_sin:propagated|"
  # NOTE: the rate-limited reference fails its own audit (hamiltonian_spread,
  # hamiltonian_zero, continuous:0:hamiltonian; steering_law inconclusive on its
  # singular arcs: cases/README.md), so a corruption is caught where it adds a
  # check the reference passes; control-5deg is
  # +5 deg/TU on the rate alpha_dot (0.087 rad/TU), the model's one control.
  "earth_mars_rendezvous_rate|ps_rendezvous_rate_3x30.h5|control-5deg|1|feasibility,hamiltonian_spread,hamiltonian_zero,adjoint,continuous:0:hamiltonian,chained:final_drift,event:r_f:propagated,event:u_f:propagated|steering_law"
  "earth_mars_rendezvous_rate|ps_rendezvous_rate_3x30.h5|state-1e-3|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,continuous:0:hamiltonian|steering_law"
  "earth_mars_rendezvous_rate|ps_rendezvous_rate_3x30.h5|wrong-beta|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,adjoint,continuous:0:hamiltonian,chained:final_drift,case_parameters,event:r_f:propagated,event:u_f:propagated,event:v_f:propagated|steering_law"
  "earth_mars_rendezvous_rate|ps_rendezvous_rate_3x30.h5|time-stretch-1pct|1|feasibility,hamiltonian_spread,hamiltonian_zero,adjoint,continuous:0:hamiltonian,chained:final_drift,event:r_f:propagated,event:u_f:propagated,event:v_f:propagated|steering_law"
  "earth_mars_rendezvous_rate|ps_rendezvous_rate_3x30.h5|costate-flip|1|hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,continuous:0:hamiltonian|"
  "earth_mars_rendezvous_rate|ps_rendezvous_rate_3x30.h5|steering-drift|1|feasibility,control_bounds,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint,continuous:0:hamiltonian,chained:final_drift,event:r_f:propagated,event:u_f:propagated,event:v_f:propagated|"
  "earth_mars_rendezvous_3d|rendezvous_3d_40.h5|control-5deg|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint,event:arrival_x:propagated,event:arrival_y:propagated,event:arrival_vy:propagated|"
  "earth_mars_rendezvous_3d|rendezvous_3d_40.h5|control2-5deg|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint|"
  "earth_mars_rendezvous_3d|rendezvous_3d_40.h5|state-1e-3|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file|"
  "earth_mars_rendezvous_3d|rendezvous_3d_40.h5|wrong-beta|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,adjoint,case_parameters,event:arrival_x:propagated,event:arrival_y:propagated,event:arrival_vx:propagated,event:arrival_vy:propagated|"
  "earth_mars_rendezvous_3d|rendezvous_3d_40.h5|time-stretch-1pct|1|feasibility,adjoint,event:arrival_x:propagated,event:arrival_y:propagated,event:arrival_vy:propagated|"
  "earth_mars_rendezvous_3d|rendezvous_3d_40.h5|costate-flip|1|feasibility,hamiltonian_zero,hamiltonian_file,second_order,steering_law,adjoint|"
  "earth_mars_rendezvous_3d|rendezvous_3d_40.h5|steering-drift|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint,event:arrival_x:propagated,event:arrival_y:propagated,event:arrival_vx:propagated,event:arrival_vy:propagated|"
  "earth_mars_rendezvous_3d|rendezvous_3d_40.h5|steering2-drift|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint,event:arrival_z:propagated,event:arrival_vz:propagated|"
  "earth_mars_flyby_3d|flyby_3d_40.h5|control-5deg|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint,event:arrival_y:propagated|"
  "earth_mars_flyby_3d|flyby_3d_40.h5|control2-5deg|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint|"
  "earth_mars_flyby_3d|flyby_3d_40.h5|state-1e-3|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file|"
  "earth_mars_flyby_3d|flyby_3d_40.h5|wrong-beta|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,adjoint,case_parameters,event:arrival_x:propagated,event:arrival_y:propagated,event:arrival_z:propagated|"
  "earth_mars_flyby_3d|flyby_3d_40.h5|time-stretch-1pct|1|feasibility,adjoint,event:arrival_x:propagated,event:arrival_y:propagated|"
  "earth_mars_flyby_3d|flyby_3d_40.h5|costate-flip|1|hamiltonian_zero,hamiltonian_file,second_order,steering_law|"
  "earth_mars_flyby_3d|flyby_3d_40.h5|steering-drift|1|feasibility,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint,event:arrival_y:propagated,event:arrival_z:propagated|"
  "earth_mars_flyby_3d|flyby_3d_40.h5|steering2-drift|1|feasibility,control_bounds,hamiltonian_spread,hamiltonian_zero,hamiltonian_file,steering_law,adjoint|"
  "earth_mars_earth_rendezvous_3d|double_rendezvous_3d_40.h5|control-5deg|1|feasibility,hamiltonian_spread,hamiltonian_file,steering_law,adjoint,chained:final_drift,event:arrival_x:propagated,event:arrival_y:propagated,event:arrival_vx:propagated,event:arrival_vy:propagated,event:arrival_vz:propagated|"
  "earth_mars_earth_rendezvous_3d|double_rendezvous_3d_40.h5|control2-5deg|1|hamiltonian_spread,hamiltonian_file|"
  "earth_mars_earth_rendezvous_3d|double_rendezvous_3d_40.h5|state-1e-3|1|feasibility,hamiltonian_spread,hamiltonian_file|"
  "earth_mars_earth_rendezvous_3d|double_rendezvous_3d_40.h5|wrong-beta|1|feasibility,hamiltonian_spread,hamiltonian_file,adjoint,case_parameters,event:arrival_x:propagated,event:arrival_y:propagated,event:arrival_z:propagated,event:arrival_vx:propagated,event:arrival_vy:propagated,event:arrival_vz:propagated|chained:final_drift"
  "earth_mars_earth_rendezvous_3d|double_rendezvous_3d_40.h5|time-stretch-1pct|1|feasibility,adjoint,chained:final_drift,event:arrival_x,event:arrival_y,event:arrival_vx,event:arrival_vy,event:arrival_x:propagated,event:arrival_y:propagated,event:arrival_z:propagated,event:arrival_vx:propagated,event:arrival_vy:propagated|"
  "earth_mars_earth_rendezvous_3d|double_rendezvous_3d_40.h5|costate-flip|1|feasibility,hamiltonian_file,second_order,steering_law,adjoint,chained:final_drift,event:arrival_y:propagated|"
  "earth_mars_earth_rendezvous_3d|double_rendezvous_3d_40.h5|steering-drift|1|feasibility,hamiltonian_spread,hamiltonian_file,steering_law,adjoint,chained:final_drift,event:arrival_x:propagated,event:arrival_y:propagated,event:arrival_z:propagated,event:arrival_vx:propagated,event:arrival_vy:propagated,event:arrival_vz:propagated|"
  "earth_mars_earth_rendezvous_3d|double_rendezvous_3d_40.h5|steering2-drift|1|feasibility,hamiltonian_spread,hamiltonian_file,steering_law,adjoint,chained:final_drift,event:arrival_x:propagated,event:arrival_y:propagated,event:arrival_z:propagated,event:arrival_vx:propagated,event:arrival_vy:propagated,event:arrival_vz:propagated|"
)

# Seconds a single ocpaudit run may take (six integrators, five interpolants).
ocpaudit_test_timeout(ocpaudit_case_timeout 60)

set(ocpaudit_case_names earth_mars_flyby earth_mars_rendezvous mars_earth_rendezvous
  earth_mars_earth_rendezvous earth_mars_earth_rendezvous_segmented earth_mars_earth_stay
  earth_mars_earth_stay_segmented earth_mars_flyby_elliptic
  earth_mars_rendezvous_elliptic synodic_cycler minimum_beta_cycler minimum_beta_cycler_segmented
  earth_mars_earth_rendezvous_elliptic earth_mars_rendezvous_rate
  earth_mars_rendezvous_3d earth_mars_flyby_3d earth_mars_earth_rendezvous_3d)

if(NOT (TARGET ocpaudit AND TARGET ocpaudit_case_runner))
  message(STATUS "cases: ocpaudit or ocpaudit_case_runner not built; no case tests")
  return()
endif()

set(ocpaudit_reports_dir ${CMAKE_CURRENT_BINARY_DIR}/reports)

function(ocpaudit_exit_of_verdict verdict out)
  if(verdict STREQUAL "pass")
    set(${out} 0 PARENT_SCOPE)
  elseif(verdict STREQUAL "error")
    set(${out} 2 PARENT_SCOPE)
  else()
    set(${out} 1 PARENT_SCOPE)
  endif()
endfunction()

# JSON array at <json> <key...> as a comma-separated string ("" when absent).
function(ocpaudit_json_list out json)
  string(JSON kind ERROR_VARIABLE missing TYPE "${json}" ${ARGN})
  set(items "")
  if(NOT missing AND kind STREQUAL "ARRAY")
    string(JSON n LENGTH "${json}" ${ARGN})
    if(n GREATER 0)
      math(EXPR last "${n} - 1")
      foreach(i RANGE ${last})
        string(JSON item GET "${json}" ${ARGN} ${i})
        list(APPEND items "${item}")
      endforeach()
    endif()
  endif()
  string(REPLACE ";" "," items "${items}")
  set(${out} "${items}" PARENT_SCOPE)
endfunction()

# The checks a case adds: case_parameters, event:<name>, event:<name>:propagated.
function(ocpaudit_case_checks out json)
  set(checks case_parameters)
  string(JSON n LENGTH "${json}" events constraints)
  if(n GREATER 0)
    math(EXPR last "${n} - 1")
    foreach(i RANGE ${last})
      string(JSON name GET "${json}" events constraints ${i} name)
      string(JSON on ERROR_VARIABLE no_on GET "${json}" events constraints ${i} on)
      if(no_on)
        set(on both)
      endif()
      if(NOT on STREQUAL "propagated")
        list(APPEND checks event:${name})
      endif()
      if(NOT on STREQUAL "solution")
        list(APPEND checks event:${name}:propagated)
      endif()
    endforeach()
  endif()
  set(${out} "${checks}" PARENT_SCOPE)
endfunction()

# Comma-separated: the case's checks that are neither failing nor inconclusive.
function(ocpaudit_passed_checks out json failed inconclusive)
  ocpaudit_case_checks(checks "${json}")
  string(REPLACE "," ";" not_passing "${failed},${inconclusive}")
  list(REMOVE_ITEM checks ${not_passing} "")
  string(REPLACE ";" "," checks "${checks}")
  set(${out} "${checks}" PARENT_SCOPE)
endfunction()

function(ocpaudit_add_case_run test_name case_file solution exit failed inconclusive)
  file(READ ${case_file} json)
  ocpaudit_passed_checks(passed "${json}" "${failed}" "${inconclusive}")
  add_test(NAME ${test_name}
    COMMAND $<TARGET_FILE:ocpaudit_case_runner>
      --ocpaudit $<TARGET_FILE:ocpaudit>
      --case ${case_file}
      --solution ${solution}
      --expect-exit ${exit}
      --expect-failed "${failed}"
      --expect-inconclusive "${inconclusive}"
      --expect-passed "${passed}"
      --json ${ocpaudit_reports_dir}/${test_name}.json)
  set_tests_properties(${test_name} PROPERTIES TIMEOUT ${ocpaudit_case_timeout})
endfunction()

foreach(name IN LISTS ocpaudit_case_names)
  set(case_file ${CMAKE_CURRENT_SOURCE_DIR}/${name}/case.json)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${case_file})
  file(READ ${case_file} case_json)
  string(JSON n_solutions LENGTH "${case_json}" solutions)
  math(EXPR last "${n_solutions} - 1")
  foreach(i RANGE ${last})
    string(JSON file GET "${case_json}" solutions ${i} file)
    string(JSON verdict GET "${case_json}" solutions ${i} expected verdict)
    ocpaudit_json_list(failed "${case_json}" solutions ${i} expected failing_checks)
    ocpaudit_json_list(inconclusive "${case_json}" solutions ${i} expected inconclusive_checks)
    ocpaudit_exit_of_verdict(${verdict} exit)
    get_filename_component(stem ${file} NAME_WE)
    ocpaudit_add_case_run(case.${name}.${stem} ${case_file} ${CMAKE_CURRENT_SOURCE_DIR}/${name}/${file}
      ${exit} "${failed}" "${inconclusive}")
    set_tests_properties(case.${name}.${stem} PROPERTIES LABELS case)
  endforeach()
endforeach()

if(NOT TARGET ocpaudit_corrupt)
  message(STATUS "cases: ocpaudit_corrupt not built; no corrupted-variant tests")
  return()
endif()

foreach(row IN LISTS ocpaudit_corrupted_variants)
  string(REPLACE "|" ";" fields "${row}|")
  list(GET fields 0 name)
  list(GET fields 1 file)
  list(GET fields 2 corruption)
  list(GET fields 3 exit)
  list(GET fields 4 failed)
  list(GET fields 5 inconclusive)
  # NOTE: a case's first file in the table names its variants by the corruption
  # alone (corrupted.<case>.<corruption>); another file of the case adds its stem.
  if(NOT DEFINED ocpaudit_first_corrupted_${name})
    set(ocpaudit_first_corrupted_${name} ${file})
  endif()
  set(tag ${corruption})
  if(NOT file STREQUAL ocpaudit_first_corrupted_${name})
    get_filename_component(stem ${file} NAME_WE)
    set(tag ${stem}.${corruption})
  endif()
  set(variant ${CMAKE_CURRENT_BINARY_DIR}/corrupted/${name}/${tag}.h5)
  set(fixture corrupted.${name}.${tag}.file)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corrupted/${name})
  add_test(NAME corrupt.${name}.${tag}
    COMMAND $<TARGET_FILE:ocpaudit_corrupt> ${CMAKE_CURRENT_SOURCE_DIR}/${name}/${file} ${corruption} ${variant})
  set_tests_properties(corrupt.${name}.${tag} PROPERTIES
    FIXTURES_SETUP ${fixture} LABELS corrupted TIMEOUT ${ocpaudit_case_timeout})
  ocpaudit_add_case_run(corrupted.${name}.${tag} ${CMAKE_CURRENT_SOURCE_DIR}/${name}/case.json ${variant}
    ${exit} "${failed}" "${inconclusive}")
  set_tests_properties(corrupted.${name}.${tag} PROPERTIES FIXTURES_REQUIRED ${fixture} LABELS corrupted)
endforeach()
