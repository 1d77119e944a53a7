# Benchmarks of the batch area.
fleetbed_add_bench(batch_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/batch_bench.cpp LIBS
  fleetbed::sim)
