# The Python module `bouncekit` (docs/python.md): the reduced models through
# pybind11, built into build/python/bouncekit when Debian's python3-dev and
# pybind11-dev are present (skipped with a message otherwise).
#
# Debian's interpreter first: its numpy and pytest are the module's (a pyenv
# or venv python3 earlier in PATH may have neither). -DPython_EXECUTABLE=...
# chooses another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "bouncekit: no Python module (needs python3-dev and pybind11-dev; ./setup.sh installs them)")
  set(BOUNCEKIT_PYTHON_TESTS OFF PARENT_SCOPE)
  return()
endif()
set(BOUNCEKIT_PYTHON_EXE ${Python_EXECUTABLE} PARENT_SCOPE)
# Its tests need numpy and pytest (python3-numpy, python3-pytest).
execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy, pytest" RESULT_VARIABLE no_test_modules
                OUTPUT_QUIET ERROR_QUIET)
if(no_test_modules)
  message(STATUS "bouncekit: the Python module's tests need numpy and pytest for ${Python_EXECUTABLE}: not added")
  set(BOUNCEKIT_PYTHON_TESTS OFF PARENT_SCOPE)
else()
  set(BOUNCEKIT_PYTHON_TESTS ON PARENT_SCOPE)
endif()

set(package_dir ${CMAKE_BINARY_DIR}/python/bouncekit)
pybind11_add_module(bouncekit_python MODULE src/module.cpp src/convert.cpp)
set_target_properties(bouncekit_python PROPERTIES OUTPUT_NAME _bouncekit LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(bouncekit_python PRIVATE bouncekit_reduced bouncekit_core nlohmann_json::nlohmann_json
                      bouncekit_warnings)

# The pure-Python part beside the extension, copied at every build.
set(py_files __init__.py _read_run.py)
set(copied)
foreach(f ${py_files})
  add_custom_command(OUTPUT ${package_dir}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/bouncekit/${f} ${package_dir}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bouncekit/${f})
  list(APPEND copied ${package_dir}/${f})
endforeach()
add_custom_target(bouncekit_python_files ALL DEPENDS ${copied})
add_dependencies(bouncekit_python bouncekit_python_files)
