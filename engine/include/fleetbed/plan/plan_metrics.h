#pragma once
/// \file plan_metrics.h
/// Measurements of a plan before it is executed: separation between vehicles at equal
/// time indices, clearance from obstacles, and turning-radius violations.

#include "fleetbed/plan/plan_result.h"
#include "fleetbed/scenario/scenario.h"

#include <vector>

namespace fleetbed {

/// One vehicle's planned path. The curvature of a waypoint is waypoint_curvatures(): the
/// Menger curvature inside, and at the start and goal the arc joining the end's heading to
/// the path, but only when the plan was made to respect those headings
/// (Trajectory::end_headings, `ends_counted`).
struct PlanVehicleMetrics {
  double curvature_max = 0.0;  ///< largest |curvature| over the waypoints, 1/m
  int violations = 0;          ///< waypoints with |curvature| > kappa_max (0 for the point model)
  double worst_violation =
      0.0;  ///< largest |curvature| * R_min (above 1 is a violation; 0 for point)
  bool ends_counted =
      false;  ///< the start and goal are among the waypoints above (the plan carries end headings)
  /// |curvature| of the arc from the start pose, along its heading, to the first waypoint
  /// that moved, and of the arc from the last one into the goal along its heading, 1/m
  /// (end_curvatures). Counted above only when ends_counted; otherwise measured against the
  /// scenario's headings by measure_plan() and only reported (plan_curvature_metrics() leaves
  /// them 0 then).
  double start_curvature = 0.0;
  double goal_curvature = 0.0;
  double length = 0.0;  ///< path length, m
};

/// The whole plan. Distances in metres; infinity where there is nothing to measure
/// (one vehicle, no obstacles).
struct PlanMetrics {
  double min_separation = 0.0;  ///< between two vehicles' waypoints of the same time index
  double min_footprint_separation =
      0.0;                              ///< between their footprints there (heading from the path)
  double min_obstacle_clearance = 0.0;  ///< waypoint (point model) or footprint to obstacle surface
  std::vector<PlanVehicleMetrics> vehicles;
};

/// The curvature part of PlanVehicleMetrics for one trajectory (length left 0): a waypoint
/// violates when |kappa| > kappa_max (1 + 1e-9), the tolerance keeping an arc of exactly
/// R_min legal despite rounding. The start and goal count when the trajectory carries its
/// end headings. The point model never violates.
PlanVehicleMetrics plan_curvature_metrics(const Trajectory& trajectory, const VehicleModel& model);

/// Measures `plan` (trajectories in the scenario's vehicle order). For a trajectory without
/// end headings, start_curvature and goal_curvature are measured against the vehicle's
/// start and goal headings, for the report only: such a plan fixed positions only.
PlanMetrics measure_plan(const Scenario& scenario, const PlanResult& plan);

}  // namespace fleetbed
