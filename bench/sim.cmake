# Benchmarks of the sim area.
fleetbed_add_bench(sim_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sim_bench.cpp LIBS fleetbed::sim)
# Instruction counts of the same step under callgrind (no Google Benchmark).
add_executable(sim_count ${CMAKE_CURRENT_SOURCE_DIR}/sim_count.cpp)
target_link_libraries(sim_count PRIVATE fleetbed::sim)
fleetbed_warnings(sim_count)
