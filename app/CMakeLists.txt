# The `fleetbed` command-line program: parse, call the libraries, report.
# Everything but main() is a library, so that tests can call the commands' parts.
add_library(fleetbed_cli STATIC
  common.cpp
  cmd_plan.cpp
  cmd_run.cpp
  cmd_render.cpp
  render_options.cpp
  cmd_generate.cpp
  cmd_import.cpp
  cmd_check.cpp
  plan_file_flags.cpp
  check_report.cpp
  cmd_batch.cpp
  cmd_keys.cpp
)
# The built-in default scenario is compiled in, so `fleetbed run` works from any folder.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/scenarios/port-terminal.yaml)
file(READ ${PROJECT_SOURCE_DIR}/scenarios/port-terminal.yaml FLEETBED_DEFAULT_SCENARIO)
configure_file(default_scenario.h.in ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.h @ONLY)
target_include_directories(fleetbed_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE
  ${CMAKE_CURRENT_BINARY_DIR})

target_link_libraries(fleetbed_cli PUBLIC fleetbed::engine CLI11::CLI11 nlohmann_json::nlohmann_json
  Threads::Threads)
if(TARGET fleetbed::sim)
  target_link_libraries(fleetbed_cli PUBLIC fleetbed::sim)
endif()
if(TARGET fleetbed::renders)
  target_link_libraries(fleetbed_cli PUBLIC fleetbed::renders)
endif()
fleetbed_warnings(fleetbed_cli)

add_executable(fleetbed main.cpp)
target_link_libraries(fleetbed PRIVATE fleetbed_cli)
fleetbed_warnings(fleetbed)
