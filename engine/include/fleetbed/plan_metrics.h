#pragma once
/// \file plan_metrics.h
/// Measurements of a plan before it is executed: separation between vehicles at equal
/// time indices, clearance from obstacles, and turning-radius violations.

#include "fleetbed/chomp.h"
#include "fleetbed/scenario.h"

#include <vector>

namespace fleetbed {

/// One vehicle's planned path.
struct PlanVehicleMetrics {
  double curvature_max = 0.0;       ///< largest |Menger curvature| over the waypoints, 1/m
  int violations = 0;               ///< waypoints with |curvature| > kappa_max (0 for the point model)
  double worst_violation = 0.0;     ///< largest |curvature| * R_min (above 1 is a violation; 0 for point)
  double length = 0.0;              ///< path length, m
};

/// The whole plan. Distances in metres; infinity where there is nothing to measure
/// (one vehicle, no obstacles).
struct PlanMetrics {
  double min_separation = 0.0;            ///< between two vehicles' waypoints of the same time index
  double min_footprint_separation = 0.0;  ///< between their footprints there (heading from the path)
  double min_obstacle_clearance = 0.0;    ///< waypoint (point model) or footprint to obstacle surface
  std::vector<PlanVehicleMetrics> vehicles;
};

/// The curvature part of PlanVehicleMetrics for one trajectory (length left 0): a waypoint
/// violates when |kappa| > kappa_max (1 + 1e-9), the tolerance keeping an arc of exactly
/// R_min legal despite rounding. The point model never violates.
PlanVehicleMetrics plan_curvature_metrics(const Trajectory& trajectory, const VehicleModel& model);

/// Measures `plan` (trajectories in the scenario's vehicle order).
PlanMetrics measure_plan(const Scenario& scenario, const PlanResult& plan);

/// The footprint rectangle of a vehicle at a pose (a point model gives a 1 mm square).
std::vector<Vec2> footprint_at(const VehicleModel& model, const Pose& pose);

}  // namespace fleetbed
