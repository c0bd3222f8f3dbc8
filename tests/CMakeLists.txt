# The automated test suite: one Boost.Test executable per area, each a ctest
# test named unit.* or regression.* and labelled unit, regression or cli.
#   ctest --test-dir build -L unit        (fast, < 20 s)
#   ctest --test-dir build -L regression
#   ctest --test-dir build -L cli
#   ctest --test-dir build -L validation  (the verify checks and the report)
# Linking Boost::unit_test_framework brings the DYN_LINK define with it (do not add it here).

set(BOUNCEKIT_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/data")

# What every test executable shares: the helpers in common/, the data dir,
# and -Wno-restrict for GCC 12 only: a false positive in libstdc++'s string
# operator+ inlined into Boost.Test's data-driven test-case names (GCC PR 105329).
# The library targets keep the full warning set.
function(bouncekit_test_common target)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  target_compile_definitions(${target} PRIVATE BOUNCEKIT_TEST_DATA_DIR="${BOUNCEKIT_TEST_DATA_DIR}")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
     AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
endfunction()

# bouncekit_test(<ctest name> SOURCE <file> LABELS <labels...> LIBS <targets...> [TIMEOUT s])
function(bouncekit_test name)
  cmake_parse_arguments(T "" "SOURCE;TIMEOUT" "LABELS;LIBS" ${ARGN})
  string(REPLACE "." "_" target "test_${name}")
  add_executable(${target} ${T_SOURCE})
  target_link_libraries(${target} PRIVATE ${T_LIBS} Boost::unit_test_framework bouncekit_warnings)
  bouncekit_test_common(${target})
  add_test(NAME ${name} COMMAND ${target} --log_level=message --report_level=short)
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 60)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
  set(BOUNCEKIT_LAST_TEST_TARGET ${target} PARENT_SCOPE)
endfunction()

