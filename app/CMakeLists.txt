# The one executable, build/bouncekit: main.cpp, the subcommand table
# (commands.cpp), the shared option checks (options.cpp) and one file per
# subcommand (cmd_<name>.cpp).
file(GLOB BOUNCEKIT_APP_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(bouncekit main.cpp commands.cpp options.cpp ${BOUNCEKIT_APP_COMMANDS})
target_include_directories(bouncekit PRIVATE .)
# bouncekit_verify is an object library (its checks register themselves):
# linked directly, so that every check is in the executable.
target_link_libraries(bouncekit
  PRIVATE bouncekit_verify bouncekit_campaign bouncekit_reduced bouncekit_cfd bouncekit_core CLI11::CLI11 bouncekit_warnings)
# bench-cfd --cylinder reads its case files from bench/.
target_compile_definitions(bouncekit PRIVATE BOUNCEKIT_BENCH_DIR="${CMAKE_SOURCE_DIR}/bench")
