#include "fleetbed/plan/plan_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleetbed {

PlanVehicleMetrics plan_curvature_metrics(const Trajectory& trajectory, const VehicleModel& model) {
  PlanVehicleMetrics vm;
  const double kappa_max = model.max_curvature();
  const double r_min = model.min_turning_radius();
  for (const double signed_kappa : waypoint_curvatures(trajectory)) {
    const double kappa = std::abs(signed_kappa);
    vm.curvature_max = std::max(vm.curvature_max, kappa);
    if (model.point) continue;
    vm.worst_violation = std::max(vm.worst_violation, kappa * r_min);
    if (kappa > kappa_max * (1.0 + 1e-9)) ++vm.violations;
  }
  if (trajectory.end_headings) {
    const EndCurvatures ends =
        end_curvatures(trajectory, trajectory.end_headings->start, trajectory.end_headings->goal);
    vm.ends_counted = true;
    vm.start_curvature = std::abs(ends.start);
    vm.goal_curvature = std::abs(ends.goal);
  }
  return vm;
}

PlanMetrics measure_plan(const Scenario& scenario, const PlanResult& plan) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  PlanMetrics m;
  m.min_separation = inf;
  m.min_footprint_separation = inf;
  m.min_obstacle_clearance = inf;
  const size_t count = std::min(plan.trajectories.size(), scenario.vehicles.size());

  // Footprints at every waypoint, heading from the path.
  std::vector<std::vector<std::vector<Vec2>>> footprints(count);
  for (size_t r = 0; r < count; ++r) {
    const Trajectory& tr = plan.trajectories[r];
    const VehicleSpec& v = scenario.vehicles[r];
    const auto headings =
        waypoint_headings(tr, v.start.heading, v.goal.heading, v.model.heading_wheelbase());
    PlanVehicleMetrics vm = plan_curvature_metrics(tr, v.model);
    if (!vm.ends_counted) {
      const EndCurvatures ends = end_curvatures(tr, v.start.heading, v.goal.heading);
      vm.start_curvature = std::abs(ends.start);
      vm.goal_curvature = std::abs(ends.goal);
    }
    vm.length = path_length(tr);
    for (size_t k = 0; k < tr.points.size(); ++k) {
      footprints[r].push_back(
          vehicle_footprint(v.model, {tr.points[k].x(), tr.points[k].y(), headings[k]}));
      for (const Obstacle& o : scenario.world.obstacles) {
        const double d = v.model.point ? signed_distance(o, tr.points[k]).value
                                       : polygon_obstacle_distance(footprints[r].back(), o);
        m.min_obstacle_clearance = std::min(m.min_obstacle_clearance, d);
      }
    }
    m.vehicles.push_back(vm);
  }
  for (size_t r = 0; r < count; ++r) {
    for (size_t s = r + 1; s < count; ++s) {
      const auto& a = plan.trajectories[r].points;
      const auto& b = plan.trajectories[s].points;
      const size_t n = std::min(a.size(), b.size());
      for (size_t k = 0; k < n; ++k) {
        m.min_separation = std::min(m.min_separation, (a[k] - b[k]).norm());
        m.min_footprint_separation =
            std::min(m.min_footprint_separation,
                     convex_polygon_distance(footprints[r][k], footprints[s][k]));
      }
    }
  }
  return m;
}

}  // namespace fleetbed
