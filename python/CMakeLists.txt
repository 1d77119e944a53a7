# The `fleetbed` Python module (docs/python.md): a package BUILD/python/fleetbed/ holding the
# compiled extension `_core` (pybind11) and the pure-Python layer of python/fleetbed/. A user
# imports it with PYTHONPATH=BUILD/python. Built against Debian's /usr/bin/python3 (the
# interpreter python3-numpy and python3-pytest install into) unless Python3_EXECUTABLE says
# otherwise. Anything missing skips the module with a message; the C++ build goes on.

# An extension built with -fsanitize cannot be imported by an uninstrumented interpreter
# (the sanitizer runtime must come first): the sanitizer builds of CI leave the module out.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "fleetbed Python module: skipped (sanitizer flags in CMAKE_CXX_FLAGS)")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the module")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(STATUS "fleetbed Python module: skipped (no Python 3 with its headers: python3-dev)")
  return()
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "fleetbed Python module: skipped (pybind11 not found: pybind11-dev)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy"
  RESULT_VARIABLE FLEETBED_NUMPY_MISSING OUTPUT_QUIET ERROR_QUIET)
if(FLEETBED_NUMPY_MISSING)
  message(STATUS "fleetbed Python module: skipped (${Python3_EXECUTABLE} has no numpy: "
    "python3-numpy)")
  return()
endif()
message(STATUS "fleetbed Python module: for ${Python3_EXECUTABLE} ${Python3_VERSION}, "
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python")

# The extension is a shared object: the static libraries it links are built position
# independent (the command-line program links the same objects). fleetbed_cli holds the
# steps of `fleetbed batch` around its runs (app/batch_steps.h), which fleetbed.batch() takes.
foreach(library fleetbed_engine fleetbed_sim fleetbed_renders fleetbed_cli)
  if(TARGET ${library})
    set_property(TARGET ${library} PROPERTY POSITION_INDEPENDENT_CODE ON)
  endif()
endforeach()

set(FLEETBED_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/fleetbed)
pybind11_add_module(fleetbed_python
  src/module.cpp
  src/scenario_bindings.cpp
  src/plan_bindings.cpp
  src/run_bindings.cpp
  src/batch_bindings.cpp
)
set_target_properties(fleetbed_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${FLEETBED_PYTHON_PACKAGE})
target_include_directories(fleetbed_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fleetbed_python PRIVATE fleetbed_cli fleetbed::sim yaml-cpp
  nlohmann_json::nlohmann_json)
if(TARGET fleetbed::renders)
  target_link_libraries(fleetbed_python PRIVATE fleetbed::renders)
  target_compile_definitions(fleetbed_python PRIVATE FLEETBED_HAVE_RENDERS=1)
endif()
fleetbed_warnings(fleetbed_python)

# The pure-Python part of the package, copied beside the extension (configure_file reruns
# CMake when a file changes).
foreach(file __init__.py)
  configure_file(fleetbed/${file} ${FLEETBED_PYTHON_PACKAGE}/${file} COPYONLY)
endforeach()

if(FLEETBED_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
    RESULT_VARIABLE FLEETBED_PYTEST_MISSING OUTPUT_QUIET ERROR_QUIET)
  if(FLEETBED_PYTEST_MISSING)
    message(STATUS "fleetbed Python tests: skipped (${Python3_EXECUTABLE} has no pytest: "
      "python3-pytest)")
  else()
    # One CTest test runs the whole pytest suite against the built package and the built CLI.
    add_test(NAME python_module
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
        ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set(FLEETBED_PYTHON_TEST_ENV PYTHONPATH=${PROJECT_BINARY_DIR}/python
      FLEETBED_CLI=$<TARGET_FILE:fleetbed> FLEETBED_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      MPLBACKEND=Agg DISPLAY=)
    set_tests_properties(python_module PROPERTIES ENVIRONMENT "${FLEETBED_PYTHON_TEST_ENV}")
  endif()
endif()
