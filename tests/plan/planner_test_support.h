#pragma once
// Helpers shared by the planner tests: scenarios built in code and plan measures.

#include "fleetbed/plan/chomp.h"
#include "fleetbed/scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace fleetbed::test {

inline VehicleSpec make_vehicle(const std::string& name, const Vec2& start, const Vec2& goal,
                                const VehicleModel& model) {
  VehicleSpec v;
  v.name = name;
  v.start = {start.x(), start.y(), std::atan2(goal.y() - start.y(), goal.x() - start.x())};
  v.goal = {goal.x(), goal.y(), v.start.heading};
  v.model = model;
  return v;
}

inline VehicleModel point_model() { return *named_vehicle_model("point"); }

// An agv (1.2 m x 0.7 m, wheelbase 0.8 m, lock 35 deg, 1.5 m/s, 1 m/s^2) from `start` to `goal`.
inline VehicleSpec agv(const std::string& name, const Pose& start, const Pose& goal) {
  VehicleSpec v;
  v.name = name;
  v.start = start;
  v.goal = goal;
  v.model = *named_vehicle_model("agv");
  return v;
}
inline VehicleModel agv_model() { return *named_vehicle_model("agv"); }

// Smallest distance between two vehicles' waypoints of the same time index (m).
inline double min_separation(const PlanResult& plan) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t a = 0; a < plan.trajectories.size(); ++a)
    for (size_t b = a + 1; b < plan.trajectories.size(); ++b) {
      const auto& pa = plan.trajectories[a].points;
      const auto& pb = plan.trajectories[b].points;
      for (size_t k = 0; k < std::min(pa.size(), pb.size()); ++k)
        best = std::min(best, (pa[k] - pb[k]).norm());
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

#include "fleetbed/core/trajectory.h"

namespace fleetbed::test {

// What a car-like plan achieves, measured at its waypoints.
struct CarPlanMeasure {
  double footprint_separation =
      std::numeric_limits<double>::infinity();  // m, between rectangles at equal k
  double obstacle_clearance =
      std::numeric_limits<double>::infinity();  // m, rectangle to obstacle surface
  int curvature_violations = 0;                 // interior waypoints with |kappa| > kappa_max
  double worst_curvature_ratio = 0.0;           // max |kappa| R_min over those
  // The start and goal against the planned headings (waypoint_curvatures: 0 for a plan
  // without end headings), kept apart from the interior: the planner holds the start arc to
  // the limit, the goal arc only with planner.goal_heading_arc (docs/planner.md, "The ends
  // in the plan measure"). end_* are both ends together.
  int end_violations = 0;
  double worst_end_ratio = 0.0;
  int start_violations = 0;
  double worst_start_ratio = 0.0;
  int goal_violations = 0;
  double worst_goal_ratio = 0.0;
  double worst_goal_gap = 0.0;  // m, longest step (a stuck plan jumps)
};

inline CarPlanMeasure measure_car_plan(const Scenario& s, const PlanResult& plan) {
  CarPlanMeasure m;
  std::vector<std::vector<std::vector<Vec2>>> bodies;
  for (size_t r = 0; r < plan.trajectories.size(); ++r) {
    const Trajectory& tr = plan.trajectories[r];
    const VehicleSpec& v = s.vehicles[r];
    const std::vector<double> headings =
        waypoint_headings(tr, v.start.heading, v.goal.heading, v.model.heading_wheelbase());
    std::vector<std::vector<Vec2>> body;
    for (size_t k = 0; k < tr.points.size(); ++k)
      body.push_back(rectangle_corners(tr.points[k], headings[k], v.model.length, v.model.width));
    for (const auto& b : body)
      for (const Obstacle& o : s.world.obstacles)
        m.obstacle_clearance = std::min(m.obstacle_clearance, polygon_obstacle_distance(b, o));
    bodies.push_back(std::move(body));
    if (!v.model.point) {
      const std::vector<double> kappas = waypoint_curvatures(tr);
      for (size_t k = 0; k < kappas.size(); ++k) {
        const double ratio = std::abs(kappas[k]) * v.model.min_turning_radius();
        const bool violates = std::abs(kappas[k]) > v.model.max_curvature();
        if (k == 0 || k + 1 == kappas.size()) {
          m.worst_end_ratio = std::max(m.worst_end_ratio, ratio);
          if (violates) ++m.end_violations;
          (k == 0 ? m.worst_start_ratio : m.worst_goal_ratio) =
              std::max(k == 0 ? m.worst_start_ratio : m.worst_goal_ratio, ratio);
          if (violates) ++(k == 0 ? m.start_violations : m.goal_violations);
        } else {
          m.worst_curvature_ratio = std::max(m.worst_curvature_ratio, ratio);
          if (violates) ++m.curvature_violations;
        }
      }
    }
    for (size_t k = 1; k < tr.points.size(); ++k)
      m.worst_goal_gap = std::max(m.worst_goal_gap, (tr.points[k] - tr.points[k - 1]).norm());
  }
  for (size_t a = 0; a < bodies.size(); ++a)
    for (size_t b = a + 1; b < bodies.size(); ++b)
      for (size_t k = 0; k < std::min(bodies[a].size(), bodies[b].size()); ++k)
        m.footprint_separation =
            std::min(m.footprint_separation, convex_polygon_distance(bodies[a][k], bodies[b][k]));
  return m;
}

// Vehicles evenly on a circle of `radius`, each bound for the antipodal point.
inline Scenario antipodal_swap(int vehicles, double radius, const VehicleModel& model) {
  Scenario s;
  s.name = "antipodal-" + std::to_string(vehicles);
  for (int r = 0; r < vehicles; ++r) {
    const double a = 2.0 * kPi * r / vehicles;
    const Vec2 p(radius * std::cos(a), radius * std::sin(a));
    s.vehicles.push_back(make_vehicle("v" + std::to_string(r), p, -p, model));
  }
  return s;
}

// Two AGVs crossing at right angles in the open.
inline Scenario two_agvs_crossing() {
  Scenario s;
  s.name = "two-agvs-crossing";
  s.vehicles.push_back(make_vehicle("agv1", {0.0, -6.0}, {0.0, 6.0}, agv_model()));
  s.vehicles.push_back(make_vehicle("agv2", {-6.0, 0.0}, {6.0, 0.0}, agv_model()));
  return s;
}

// Four AGVs in a port yard: two rows of container stacks, lanes between them.
inline Scenario port_yard() {
  Scenario s;
  s.name = "port-yard";
  for (double y : {-4.0, 4.0})
    for (double x : {-9.0, 0.0, 9.0})
      s.world.obstacles.push_back(Obstacle::box({x, y}, {6.0, 2.5}, 0.0));
  s.vehicles.push_back(make_vehicle("agv1", {-14.0, 0.0}, {14.0, 0.0}, agv_model()));
  s.vehicles.push_back(make_vehicle("agv2", {14.0, 0.5}, {-14.0, 0.5}, agv_model()));
  s.vehicles.push_back(make_vehicle("agv3", {-4.5, -9.0}, {-4.5, 9.0}, agv_model()));
  s.vehicles.push_back(make_vehicle("agv4", {4.5, 9.0}, {4.5, -9.0}, agv_model()));
  return s;
}

}  // namespace fleetbed::test
