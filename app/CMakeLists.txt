# The one executable, build/bouncekit, with its subcommands.
add_library(bouncekit_app
  commands.cpp
  cmd_reduced.cpp
  cmd_sweep.cpp
  cmd_verify.cpp
  cmd_inverse.cpp
  cmd_ehd.cpp
  cmd_cfd.cpp
  cmd_bench_cfd.cpp
  cmd_assess.cpp
  options.cpp)
target_include_directories(bouncekit_app PUBLIC .)
target_compile_definitions(bouncekit_app PRIVATE BOUNCEKIT_BENCH_DIR="${CMAKE_SOURCE_DIR}/bench")
target_link_libraries(bouncekit_app
  PUBLIC bouncekit_verify bouncekit_reduced bouncekit_cfd bouncekit_core CLI11::CLI11
  PRIVATE bouncekit_warnings)
add_executable(bouncekit main.cpp)
target_link_libraries(bouncekit PRIVATE bouncekit_app bouncekit_warnings)
