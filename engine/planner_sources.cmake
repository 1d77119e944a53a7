# Sources of the planner part of fleetbed::engine (multi-vehicle CHOMP).
target_sources(fleetbed_engine PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/src/banded_solver.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/chomp_costs.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/chomp_footprint.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/pair_grid.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/chomp_route.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/chomp_problem.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/chomp_smoothness.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/chomp_obstacle.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/chomp_interference.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/chomp_curvature.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/chomp_speed.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/chomp.cpp
)
