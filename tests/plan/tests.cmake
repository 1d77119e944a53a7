# Tests of engine/plan (multi-vehicle CHOMP, plan metrics). The unit tests reach the
# planner's private headers under engine/src.
fleetbed_add_test(thesis_table42_test SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/plan/thesis_table42_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(chomp_gradient_obstacle_test SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/plan/chomp_gradient_obstacle_test.cpp LIBS fleetbed::engine)
target_include_directories(chomp_gradient_obstacle_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(chomp_gradient_interference_test SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/plan/chomp_gradient_interference_test.cpp LIBS fleetbed::engine)
target_include_directories(chomp_gradient_interference_test PRIVATE
  ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(chomp_gradient_endpoint_test SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/plan/chomp_gradient_endpoint_test.cpp LIBS fleetbed::engine)
target_include_directories(chomp_gradient_endpoint_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(chomp_default_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plan/chomp_default_test.cpp
  LIBS fleetbed::engine)
fleetbed_add_test(banded_solver_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plan/banded_solver_test.cpp
  LIBS fleetbed::engine)
target_include_directories(banded_solver_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(chomp_costs_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plan/chomp_costs_test.cpp
  LIBS fleetbed::engine)
target_include_directories(chomp_costs_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(chomp_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plan/chomp_test.cpp LIBS
  fleetbed::engine)
fleetbed_add_test(chomp_generated_test SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/plan/chomp_generated_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(chomp_route_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plan/chomp_route_test.cpp
  LIBS fleetbed::engine)
target_include_directories(chomp_route_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(chomp_endpoint_headings_test SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/plan/chomp_endpoint_headings_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(plan_metrics_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plan/plan_metrics_test.cpp
  LIBS fleetbed::engine)
fleetbed_add_test(chomp_footprint_test SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/plan/chomp_footprint_test.cpp LIBS fleetbed::engine)
target_include_directories(chomp_footprint_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(plan_check_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plan/plan_check_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(search_planner_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plan/search_planner_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(search_motion_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plan/search_motion_test.cpp LIBS fleetbed::engine)
target_include_directories(search_motion_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(search_chomp_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plan/search_chomp_test.cpp
  LIBS fleetbed::engine)
fleetbed_add_test(refine_offsets_test SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/plan/refine_offsets_test.cpp LIBS fleetbed::engine)
target_include_directories(refine_offsets_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(search_space_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plan/search_space_test.cpp LIBS fleetbed::engine)
target_include_directories(search_space_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(search_priorities_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plan/search_priorities_test.cpp LIBS fleetbed::engine)
target_include_directories(search_priorities_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(search_ramp_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plan/search_ramp_test.cpp LIBS fleetbed::engine)
target_include_directories(search_ramp_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
