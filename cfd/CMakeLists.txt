# cfd: the DLM/SIMPLE solver (paper §2-3), being built (issue 3): the
# staggered grid with its geometry (planar | axisymmetric) first.
add_library(bouncekit_cfd
  src/cfd.cpp
  src/grid.cpp
  src/vtk.cpp
  src/volume_fraction.cpp
  src/case_grid.cpp

  src/state.cpp
  src/boundary.cpp
  src/momentum.cpp
  src/pressure.cpp
  src/particles.cpp
  src/collision.cpp
  src/simple.cpp
  src/anderson.cpp
  src/steady.cpp
  src/probe.cpp
  src/moving_frame.cpp
  src/case.cpp
  src/run.cpp)
target_include_directories(bouncekit_cfd PUBLIC include)
target_link_libraries(bouncekit_cfd PUBLIC bouncekit_core PUBLIC Eigen3::Eigen PRIVATE bouncekit_warnings)
