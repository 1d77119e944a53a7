# fleetbed::sim — Box2D world, car bodies, contact recording, runner, batch runner.
# Knows nothing of OpenGL.
add_library(fleetbed_sim
  src/world.cpp
  src/car.cpp
  src/contact_recorder.cpp
  src/measurement.cpp
  src/simulation.cpp
  src/runner.cpp
  src/run_report.cpp
)
add_library(fleetbed::sim ALIAS fleetbed_sim)
target_include_directories(fleetbed_sim
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# box2d is private: no public header of fleetbed::sim names a Box2D type (the world and the
# car bodies are behind Simulation).
target_link_libraries(fleetbed_sim PUBLIC fleetbed::engine nlohmann_json::nlohmann_json
  PRIVATE box2d::box2d)
fleetbed_warnings(fleetbed_sim)
include(${CMAKE_CURRENT_SOURCE_DIR}/batch_sources.cmake)
