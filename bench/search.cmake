# Benchmarks of the search planner (bench/search_bench.cpp); its fixture is read from tests/data.
fleetbed_add_bench(search_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/search_bench.cpp LIBS
  fleetbed::engine)
target_compile_definitions(search_bench PRIVATE FLEETBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
