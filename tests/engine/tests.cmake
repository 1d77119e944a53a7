# Tests of the engine's geometry, trajectories, scenario files, plan measurements and file writing.
fleetbed_add_test(geometry_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/engine/geometry_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(scenario_loader_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/engine/scenario_loader_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(scenario_writer_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/engine/scenario_writer_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(plan_metrics_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/engine/plan_metrics_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(output_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/engine/output_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(trajectory_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/engine/trajectory_test.cpp LIBS fleetbed::engine)
