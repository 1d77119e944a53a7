# Planning time per instance over sets of imported CL-CBS instances (bench/plan_time_bench.cpp);
# its baseline fixture is read from tests/data.
fleetbed_add_bench(plan_time_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plan_time_bench.cpp LIBS
  fleetbed::engine fleetbed::sim)
target_compile_definitions(plan_time_bench PRIVATE FLEETBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
