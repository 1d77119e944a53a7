# Benchmarks of the planner area. They reach the planner's private headers under engine/src.
fleetbed_add_bench(planner_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/planner_bench.cpp LIBS
  fleetbed::engine)
target_include_directories(planner_bench PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
