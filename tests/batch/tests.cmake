# Tests of the batch area: generators, batches, statistics, collision rates.
fleetbed_add_test(generators_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/batch/generators_test.cpp LIBS fleetbed::engine)
