# Tests of the planner area (multi-vehicle CHOMP). The unit tests reach the planner's
# private headers under engine/src.
fleetbed_add_test(thesis_table42_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/planner/thesis_table42_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(chomp_gradient_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/planner/chomp_gradient_test.cpp LIBS fleetbed::engine)
target_include_directories(chomp_gradient_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(chomp_default_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/planner/chomp_default_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(banded_solver_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/planner/banded_solver_test.cpp LIBS fleetbed::engine)
target_include_directories(banded_solver_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(pair_grid_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/planner/pair_grid_test.cpp LIBS fleetbed::engine)
target_include_directories(pair_grid_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(chomp_costs_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/planner/chomp_costs_test.cpp LIBS fleetbed::engine)
target_include_directories(chomp_costs_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(chomp_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/planner/chomp_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(chomp_generated_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/planner/chomp_generated_test.cpp LIBS fleetbed::engine)
