# cfd: the DLM/SIMPLE solver (paper §2-3) with the collision strategy (§4):
# the staggered grid with its geometry (planar | axisymmetric), the SIMPLE
# step, the particles and their contacts, case files and runs.
add_library(bouncekit_cfd
  src/grid.cpp
  src/vtk.cpp
  src/volume_fraction.cpp
  src/case_grid.cpp
  src/case_tables.cpp

  src/state.cpp
  src/boundary.cpp
  src/momentum.cpp
  src/momentum_faces.cpp
  src/pressure.cpp
  src/pressure_separable.cpp
  src/particles.cpp
  src/particle_cover.cpp
  src/rigidity.cpp
  src/contact_detection.cpp
  src/contact_force.cpp
  src/collision.cpp
  src/film.cpp
  src/film_table.cpp
  src/film_calibration.cpp
  src/wall_gaps.cpp
  src/simple.cpp
  src/anderson.cpp
  src/steady.cpp
  src/probe.cpp
  src/moving_frame.cpp
  src/case.cpp
  src/run.cpp
  src/run_checkpoint.cpp
  src/run_restart.cpp
  src/run_step.cpp
  src/run_outputs.cpp)
target_include_directories(bouncekit_cfd PUBLIC include)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)  # the separable p' solver's DCT (pressure_separable.cpp)
target_link_libraries(bouncekit_cfd PUBLIC bouncekit_core bouncekit_reduced PUBLIC Eigen3::Eigen PRIVATE bouncekit_warnings
                      PkgConfig::FFTW3)
target_compile_definitions(bouncekit_cfd PRIVATE BOUNCEKIT_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