# --- unit: one library area each -------------------------------------------
bouncekit_test(unit.brenner SOURCE unit/test_brenner.cpp LABELS unit LIBS bouncekit_reduced bouncekit_core)
bouncekit_test(unit.added_mass SOURCE unit/test_added_mass.cpp LABELS unit LIBS bouncekit_reduced bouncekit_core)
bouncekit_test(unit.cvode SOURCE unit/test_cvode.cpp LABELS unit LIBS bouncekit_reduced bouncekit_core)
bouncekit_test(unit.sphere_wall SOURCE unit/test_sphere_wall.cpp LABELS unit LIBS bouncekit_reduced bouncekit_core)
bouncekit_test(unit.dimensional SOURCE unit/test_dimensional.cpp LABELS unit LIBS bouncekit_reduced bouncekit_core)
bouncekit_test(unit.sweep SOURCE unit/test_sweep.cpp LABELS unit LIBS bouncekit_reduced bouncekit_core)
bouncekit_test(unit.core SOURCE unit/test_core.cpp LABELS unit LIBS bouncekit_core)
bouncekit_test(unit.checkpoint SOURCE unit/test_checkpoint.cpp LABELS unit LIBS bouncekit_core)
bouncekit_test(unit.cfd_checkpoint SOURCE unit/test_cfd_checkpoint.cpp LABELS unit LIBS bouncekit_cfd bouncekit_core)
bouncekit_test(unit.added_mass_exact SOURCE unit/test_added_mass_exact.cpp LABELS unit LIBS bouncekit_reduced bouncekit_core)
bouncekit_test(unit.history SOURCE unit/test_history.cpp LABELS unit LIBS bouncekit_reduced bouncekit_core)
bouncekit_test(unit.ehd SOURCE unit/test_ehd.cpp LABELS unit LIBS bouncekit_reduced bouncekit_core)
bouncekit_test(unit.inverse SOURCE unit/test_inverse.cpp LABELS unit LIBS bouncekit_reduced bouncekit_core)
bouncekit_test(unit.bounce_measures SOURCE unit/test_bounce_measures.cpp LABELS unit LIBS bouncekit_reduced bouncekit_core)
bouncekit_test(unit.cfd_vtk SOURCE unit/test_cfd_vtk.cpp LABELS unit LIBS bouncekit_cfd bouncekit_core)
bouncekit_test(unit.cfd_time_order SOURCE unit/test_cfd_time_order.cpp LABELS unit LIBS bouncekit_cfd bouncekit_core)
bouncekit_test(unit.cfd_case SOURCE unit/test_cfd_case.cpp LABELS unit LIBS bouncekit_cfd bouncekit_core)
# docs/input.md against the keys the case-file parsers accept.
bouncekit_test(unit.input_doc SOURCE unit/test_input_doc.cpp LABELS unit LIBS bouncekit_cfd bouncekit_reduced bouncekit_core)
target_compile_definitions(${BOUNCEKIT_LAST_TEST_TARGET} PRIVATE BOUNCEKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bouncekit_test(unit.cfd_film SOURCE unit/test_cfd_film.cpp LABELS unit LIBS bouncekit_cfd bouncekit_reduced bouncekit_core)
bouncekit_test(unit.cfd_case_grid SOURCE unit/test_cfd_case_grid.cpp LABELS unit LIBS bouncekit_cfd bouncekit_core)
bouncekit_test(unit.cfd_pressure SOURCE unit/test_cfd_pressure.cpp LABELS unit LIBS bouncekit_cfd bouncekit_core)
bouncekit_test(unit.volume_fraction SOURCE unit/test_volume_fraction.cpp LABELS unit
               LIBS bouncekit_cfd bouncekit_core GSL::gsl)
bouncekit_test(unit.cfd_cavity SOURCE unit/test_cfd_cavity.cpp LABELS unit LIBS bouncekit_verify bouncekit_cfd bouncekit_core TIMEOUT 120)
bouncekit_test(unit.cfd_anderson SOURCE unit/test_cfd_anderson.cpp LABELS unit LIBS bouncekit_cfd bouncekit_core)
bouncekit_test(unit.cfd_particles SOURCE unit/test_cfd_particles.cpp LABELS unit LIBS bouncekit_cfd bouncekit_core)
bouncekit_test(unit.cfd_run_observer SOURCE unit/test_cfd_run_observer.cpp LABELS unit LIBS bouncekit_cfd bouncekit_core)
bouncekit_test(unit.cfd_prescribed_stop SOURCE unit/test_cfd_prescribed_stop.cpp LABELS unit LIBS bouncekit_cfd bouncekit_core)
bouncekit_test(unit.cfd_inertia SOURCE unit/test_cfd_inertia.cpp LABELS unit LIBS bouncekit_cfd bouncekit_core)
bouncekit_test(unit.verify_run_checks SOURCE unit/test_verify_run_checks.cpp LABELS unit LIBS bouncekit_verify bouncekit_core)
bouncekit_test(unit.verify_convergence SOURCE unit/test_verify_convergence.cpp LABELS unit LIBS bouncekit_verify bouncekit_core)
bouncekit_test(unit.verify_case_text SOURCE unit/test_verify_case_text.cpp LABELS unit LIBS bouncekit_verify bouncekit_core)
target_include_directories(${BOUNCEKIT_LAST_TEST_TARGET} PRIVATE ${PROJECT_SOURCE_DIR}/verify/src)
bouncekit_test(unit.verify_run_once SOURCE unit/test_verify_run_once.cpp LABELS unit LIBS bouncekit_verify bouncekit_core)
target_include_directories(${BOUNCEKIT_LAST_TEST_TARGET} PRIVATE ${PROJECT_SOURCE_DIR}/verify/src)
bouncekit_test(unit.verify_vortex_frames SOURCE unit/test_verify_vortex_frames.cpp LABELS unit LIBS bouncekit_verify bouncekit_core)
target_include_directories(${BOUNCEKIT_LAST_TEST_TARGET} PRIVATE ${PROJECT_SOURCE_DIR}/verify/src)
bouncekit_test(unit.verify_pair_run SOURCE unit/test_verify_pair_run.cpp LABELS unit LIBS bouncekit_verify bouncekit_core)
target_include_directories(${BOUNCEKIT_LAST_TEST_TARGET} PRIVATE ${PROJECT_SOURCE_DIR}/verify/src)
bouncekit_test(unit.cfd_collision SOURCE unit/test_cfd_collision.cpp LABELS unit LIBS bouncekit_cfd bouncekit_core TIMEOUT 300)
bouncekit_test(unit.cfd_line_solver SOURCE unit/test_cfd_line_solver.cpp LABELS unit LIBS bouncekit_core)
target_include_directories(${BOUNCEKIT_LAST_TEST_TARGET} PRIVATE ${PROJECT_SOURCE_DIR}/cfd/src)
bouncekit_test(unit.cfd_poiseuille SOURCE unit/test_cfd_poiseuille.cpp LABELS unit LIBS bouncekit_verify bouncekit_cfd bouncekit_core)
bouncekit_test(unit.cfd_viscous_pressure SOURCE unit/test_cfd_viscous_pressure.cpp LABELS unit LIBS bouncekit_cfd bouncekit_core)
bouncekit_test(unit.cfd_inflow_outflow SOURCE unit/test_cfd_inflow_outflow.cpp LABELS unit LIBS bouncekit_verify bouncekit_cfd bouncekit_core)

# --- regression: whole-model behaviour ---------------------------------------
bouncekit_test(regression.physics SOURCE regression/test_physics.cpp LABELS regression
               LIBS bouncekit_reduced bouncekit_core)
# The independent implementation (GSL rk8pd + our own long-double series):
# one ctest entry per density ratio so that ctest -j spreads the work.
add_executable(test_regression_independent_model regression/test_independent_model.cpp)
target_link_libraries(test_regression_independent_model
  PRIVATE bouncekit_reduced bouncekit_core GSL::gsl Boost::unit_test_framework bouncekit_warnings)
bouncekit_test_common(test_regression_independent_model)
foreach(part own_lambda R1_5 R3 R8)
  add_test(NAME regression.independent_model.${part}
           COMMAND test_regression_independent_model --run_test=independent_model/${part} --log_level=message
                   --report_level=short)
  set_tests_properties(regression.independent_model.${part} PROPERTIES LABELS regression TIMEOUT 90)
endforeach()

# `bouncekit assess` on other codes' trajectory files (verify/examples/assess/).
bouncekit_test(regression.assess SOURCE regression/test_assess.cpp LABELS regression
               LIBS bouncekit_verify bouncekit_core)
target_compile_definitions(${BOUNCEKIT_LAST_TEST_TARGET} PRIVATE BOUNCEKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

bouncekit_test(regression.assess_cli SOURCE regression/test_assess_cli.cpp LABELS "regression;cli"
               LIBS bouncekit_core nlohmann_json::nlohmann_json)
target_compile_definitions(${BOUNCEKIT_LAST_TEST_TARGET} PRIVATE BOUNCEKIT_EXE="$<TARGET_FILE:bouncekit>"
                           BOUNCEKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(${BOUNCEKIT_LAST_TEST_TARGET} bouncekit)
# JUnit XML of verify and assess, validated with xmllint against tests/data/junit.xsd.
bouncekit_test(regression.junit SOURCE regression/test_junit.cpp LABELS "regression;cli"
               LIBS bouncekit_verify bouncekit_core)
target_compile_definitions(${BOUNCEKIT_LAST_TEST_TARGET} PRIVATE BOUNCEKIT_EXE="$<TARGET_FILE:bouncekit>"
                           BOUNCEKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(${BOUNCEKIT_LAST_TEST_TARGET} bouncekit)

# --- cli: the built executable ------------------------------------------------
# 103 cases (the issue-27 hardening table, two concurrent verify runs): about 40 s alone on one core;
# the timeout is a hang guard with room for a loaded machine, not a speed test.
bouncekit_test(regression.cli SOURCE regression/test_cli.cpp LABELS "regression;cli"
               LIBS bouncekit_reduced bouncekit_core nlohmann_json::nlohmann_json TIMEOUT 300)
target_compile_definitions(${BOUNCEKIT_LAST_TEST_TARGET} PRIVATE BOUNCEKIT_EXE="$<TARGET_FILE:bouncekit>")
add_dependencies(${BOUNCEKIT_LAST_TEST_TARGET} bouncekit)

# The cfd command: outputs, --resume equivalence, numerical failure (exit 3).
bouncekit_test(regression.cfd_run SOURCE regression/test_cfd_run.cpp LABELS "regression;cli"
               LIBS bouncekit_cfd bouncekit_core nlohmann_json::nlohmann_json)
target_compile_definitions(${BOUNCEKIT_LAST_TEST_TARGET} PRIVATE BOUNCEKIT_EXE="$<TARGET_FILE:bouncekit>")
add_dependencies(${BOUNCEKIT_LAST_TEST_TARGET} bouncekit)

# --- validation: the verify checks as ctest tests ----------------------------
# Every check runs once, inside validation.report below; only the checks of a
# few seconds are also their own tests, for a quick and local failure (the
# suite is bounded by its CPU: 2 cores, 15 minutes; the costs per check are in
# verify/src/check.cpp).
# `bouncekit verify NAME` exits 1 when a validation item misses its reference
# without an accepted entry in verify/accepted.toml (or leaves that entry's
# regression band), when an invariant is broken, or when an item lacks its
# tolerance source (verify/README.md). An accepted miss is shown, first in the
# report, and does not fail.
foreach(check brenner added-mass roughness-log legendre added-mass-exact history-startup history-kernel history-roughness
              ehd-rigid-limit ehd-threshold ehd-convergence ehd-energy cfd-mms-planar cfd-mms-axi cfd-stokes-tube)
  add_test(NAME validation.verify.${check} COMMAND bouncekit verify ${check})
  set_tests_properties(validation.verify.${check} PROPERTIES LABELS validation TIMEOUT 120)
endforeach()
# The report (the README's main job): written, and no check failed (exit 0).
add_test(NAME validation.report COMMAND bouncekit report --out ${CMAKE_BINARY_DIR}/test-report)
set_tests_properties(validation.report PROPERTIES LABELS validation TIMEOUT 900)
# The longest tests first (ctest -j2 has no timings in a fresh clone): there
# the report started last and the suite took 737 s, the report alone 505 s.
set_tests_properties(validation.report PROPERTIES COST 1000)

# --- campaigns (campaign/): the executable on tests/campaign's files; on a real Slurm with label slurm.
bouncekit_test(regression.campaign SOURCE regression/test_campaign.cpp LABELS "regression;cli"
               LIBS bouncekit_reduced bouncekit_core nlohmann_json::nlohmann_json TIMEOUT 120)
target_compile_definitions(${BOUNCEKIT_LAST_TEST_TARGET} PRIVATE BOUNCEKIT_EXE="$<TARGET_FILE:bouncekit>"
                           BOUNCEKIT_CAMPAIGN_FILES="${CMAKE_CURRENT_SOURCE_DIR}/campaign")
add_dependencies(${BOUNCEKIT_LAST_TEST_TARGET} bouncekit)
# Skipped (exit 77, with the reason) where Slurm cannot start: not root, or the daemons fail.
add_test(NAME slurm.campaign COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign/campaign_on_slurm.sh
         $<TARGET_FILE:bouncekit> ${CMAKE_CURRENT_SOURCE_DIR}/campaign)
set_tests_properties(slurm.campaign PROPERTIES LABELS slurm TIMEOUT 300 SKIP_RETURN_CODE 77)

# --- the Python module (python/): pytest against the CLI's JSON and CSV, to the last bit.
if(BOUNCEKIT_PYTHON_TESTS)
  add_test(NAME python.module
           COMMAND ${BOUNCEKIT_PYTHON_EXE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python.module PROPERTIES LABELS "python;cli" TIMEOUT 300
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;BOUNCEKIT_EXE=$<TARGET_FILE:bouncekit>;BOUNCEKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
