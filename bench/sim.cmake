# Benchmarks of the sim area.
# Both programs build a bare Box2D world with sim's private world helpers (sim/src/world.h).
fleetbed_add_bench(sim_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sim_bench.cpp
  LIBS fleetbed::sim box2d::box2d)
target_include_directories(sim_bench PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
# Instruction counts of the same step under callgrind (no Google Benchmark).
add_executable(sim_count ${CMAKE_CURRENT_SOURCE_DIR}/sim_count.cpp)
target_link_libraries(sim_count PRIVATE fleetbed::sim box2d::box2d)
target_include_directories(sim_count PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
fleetbed_warnings(sim_count)
