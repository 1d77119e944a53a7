# Tests of engine/scenario: the loader and its checks, the writer, the generators.
fleetbed_add_test(scenario_loader_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/scenario/scenario_loader_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario/scenario_limits_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario/placement_test.cpp
  LIBS fleetbed::engine)
# placement_test.cpp tests the loader's private placement rule (scenario/scenario_checks.h).
target_include_directories(scenario_loader_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fleetbed_add_test(scenario_writer_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/scenario/scenario_writer_test.cpp
  LIBS fleetbed::engine)
fleetbed_add_test(generators_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/scenario/generators_test.cpp
  LIBS fleetbed::engine)
fleetbed_add_test(overrides_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/scenario/overrides_test.cpp
  LIBS fleetbed::engine)
fleetbed_add_test(import_clcbs_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/scenario/import_clcbs_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(departure_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/scenario/departure_test.cpp LIBS fleetbed::engine)
