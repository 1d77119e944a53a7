#pragma once
/// \file run_report.h
/// The execution part of report.json (DESIGN.md, Measurement), as JSON. The app adds the
/// planner part (app/report.h) and writes the file.

#include "fleetbed/scenario/scenario.h"
#include "fleetbed/sim/runner.h"

#include <nlohmann/json.hpp>

namespace fleetbed::sim {

/// The measured run: {"status", "message", "success", "simulated_time",
/// "collision_count", "collision_counts": {kind: n}, "collisions": [{"t", "a", "b", "kind",
/// "x", "y", "relative_speed"}], "min_vehicle_separation", "min_obstacle_clearance",
/// "warnings": {...}, "vehicles": [{"name", "reached_goal", "time_to_goal", "path_length",
/// "cross_track_rms", "cross_track_max", "schedule_error_max", "plan_violations",
/// "plan_curvature_ratio_max", "steer_saturation_s", "demanded_curvature_max"}]}. Distances
/// that do not exist (one vehicle, no obstacle) and time_to_goal of a vehicle that never
/// arrived are null. Deterministic: holds no wall-clock time.
nlohmann::json execution_report(const Scenario& scenario, const RunResult& run);

/// The wall-clock profile of the run: {"plan_s", "setup_s", "sense_s", ..., "steps",
/// "real_time_factor"}. Varies from run to run; kept apart for that reason.
nlohmann::json timing_report(const RunResult& run);

}  // namespace fleetbed::sim
