#include "fleetbed/plan/search_chomp.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleetbed {

namespace {

// Radius (m) around an obstacle's centre that holds all of it.
double obstacle_reach(const Obstacle& o) {
  double reach = o.radius;
  for (const Vec2& v : o.vertices) reach = std::max(reach, (v - o.center).norm());
  return reach;
}

// Smallest distance (m) from the polygon's corners to the bounds' edges, negative outside.
double bounds_gap(const std::vector<Vec2>& polygon, const Bounds& b) {
  double gap = std::numeric_limits<double>::infinity();
  for (const Vec2& p : polygon)
    gap =
        std::min({gap, p.x() - b.min.x(), b.max.x() - p.x(), p.y() - b.min.y(), b.max.y() - p.y()});
  return gap;
}

}  // namespace

PlanGaps plan_gaps(const Scenario& scenario, const std::vector<Trajectory>& plan) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  PlanGaps gaps{kInfinity, kInfinity};
  const size_t vehicles = std::min(plan.size(), scenario.vehicles.size());
  std::vector<std::vector<double>> headings;
  size_t samples = 0;
  for (size_t r = 0; r < vehicles; ++r) {
    const VehicleSpec& v = scenario.vehicles[r];
    headings.push_back(
        waypoint_headings(plan[r], v.start.heading, v.goal.heading, v.model.heading_wheelbase()));
    samples = std::max(samples, plan[r].points.size());
  }
  std::vector<double> reach;
  for (const Obstacle& o : scenario.world.obstacles) reach.push_back(obstacle_reach(o));
  std::vector<std::vector<Vec2>> bodies(vehicles);
  std::vector<Vec2> centres(vehicles);
  for (size_t t = 0; t < samples; ++t) {
    // The footprints at sample t (a finished vehicle at its last sample).
    for (size_t r = 0; r < vehicles; ++r) {
      const size_t k = std::min(t, plan[r].points.size() - 1);
      centres[r] = plan[r].points[k];
      bodies[r] = vehicle_footprint(scenario.vehicles[r].model,
                                    Pose{centres[r].x(), centres[r].y(), headings[r][k]});
    }
    for (size_t r = 0; r < vehicles; ++r) {
      const double radius = scenario.vehicles[r].model.bounding_radius();
      // Other vehicles: bounding circles first.
      for (size_t s = r + 1; s < vehicles; ++s) {
        const double apart = (centres[r] - centres[s]).norm() - radius -
                             scenario.vehicles[s].model.bounding_radius();
        if (apart >= gaps.vehicle) continue;
        gaps.vehicle = std::min(gaps.vehicle, convex_polygon_distance(bodies[r], bodies[s]));
      }
      // Obstacles and the world's bounds.
      for (size_t i = 0; i < scenario.world.obstacles.size(); ++i) {
        const Obstacle& o = scenario.world.obstacles[i];
        if ((centres[r] - o.center).norm() - radius - reach[i] >= gaps.obstacle) continue;
        gaps.obstacle = std::min(gaps.obstacle, polygon_obstacle_distance(bodies[r], o));
      }
      if (scenario.world.bounds)
        gaps.obstacle = std::min(gaps.obstacle, bounds_gap(bodies[r], *scenario.world.bounds));
    }
  }
  return gaps;
}

}  // namespace fleetbed
