// Plan measurements on hand-built plans.
#include "fleetbed/plan/plan_metrics.h"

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
  Trajectory a{"a", 1.0, {{0, 0}, {1, 0}, {2, 0}, {3, 0}}, std::nullopt, {}};
  Trajectory b{"b", 1.0, {{3, 2}, {2, 2}, {1, 2}, {0, 2}}, std::nullopt, {}};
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
    Trajectory t{"x", 1.0, {}, std::nullopt, {}};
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

// A straight trip along +x; the car starts facing +y (90 deg off its first step) and
// arrives facing +x.
Trajectory straight_east(bool planned_headings) {
  Trajectory t{"a", 1.0, {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}}, std::nullopt, {}};
  if (planned_headings) t.end_headings = EndHeadings{0.5 * kPi, 0.0};
  return t;
}

TEST(PlanMetrics, EndsCountOnlyWhenThePlanCarriesItsHeadings) {
  const VehicleModel agv = *named_vehicle_model("agv");
  const double r_min = agv.min_turning_radius();  // 1.1425 m
  // Planned with headings: the first step (1, 0) is 90 deg off +y, kappa = 2 sin 90 / 1 = 2
  // > 1/R_min; the goal is reached along its heading. One violation, at the start.
  const PlanVehicleMetrics headed = plan_curvature_metrics(straight_east(true), agv);
  EXPECT_TRUE(headed.ends_counted);
  EXPECT_EQ(headed.violations, 1);
  EXPECT_NEAR(headed.curvature_max, 2.0, 1e-12);
  EXPECT_NEAR(headed.worst_violation, 2.0 * r_min, 1e-12);
  EXPECT_NEAR(headed.start_curvature, 2.0, 1e-12);
  EXPECT_NEAR(headed.goal_curvature, 0.0, 1e-12);
  // Positions only: the same path asks for no turn anywhere.
  const PlanVehicleMetrics positions = plan_curvature_metrics(straight_east(false), agv);
  EXPECT_FALSE(positions.ends_counted);
  EXPECT_EQ(positions.violations, 0);
  EXPECT_EQ(positions.curvature_max, 0.0);
  EXPECT_EQ(positions.start_curvature, 0.0);
  // A point vehicle never violates, ends or not.
  EXPECT_EQ(plan_curvature_metrics(straight_east(true), *named_vehicle_model("point")).violations,
            0);
}

TEST(PlanMetrics, EndTurnsAgainstTheLock) {
  const VehicleModel agv = *named_vehicle_model("agv");
  const double r_min = agv.min_turning_radius();
  // Start heading +x, next waypoint (1, 1): alpha 45 deg, d sqrt 2, kappa 1 > 1/1.1425.
  Trajectory tight{"a", 1.0, {{0, 0}, {1, 1}, {2, 2}, {3, 3}}, EndHeadings{0.0, 0.25 * kPi}, {}};
  PlanVehicleMetrics m = plan_curvature_metrics(tight, agv);
  EXPECT_EQ(m.violations, 1);
  EXPECT_NEAR(m.worst_violation, r_min, 1e-12);
  // Next waypoint (2, 1): alpha = atan(1/2), d = sqrt 5, kappa = 2 (1/sqrt 5) / sqrt 5 = 0.4.
  Trajectory gentle{
      "a", 1.0, {{0, 0}, {2, 1}, {4, 2}, {6, 3}}, EndHeadings{0.0, std::atan2(1.0, 2.0)}, {}};
  m = plan_curvature_metrics(gentle, agv);
  EXPECT_EQ(m.violations, 0);
  EXPECT_NEAR(m.worst_violation, 0.4 * r_min, 1e-12);
  // The goal end by hand: arriving at (3, 3) along +x from (2, 2) is the mirror of the start.
  tight.end_headings->goal = 0.0;
  m = plan_curvature_metrics(tight, agv);
  EXPECT_EQ(m.violations, 2);
  EXPECT_NEAR(m.goal_curvature, 1.0, 1e-12);
}

TEST(PlanMetrics, MeasurePlanReportsUncountedEndsAgainstTheScenario) {
  Scenario s = two_vehicle_scenario("agv");
  s.vehicles[0].start.heading = 0.5 * kPi;
  s.vehicles[1].start.heading = 0.5 * kPi;
  PlanResult plan;
  plan.trajectories = {straight_east(false), straight_east(true)};
  for (auto& p : plan.trajectories[1].points) p.y() -= 30;  // far apart
  const PlanMetrics m = measure_plan(s, plan);
  // Positions-only plan: the 90 deg first step is measured, not counted.
  EXPECT_FALSE(m.vehicles[0].ends_counted);
  EXPECT_EQ(m.vehicles[0].violations, 0);
  EXPECT_NEAR(m.vehicles[0].start_curvature, 2.0, 1e-12);
  EXPECT_NEAR(m.vehicles[0].goal_curvature, 0.0, 1e-12);
  EXPECT_EQ(m.vehicles[0].curvature_max, 0.0);
  // Headed plan: counted.
  EXPECT_TRUE(m.vehicles[1].ends_counted);
  EXPECT_EQ(m.vehicles[1].violations, 1);
}

}  // namespace
}  // namespace fleetbed
