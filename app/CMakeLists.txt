# The one executable, build/bouncekit, with its subcommands.
add_library(bouncekit_app
  commands.cpp
  cmd_reduced.cpp
  cmd_sweep.cpp
  cmd_verify.cpp
  cmd_inverse.cpp
  cmd_ehd.cpp
  cmd_cfd.cpp
  cmd_assess.cpp
  options.cpp
  cmd_campaign.cpp)
target_include_directories(bouncekit_app PUBLIC .)
target_link_libraries(bouncekit_app
  PUBLIC bouncekit_verify bouncekit_campaign bouncekit_reduced bouncekit_cfd bouncekit_core CLI11::CLI11
  PRIVATE bouncekit_warnings)
add_executable(bouncekit main.cpp)
target_link_libraries(bouncekit PRIVATE bouncekit_app bouncekit_warnings)
