# Benchmarks of the renders area.
if(TARGET fleetbed::renders)
  fleetbed_add_bench(renders_bench
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/renders_bench.cpp
    LIBS fleetbed::renders)
endif()
