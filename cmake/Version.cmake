# Regenerates build/generated/bouncekit_version.cpp at every build, so each
# output records the exact commit (git describe --dirty) it was made with.
set(BOUNCEKIT_VERSION_CPP ${CMAKE_BINARY_DIR}/generated/bouncekit_version.cpp)
add_custom_target(bouncekit_version_stamp
  COMMAND ${CMAKE_COMMAND}
          -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${BOUNCEKIT_VERSION_CPP}
          -DPROJECT_VERSION=${PROJECT_VERSION}
          -P ${CMAKE_SOURCE_DIR}/cmake/GenerateVersion.cmake
  BYPRODUCTS ${BOUNCEKIT_VERSION_CPP}
  COMMENT "Stamping the code version")
