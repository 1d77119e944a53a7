#include "fleetbed/plan/chomp.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace fleetbed {

double planning_time_step(const Scenario& scenario) {
  const PlannerParams& p = scenario.planner;
  if (p.dt > 0.0) return p.dt;
  double horizon = 1.0;  // s, never plan a trip shorter than this
  for (const VehicleSpec& v : scenario.vehicles) {
    const double distance = (v.goal.position() - v.start.position()).norm();
    const double speed = std::max(1e-3, p.cruise_speed_fraction * v.model.max_speed);
    horizon = std::max(horizon, distance / speed);
  }
  return horizon / static_cast<double>(p.waypoints + 1);
}

PlanResult plan_straight(const Scenario& scenario) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  const int n = scenario.planner.waypoints;
  if (n < 1) {
    result.status = PlannerStatus::invalid_input;
    result.message = "planner.waypoints must be at least 1";
    return result;
  }
  const double dt = planning_time_step(scenario);
  for (const VehicleSpec& v : scenario.vehicles) {
    Trajectory tr;
    tr.vehicle = v.name;
    tr.dt = dt;
    tr.points.reserve(static_cast<size_t>(n) + 2);
    for (int k = 0; k <= n + 1; ++k) {
      const double f = static_cast<double>(k) / static_cast<double>(n + 1);
      tr.points.push_back((1.0 - f) * v.start.position() + f * v.goal.position());
    }
    result.trajectories.push_back(std::move(tr));
  }
  result.status = PlannerStatus::converged;
  result.message = "straight lines, no optimisation";
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace fleetbed
