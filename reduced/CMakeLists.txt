# reduced: ODE models of a sphere approaching a wall (paper §5.3).
add_library(bouncekit_reduced
  src/gsl.cpp
  src/cvode.cpp
  src/small_nvector.cpp
  src/brenner.cpp
  src/added_mass.cpp
  src/added_mass_exact.cpp
  src/history.cpp
  src/sphere_wall.cpp
  src/sphere_wall_ode.cpp
  src/ehd.cpp
  src/ehd_film.cpp
  src/dimensional.cpp
  src/sweep.cpp
  src/output.cpp
  src/records.cpp
  src/inverse.cpp
  src/local_fit.cpp
  src/bounce_measures.cpp
  src/bounce_measures_branch.cpp)
target_include_directories(bouncekit_reduced PUBLIC include)
target_link_libraries(bouncekit_reduced
  PUBLIC bouncekit_core GSL::gsl
  PRIVATE bouncekit_warnings Eigen3::Eigen SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
          SUNDIALS::sunlinsoldense Threads::Threads)
