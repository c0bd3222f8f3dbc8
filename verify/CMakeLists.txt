# verify: cross-checks against theory and reference data, the figures, the report.
add_library(bouncekit_verify
  src/check.cpp
  src/reference_data.cpp
  src/convergence.cpp
  src/check_brenner.cpp
  src/check_added_mass.cpp
  src/check_roughness_log.cpp
  src/check_legendre.cpp
  src/check_added_mass_exact.cpp
  src/check_history.cpp
  src/check_infer_roughness.cpp
  src/check_ehd.cpp
  src/cavity.cpp
  src/check_cfd_cavity.cpp
  src/mms.cpp
  src/check_cfd_mms.cpp
  src/check_cfd_cylinder.cpp
  src/check_cfd_stokes.cpp
  src/check_cfd_settling.cpp
  src/check_cfd_feng.cpp
  src/check_cfd_bounce.cpp
  src/check_cfd_bounce_roughness.cpp
  src/bounce_sweep.cpp
  src/check_cfd_bounce_stokes.cpp
  src/check_cfd_dkt.cpp
  src/check_cfd_singh.cpp
  src/check_cfd_glowinski.cpp
  src/check_cfd_lowre.cpp
  src/check_cfd_vortex.cpp
  src/check_cfd_vortex_falling.cpp
  src/vortex_frames.cpp
  src/pair_run.cpp
  src/case_text.cpp
  src/case_variant.cpp
  src/figures.cpp
  src/film_runs.cpp
  src/check_experiments.cpp
  src/check_film_ehd.cpp
  src/report.cpp
  src/assess.cpp
  src/assess_trajectory.cpp
  src/assess_report.cpp
  src/junit.cpp)
target_include_directories(bouncekit_verify PUBLIC include)
target_compile_definitions(bouncekit_verify PRIVATE BOUNCEKIT_DATA_DIR="${CMAKE_SOURCE_DIR}/data"
  BOUNCEKIT_CASES_DIR="${CMAKE_SOURCE_DIR}/verify/cases"
  BOUNCEKIT_ACCEPTED_FILE="${CMAKE_SOURCE_DIR}/verify/accepted.toml")
target_link_libraries(bouncekit_verify
  PUBLIC bouncekit_reduced bouncekit_cfd bouncekit_core
  PRIVATE bouncekit_warnings)
