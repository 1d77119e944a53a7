#pragma once
// report.json sections shared by `fleetbed plan` and `fleetbed run`.

#include "fleetbed/plan/chomp.h"
#include "fleetbed/scenario/scenario.h"

#include <nlohmann/json.hpp>

namespace fleetbed::app {

/// {"preset", "status", "message", "iterations", "final_grad_norm", "wall_time_s", ...}
nlohmann::json planner_section(const Scenario& scenario, const PlanResult& plan);

/// {"min_separation", "min_obstacle_clearance", ...} measured on the planned waypoints.
nlohmann::json plan_section(const Scenario& scenario, const PlanResult& plan);

/// Per vehicle: {"name", "model", "max_curvature", "plan_curvature_max" (1/m), "plan_curvature_ratio_max"
/// (largest |kappa| R_min), "plan_violations", "plan_end_headings" (the start and goal are
/// among the counted waypoints), "plan_start_curvature_ratio" and "plan_goal_curvature_ratio"
/// (|kappa| R_min of the arcs joining the end headings to the path, counted or not; 0 for a
/// point), "plan_length"}.
nlohmann::json plan_vehicle_entries(const Scenario& scenario, const PlanResult& plan);

/// Serialises a report with a stable key order and a trailing newline.
std::string dump_report(const nlohmann::json& report);

}  // namespace fleetbed::app
