# Sources of the scenario generators of fleetbed::engine.
target_sources(fleetbed_engine PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/generators.cpp)
