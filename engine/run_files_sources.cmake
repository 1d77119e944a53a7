# Sources of the run_files part of fleetbed::engine.
target_sources(fleetbed_engine PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/run_files.cpp)
# report.json is parsed with nlohmann_json; it stays private to the engine.
target_link_libraries(fleetbed_engine PRIVATE nlohmann_json::nlohmann_json)
