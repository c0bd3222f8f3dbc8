# verify: cross-checks against theory and reference data, the figures, the report.
# Every source file: a check is one file that registers itself (check.hpp).
# An object library, so that no check's file is dropped by the linker for
# having no symbol that anything calls (the registration is its only use).
file(GLOB BOUNCEKIT_VERIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bouncekit_verify OBJECT ${BOUNCEKIT_VERIFY_SOURCES})
target_include_directories(bouncekit_verify PUBLIC include)
target_compile_definitions(bouncekit_verify PRIVATE BOUNCEKIT_DATA_DIR="${CMAKE_SOURCE_DIR}/data"
  BOUNCEKIT_CASES_DIR="${CMAKE_SOURCE_DIR}/verify/cases"
  BOUNCEKIT_ACCEPTED_FILE="${CMAKE_SOURCE_DIR}/verify/accepted.toml")
target_link_libraries(bouncekit_verify
  PUBLIC bouncekit_reduced bouncekit_cfd bouncekit_core
  PRIVATE bouncekit_warnings)
