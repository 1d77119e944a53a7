# fleetbed::engine — geometry, scenario model and loader, vehicle model, trajectories,
# the CHOMP planner and the pure-pursuit tracker. Knows nothing of Box2D or OpenGL.
add_library(fleetbed_engine
  src/geometry.cpp
  src/vehicle_model.cpp
  src/trajectory.cpp
  src/output.cpp
  src/planner_presets.cpp
  src/straight_planner.cpp
  src/scenario_loader.cpp
  src/scenario_checks.cpp
  src/scenario_writer.cpp
  src/trace.cpp
  src/large_buffer.cpp
  src/plan_metrics.cpp
)
add_library(fleetbed::engine ALIAS fleetbed_engine)
target_include_directories(fleetbed_engine
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fleetbed_engine PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
fleetbed_warnings(fleetbed_engine)

# Each part's sources are listed in its own file (explicitly, no globbing).
include(${CMAKE_CURRENT_SOURCE_DIR}/planner_sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/tracker_sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/run_files_sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/generators_sources.cmake)
