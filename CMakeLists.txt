cmake_minimum_required(VERSION 3.20)
project(fleetbed VERSION 0.1.0 LANGUAGES CXX)

# Options -------------------------------------------------------------------
option(FLEETBED_WERROR "Treat compiler warnings as errors" OFF)
option(FLEETBED_BUILD_TESTS "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(FLEETBED_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(FLEETBED_BUILD_RENDERS "Build the OSMesa renderer" ON)
option(FLEETBED_BUILD_PYTHON "Build the fleetbed Python module (skipped without pybind11)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Dependencies (Debian 12 packages, see README) -------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(box2d 2.4 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ompl 1.5 REQUIRED)
find_package(Threads REQUIRED)
if(FLEETBED_BUILD_RENDERS)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
endif()

# Warnings are set per target through this helper.
function(fleetbed_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -pedantic)
  if(FLEETBED_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

add_subdirectory(engine)
add_subdirectory(sim)
if(FLEETBED_BUILD_RENDERS)
  add_subdirectory(renders)
endif()
add_subdirectory(app)

if(FLEETBED_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(FLEETBED_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
# The Python module (python/CMakeLists.txt), after the tests: its pytest suite registers with
# CTest. Skipped with a message when Python, its headers, numpy or pybind11 are missing, so
# the C++ build never depends on them.
if(FLEETBED_BUILD_PYTHON)
  add_subdirectory(python)
endif()
