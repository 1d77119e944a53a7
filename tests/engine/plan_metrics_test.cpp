// Plan measurements on hand-built plans.
#include "fleetbed/plan_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fleetbed {
namespace {

Scenario two_vehicle_scenario(const char* model) {
  Scenario s;
  s.world.obstacles.push_back(Obstacle::circle({0.0, 5.0}, 1.0));
  for (int i = 0; i < 2; ++i) {
    VehicleSpec v;
    v.name = i == 0 ? "a" : "b";
    v.model = *named_vehicle_model(model);
    s.vehicles.push_back(v);
  }
  return s;
}

TEST(PlanMetrics, SeparationAndClearanceOfStraightPlans) {
  Scenario s = two_vehicle_scenario("point");
  PlanResult plan;
  Trajectory a{"a", 1.0, {{0, 0}, {1, 0}, {2, 0}, {3, 0}}};
  Trajectory b{"b", 1.0, {{3, 2}, {2, 2}, {1, 2}, {0, 2}}};
  plan.trajectories = {a, b};
  const PlanMetrics m = measure_plan(s, plan);
  // Same time index pairs: (0,0)-(3,2), (1,0)-(2,2): sqrt(1+4), ...
  EXPECT_NEAR(m.min_separation, std::sqrt(5.0), 1e-12);
  // Closest waypoint to the circle (0, 5) r 1: (0, 2) at distance 3 - 1.
  EXPECT_NEAR(m.min_obstacle_clearance, 2.0, 1e-12);
  EXPECT_EQ(m.vehicles[0].violations, 0);
  EXPECT_NEAR(m.vehicles[0].length, 3.0, 1e-12);
}

TEST(PlanMetrics, CountsTurnsTighterThanTheLock) {
  Scenario s = two_vehicle_scenario("agv");  // R_min = 0.8 / tan 35 deg = 1.1425 m
  const double r_min = s.vehicles[0].model.min_turning_radius();
  auto arc = [](double radius, int count) {
    Trajectory t{"x", 1.0, {}};
    for (int k = 0; k < count; ++k) {
      const double a = 0.2 * k;
      t.points.emplace_back(20 + radius * std::cos(a), radius * std::sin(a));
    }
    return t;
  };
  PlanResult plan;
  plan.trajectories = {arc(0.5 * r_min, 6), arc(2.0 * r_min, 6)};
  plan.trajectories[1].points.front().y() -= 30;  // keep them far apart
  for (auto& p : plan.trajectories[1].points) p.y() -= 30;
  const PlanMetrics m = measure_plan(s, plan);
  EXPECT_EQ(m.vehicles[0].violations, 4);  // the four interior waypoints
  EXPECT_NEAR(m.vehicles[0].worst_violation, 2.0, 1e-9);
  EXPECT_EQ(m.vehicles[1].violations, 0);
  EXPECT_NEAR(m.vehicles[1].curvature_max, 0.5 / r_min, 1e-9);
}

}  // namespace
}  // namespace fleetbed
