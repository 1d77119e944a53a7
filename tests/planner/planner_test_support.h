#pragma once
// Helpers shared by the planner tests: scenarios built in code and plan measures.

#include "fleetbed/chomp.h"
#include "fleetbed/scenario.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace fleetbed::test {

inline VehicleSpec make_vehicle(const std::string& name, const Vec2& start, const Vec2& goal, const VehicleModel& model) {
  VehicleSpec v;
  v.name = name;
  v.start = {start.x(), start.y(), std::atan2(goal.y() - start.y(), goal.x() - start.x())};
  v.goal = {goal.x(), goal.y(), v.start.heading};
  v.model = model;
  return v;
}

inline VehicleModel point_model() { return *named_vehicle_model("point"); }
inline VehicleModel agv_model() { return *named_vehicle_model("agv"); }

// Smallest distance between two vehicles' waypoints of the same time index (m).
inline double min_separation(const PlanResult& plan) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t a = 0; a < plan.trajectories.size(); ++a)
    for (size_t b = a + 1; b < plan.trajectories.size(); ++b) {
      const auto& pa = plan.trajectories[a].points;
      const auto& pb = plan.trajectories[b].points;
      for (size_t k = 0; k < std::min(pa.size(), pb.size()); ++k) best = std::min(best, (pa[k] - pb[k]).norm());
    }
  return best;
}

// Smallest distance from any waypoint to an obstacle's centre (m).
inline double min_center_distance(const PlanResult& plan, const World& world) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& tr : plan.trajectories)
    for (const Vec2& p : tr.points)
      for (const Obstacle& o : world.obstacles) best = std::min(best, (p - o.center).norm());
  return best;
}

}  // namespace fleetbed::test
