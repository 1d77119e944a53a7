# Tests of the batch area: batches, statistics, collision rates.
fleetbed_add_test(statistics_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/batch/statistics_test.cpp LIBS
  fleetbed::sim)
fleetbed_add_test(batch_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/batch/batch_test.cpp LIBS
  fleetbed::sim)
# batch_test kills and resumes the real program.
add_dependencies(batch_test fleetbed)
fleetbed_add_test(collision_rate_test SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/batch/collision_rate_test.cpp LIBS fleetbed::sim)
# The requirement tests: too slow for the sanitizer subset (.ci/run).
fleetbed_add_test(generator_collision_rate_test SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/batch/generator_collision_rate_test.cpp LIBS fleetbed::sim)
fleetbed_add_test(batch_guard_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/batch/batch_guard_test.cpp LIBS fleetbed::sim)
# batch_guard_test starts the real program under ulimits.
add_dependencies(batch_guard_test fleetbed)
# Outcome figures of a batch; its last test runs `fleetbed import` and `fleetbed batch`.
fleetbed_add_test(batch_outcomes_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/batch/batch_outcomes_test.cpp LIBS fleetbed::sim)
add_dependencies(batch_outcomes_test fleetbed)
