# GoogleTest suites, one file per unit, in folders that mirror the source rooms.
# Each folder lists its own test files.
include(GoogleTest)

# Adds a GoogleTest executable `name` from `sources`, linked to `libs`, registered with CTest.
function(fleetbed_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    FLEETBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLEETBED_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  fleetbed_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "DISPLAY=")
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/core/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/scenario/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/plan/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/track/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/record/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/renders/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/app/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/batch/tests.cmake)
