# Sources of the tracker part of fleetbed::engine.
target_sources(fleetbed_engine PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/tracker.cpp)
