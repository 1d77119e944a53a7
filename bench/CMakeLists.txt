# Google Benchmark programs. Each area lists its own benchmark files.
function(fleetbed_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  fleetbed_warnings(${name})
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/planner.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/search.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/plan_time.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/renders.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/batch.cmake)
