# Tests of engine/core: geometry, trajectories, vehicle models, grids, large buffers.
fleetbed_add_test(geometry_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/geometry_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(trajectory_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/trajectory_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(pair_grid_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/pair_grid_test.cpp LIBS fleetbed::engine)
target_include_directories(pair_grid_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(large_buffer_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/large_buffer_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(vehicle_model_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/vehicle_model_test.cpp LIBS fleetbed::engine)
