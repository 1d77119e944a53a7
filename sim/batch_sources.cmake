# Sources of the batch runner and its statistics (fleetbed::sim).
target_sources(fleetbed_sim PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/src/statistics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/batch_results.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/batch_summary.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/batch_files.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/batch_runner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/batch_merge.cpp
)
# The worker threads of run_batch().
target_link_libraries(fleetbed_sim PUBLIC Threads::Threads)
