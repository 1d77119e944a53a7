# Tests of the command-line program (end to end) and of its documentation.
fleetbed_add_test(scenarios_readme_test SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/app/scenarios_readme_test.cpp LIBS fleetbed_cli)
fleetbed_add_test(generator_keys_test SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/app/generator_keys_test.cpp LIBS fleetbed_cli)
fleetbed_add_test(cli_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/app/cli_test.cpp LIBS
  fleetbed::engine)
add_dependencies(cli_test fleetbed)
fleetbed_add_test(hello_world_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/app/hello_world_test.cpp LIBS
  fleetbed::sim)
fleetbed_add_test(golden_outputs_test SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/app/golden_outputs_test.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(golden_outputs_test fleetbed)
fleetbed_add_test(cli_input_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/app/cli_input_test.cpp
  LIBS fleetbed::engine)
add_dependencies(cli_input_test fleetbed)
fleetbed_add_test(import_command_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/app/import_command_test.cpp)
add_dependencies(import_command_test fleetbed)
fleetbed_add_test(check_command_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/app/check_command_test.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(check_command_test fleetbed)
# The tree's layout rules: clang-format, 100 columns, 450 lines, the engine's rooms.
add_test(NAME layout COMMAND ${PROJECT_SOURCE_DIR}/tools/check-layout.sh ${PROJECT_SOURCE_DIR})
fleetbed_add_test(external_plan_command_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/app/external_plan_command_test.cpp
  LIBS fleetbed::engine nlohmann_json::nlohmann_json)
add_dependencies(external_plan_command_test fleetbed)
