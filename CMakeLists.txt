cmake_minimum_required(VERSION 3.25)
project(bouncekit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# The executable lands at build/bouncekit, as the README promises.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Warnings)
include(Version)

# The instrumented clang build of the fuzz targets only (fuzz/CMakeLists.txt
# configures it as a sub-build of the default build; docs/fuzzing.md).
option(BOUNCEKIT_FUZZ_BUILD "internal: build only core, reduced, cfd and the libFuzzer targets" OFF)
if(BOUNCEKIT_FUZZ_BUILD)
  # toml++ compiled into the targets from its headers, so that libFuzzer's
  # coverage and the sanitizers reach its parser too.
  add_library(tomlplusplus::tomlplusplus INTERFACE IMPORTED)
  target_compile_definitions(tomlplusplus::tomlplusplus INTERFACE TOML_HEADER_ONLY=1)
endif()

# All dependencies are Debian 12 packages (see setup.sh); nothing is vendored.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(GSL 2.7 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
find_package(tomlplusplus 3.3 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Threads REQUIRED)

# The Python module links the libraries below into a shared object: position-
# independent code, without semantic interposition so that -fPIC costs the
# executable's inlining nothing.
option(BOUNCEKIT_PYTHON "Build the Python module (python/) when python3-dev and pybind11-dev are found" ON)
if(BOUNCEKIT_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options($<$<CXX_COMPILER_ID:GNU,Clang>:-fno-semantic-interposition>)
endif()

add_subdirectory(core)
add_subdirectory(reduced)
add_subdirectory(cfd)
if(BOUNCEKIT_FUZZ_BUILD)
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(verify)
add_subdirectory(campaign)
add_subdirectory(app)
if(BOUNCEKIT_PYTHON)
  add_subdirectory(python)
endif()
# Optional benchmarks (bench/README.md): need MPI and hypre, skipped otherwise.
option(BOUNCEKIT_BENCH "Build the optional benchmarks in bench/ when their dependencies are found" ON)
if(BOUNCEKIT_BENCH)
  add_subdirectory(bench)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
# The libFuzzer targets (clang), built beside, and their corpus replayed in ctest (label fuzz).
add_subdirectory(fuzz)
