# The `fleetbed` command-line program: parse, call the libraries, report.
add_executable(fleetbed
  main.cpp
  common.cpp
  report.cpp
  cmd_plan.cpp
  cmd_run.cpp
  cmd_render.cpp
  cmd_generate.cpp
  cmd_batch.cpp
)
target_link_libraries(fleetbed PRIVATE fleetbed::engine CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET fleetbed::sim)
  target_link_libraries(fleetbed PRIVATE fleetbed::sim)
endif()
if(TARGET fleetbed::renders)
  target_link_libraries(fleetbed PRIVATE fleetbed::renders)
endif()
fleetbed_warnings(fleetbed)
