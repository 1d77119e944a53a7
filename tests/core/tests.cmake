# Tests of engine/core: geometry, numbers as text, trajectories, vehicle models, the uniform
# grid.
fleetbed_add_test(geometry_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/geometry_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(number_text_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/number_text_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(trajectory_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/trajectory_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(uniform_grid_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/uniform_grid_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(vehicle_model_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/vehicle_model_test.cpp LIBS fleetbed::engine)
