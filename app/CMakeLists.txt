# The `fleetbed` command-line program: parse, call the libraries, report.
add_executable(fleetbed
  main.cpp
  common.cpp
  report.cpp
  cmd_plan.cpp
  cmd_run.cpp
  cmd_render.cpp
  render_options.cpp
  cmd_generate.cpp
  cmd_batch.cpp
  cmd_keys.cpp
)
# The built-in default scenario is compiled in, so `fleetbed run` works from any folder.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/port-terminal.yaml)
file(READ ${PROJECT_SOURCE_DIR}/scenarios/port-terminal.yaml FLEETBED_DEFAULT_SCENARIO)
configure_file(default_scenario.h.in ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.h @ONLY)
target_include_directories(fleetbed PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})

target_link_libraries(fleetbed PRIVATE fleetbed::engine CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET fleetbed::sim)
  target_link_libraries(fleetbed PRIVATE fleetbed::sim)
endif()
if(TARGET fleetbed::renders)
  target_link_libraries(fleetbed PRIVATE fleetbed::renders)
endif()
fleetbed_warnings(fleetbed)
