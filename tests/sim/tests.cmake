# Tests of the sim area.
# The car and world helpers are private to fleetbed::sim (they hand out Box2D types): the test
# reaches their headers in sim/src and links Box2D itself.
fleetbed_add_test(car_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sim/car_test.cpp LIBS fleetbed::sim
  box2d::box2d)
target_include_directories(car_test PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
fleetbed_add_test(runner_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sim/runner_test.cpp LIBS
  fleetbed::sim)
fleetbed_add_test(run_command_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sim/run_command_test.cpp LIBS
  fleetbed_cli)
# The separation meter is private to fleetbed::sim: the test reaches its header in sim/src.
fleetbed_add_test(separation_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sim/separation_test.cpp LIBS
  fleetbed::sim)
target_include_directories(separation_test PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
# One steering-lock rule through the loader, the checks, the planner and the runner.
fleetbed_add_test(steering_lock_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sim/steering_lock_test.cpp
  LIBS fleetbed::sim)
# Reverse gear end to end: the checker and the tracker in Box2D on plans with cusps.
fleetbed_add_test(reverse_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sim/reverse_test.cpp LIBS
  fleetbed::sim)
# An external plan runs and measures as the same trajectories given in code.
fleetbed_add_test(external_run_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sim/external_run_test.cpp
  LIBS fleetbed::sim)
# Honest success: the outcome rule (private to fleetbed::sim, in sim/src) and executed runs.
fleetbed_add_test(success_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sim/success_test.cpp LIBS
  fleetbed::sim)
target_include_directories(success_test PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
