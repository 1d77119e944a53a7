# fleetbed::engine — everything before physics and pixels, in rooms by pipeline stage.
# Dependencies run one way: core -> scenario -> plan / track -> record. Knows nothing of
# Box2D or OpenGL. Public headers are under include/fleetbed/ROOM/, sources and private
# headers under src/ROOM/.
add_library(fleetbed_engine)
# core/: geometry, trajectories, vehicle models, scenario fields, the uniform grid
target_sources(fleetbed_engine PRIVATE
  src/core/geometry.cpp
  src/core/number_text.cpp
  src/core/physics_limits.cpp
  src/core/uniform_grid.cpp
  src/core/trajectory.cpp
  src/core/vehicle_model.cpp
)
# scenario/: scenario model, loader and its checks, writer, planner presets, generators
# (the registry and entry points in generators.cpp, one file per generator)
target_sources(fleetbed_engine PRIVATE
  src/scenario/departure.cpp
  src/scenario/generators.cpp
  src/scenario/generators_antipodal.cpp
  src/scenario/generators_intersection.cpp
  src/scenario/generators_random.cpp
  src/scenario/generators_terminal.cpp
  src/scenario/overrides.cpp
  src/scenario/import_clcbs.cpp
  src/scenario/planner_presets.cpp
  src/scenario/scenario_checks.cpp
  src/scenario/scenario_loader.cpp
  src/scenario/scenario_writer.cpp
)
# plan/: plans: multi-vehicle CHOMP (problem, iteration, one file per objective term, banded solver,
# route), the search planner (space-time hybrid A*), straight baseline, plan metrics
target_sources(fleetbed_engine PRIVATE
  src/plan/banded_solver.cpp
  src/plan/chomp.cpp
  src/plan/chomp_costs.cpp
  src/plan/chomp_curvature.cpp
  src/plan/chomp_footprint.cpp
  src/plan/chomp_interference.cpp
  src/plan/chomp_obstacle.cpp
  src/plan/chomp_problem.cpp
  src/plan/chomp_route.cpp
  src/plan/chomp_smoothness.cpp
  src/plan/chomp_speed.cpp
  src/plan/plan_metrics.cpp
  src/plan/plan_check.cpp
  src/plan/plan_check_footprints.cpp
  src/plan/planners.cpp
  src/plan/refine_gaps.cpp
  src/plan/refine_offsets.cpp
  src/plan/refine_planner.cpp
  src/plan/search_motion.cpp
  src/plan/search_ramp.cpp
  src/plan/search_planner.cpp
  src/plan/search_priorities.cpp
  src/plan/search_problem.cpp
  src/plan/search_space.cpp
  src/plan/search_vehicle.cpp
  src/plan/straight_planner.cpp
)
# track/: pure pursuit and its projection onto the plan
target_sources(fleetbed_engine PRIVATE
  src/track/tracked_path.cpp
  src/track/tracker.cpp
)
# record/: file helpers, trace, run folder (one reader and one writer per file), report.json,
# number formatting
target_sources(fleetbed_engine PRIVATE
  src/record/csv.cpp
  src/record/files.cpp
  src/record/huge_pages.cpp
  src/record/external_plan.cpp
  src/record/external_plan_retime.cpp
  src/record/output.cpp
  src/record/report_json.cpp
  src/record/run_folder.cpp
  src/record/trace.cpp
)
add_library(fleetbed::engine ALIAS fleetbed_engine)
target_include_directories(fleetbed_engine
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# report.json is written and read with nlohmann_json (record/report_json.cpp); it stays private.
target_link_libraries(fleetbed_engine PUBLIC Eigen3::Eigen PRIVATE yaml-cpp
  nlohmann_json::nlohmann_json)
# OMPL gives the search planner its Reeds-Shepp and Dubins curves (plan/search_space.cpp);
# private, like yaml-cpp: no public header names it. OMPL 1.5 exports variables, no target,
# and OMPL_LIBRARIES goes on to name Boost's development libraries, which its curves do not
# need: link libompl alone (the first entry); it brings its own Boost runtime with it.
list(GET OMPL_LIBRARIES 0 FLEETBED_OMPL_LIBRARY)
target_include_directories(fleetbed_engine SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(fleetbed_engine PRIVATE ${FLEETBED_OMPL_LIBRARY})
fleetbed_warnings(fleetbed_engine)
