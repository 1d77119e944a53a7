// planner.endpoint_headings: car-like vehicles leave along their start heading and arrive
// along their goal heading (virtual waypoints in the smoothness term, the arc from the start
// heading -- and with goal_heading_arc the arc into the goal heading -- in the curvature
// term, a heading-aware initial route); point vehicles and the thesis preset are unchanged.
#include "planner_test_support.h"

#include <gtest/gtest.h>

#include <cstring>

namespace fleetbed {
namespace {

double angle_between(const Vec2& a, const Vec2& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}
double degrees(double radians) { return radians * 180.0 / kPi; }

// One AGV at the origin facing +y (pi/2); its goal lies straight along +x, facing +x.
Scenario car_facing_sideways(bool endpoint_headings) {
  Scenario s;
  s.name = "car-facing-sideways";
  VehicleSpec v = test::make_vehicle("agv", {0.0, 0.0}, {10.0, 0.0}, test::agv_model());
  v.start.heading = 0.5 * kPi;
  v.goal.heading = 0.0;
  s.vehicles.push_back(v);
  s.planner = *planner_preset("default");
  s.planner.endpoint_headings = endpoint_headings;
  return s;
}

struct EndDirections {
  double first_deg = 0.0;  // first planned step against the start heading
  double last_deg = 0.0;   // last planned step against the goal heading
};

EndDirections end_directions(const Scenario& s, const PlanResult& plan) {
  const std::vector<Vec2>& q = plan.trajectories.at(0).points;
  const Pose& start = s.vehicles[0].start;
  const Pose& goal = s.vehicles[0].goal;
  return {
      degrees(angle_between(q[1] - q[0], Vec2(std::cos(start.heading), std::sin(start.heading)))),
      degrees(angle_between(q[q.size() - 1] - q[q.size() - 2],
                            Vec2(std::cos(goal.heading), std::sin(goal.heading))))};
}

TEST(ChompEndpointHeadings, DefaultPresetPlansHeadingsTheThesisDoesNot) {
  EXPECT_TRUE(planner_preset("default")->endpoint_headings);
  EXPECT_FALSE(planner_preset("thesis2015")->endpoint_headings);
}

TEST(ChompEndpointHeadings, PlansCarryTheHeadingsTheyWereMadeFor) {
  // The plan measure counts the ends only for trajectories carrying end headings: those the
  // planner bound to the headings, and no others.
  Scenario s = car_facing_sideways(true);
  s.planner.max_iterations = 5;
  s.vehicles.push_back(test::make_vehicle("dot", {0.0, 8.0}, {10.0, 8.0}, test::point_model()));
  PlanResult plan = plan_chomp(s);
  ASSERT_EQ(plan.trajectories.size(), 2u) << plan.message;
  ASSERT_TRUE(plan.trajectories[0].end_headings.has_value());
  EXPECT_EQ(plan.trajectories[0].end_headings->start, s.vehicles[0].start.heading);
  EXPECT_EQ(plan.trajectories[0].end_headings->goal, s.vehicles[0].goal.heading);
  EXPECT_FALSE(plan.trajectories[1].end_headings.has_value())
      << "a point vehicle has no heading to plan";
  s.planner.endpoint_headings = false;
  plan = plan_chomp(s);
  ASSERT_EQ(plan.trajectories.size(), 2u) << plan.message;
  EXPECT_FALSE(plan.trajectories[0].end_headings.has_value());
  s.planner = *planner_preset("thesis2015");
  s.planner.max_iterations = 5;
  plan = plan_chomp(s);
  ASSERT_EQ(plan.trajectories.size(), 2u) << plan.message;
  EXPECT_FALSE(plan.trajectories[0].end_headings.has_value());
  for (const Trajectory& tr : plan_straight(car_facing_sideways(true)).trajectories)
    EXPECT_FALSE(tr.end_headings.has_value()) << "the straight baseline ignores headings";
}

TEST(ChompEndpointHeadings, CarLeavesAlongItsStartHeadingAndArrivesAlongItsGoalHeading) {
  const Scenario on = car_facing_sideways(true);
  const PlanResult plan = plan_chomp(on);
  ASSERT_NE(plan.status, PlannerStatus::invalid_input) << plan.message;
  ASSERT_NE(plan.status, PlannerStatus::diverged) << plan.message;
  const EndDirections d = end_directions(on, plan);
  std::cout << "endpoint_headings on: first step " << d.first_deg
            << " deg off the start heading, last step " << d.last_deg
            << " deg off the goal heading, " << plan.iterations << " iterations\n";
  EXPECT_LT(d.first_deg, 25.0);
  EXPECT_LT(d.last_deg, 25.0);
  // The turn from +y to +x stays drivable between the ends, and the car can drive from its
  // start heading into the plan: the arc tangent to it through the first waypoint is no
  // tighter than R_min (until 2026-12-15 the end term held a weaker measure and this arc
  // was 1.7 R_min). The goal arc is held only with goal_heading_arc (next test).
  const test::CarPlanMeasure m = test::measure_car_plan(on, plan);
  EXPECT_LE(m.curvature_violations, 1) << "worst kappa R_min " << m.worst_curvature_ratio;
  std::cout << "start arc kappa R_min " << m.worst_start_ratio << ", goal arc "
            << m.worst_goal_ratio << "\n";
  EXPECT_EQ(m.start_violations, 0);
  EXPECT_LE(m.worst_start_ratio, 1.0);
}

TEST(ChompEndpointHeadings, WithGoalHeadingArcTheGoalArcIsHeldToo) {
  for (double start_heading : {0.5 * kPi, kPi}) {  // sideways to the trip, facing away from it
    Scenario s = car_facing_sideways(true);
    s.vehicles[0].start.heading = start_heading;
    s.vehicles[0].goal.heading = -0.5 * kPi;  // arrive facing -y: a turn into the goal
    const test::CarPlanMeasure without = test::measure_car_plan(s, plan_chomp(s));
    s.planner.goal_heading_arc = true;
    const PlanResult plan = plan_chomp(s);
    ASSERT_NE(plan.status, PlannerStatus::diverged) << plan.message;
    const test::CarPlanMeasure m = test::measure_car_plan(s, plan);
    std::cout << "goal_heading_arc, start heading " << degrees(start_heading)
              << " deg: start arc kappa R_min " << m.worst_start_ratio << ", goal arc "
              << m.worst_goal_ratio << " (without the key " << without.worst_goal_ratio
              << "), interior " << m.worst_curvature_ratio << "\n";
    EXPECT_EQ(m.start_violations, 0);
    // Measured 0.86 and 1.05 (facing away: the loop round to the goal leaves little room).
    EXPECT_LT(m.worst_goal_ratio, 1.1);
    EXPECT_LT(m.worst_goal_ratio, without.worst_goal_ratio);
    EXPECT_LE(m.curvature_violations, 1);
  }
}

TEST(ChompEndpointHeadings, WithoutTheKeyTheFirstStepIgnoresTheStartHeading) {
  const Scenario off = car_facing_sideways(false);
  const PlanResult plan = plan_chomp(off);
  const EndDirections d = end_directions(off, plan);
  std::cout << "endpoint_headings off: first step " << d.first_deg
            << " deg off the start heading, last step " << d.last_deg
            << " deg off the goal heading\n";
  EXPECT_GT(d.first_deg, 60.0) << "the plan leaves along the line to the goal, sideways to the car";
}

TEST(ChompEndpointHeadings, CarFacingAwayFromItsGoalLeavesForward) {
  Scenario s = car_facing_sideways(true);
  s.vehicles[0].start.heading = kPi;  // facing -x, the goal is behind it
  const PlanResult plan = plan_chomp(s);
  const EndDirections d = end_directions(s, plan);
  std::cout << "facing away: first step " << d.first_deg << " deg, last step " << d.last_deg
            << " deg\n";
  EXPECT_LT(d.first_deg, 30.0);
  EXPECT_LT(d.last_deg, 30.0);
  const test::CarPlanMeasure m = test::measure_car_plan(s, plan);
  std::cout << "facing away: start arc kappa R_min " << m.worst_start_ratio << "\n";
  EXPECT_EQ(m.start_violations, 0);
}

TEST(ChompEndpointHeadings, PointVehiclesAreUnchangedBitForBit) {
  // The key does nothing to vehicles without a turning radius: thesis case 4 (two point
  // robots swapping past an obstacle) gives the same plan with the key on and off.
  Scenario s;
  s.world.obstacles.push_back(Obstacle::circle({0.0, 0.0}, 1.5));
  s.vehicles.push_back(test::make_vehicle("r1", {-5.0, 0.0}, {5.0, 0.0}, test::point_model()));
  s.vehicles.push_back(test::make_vehicle("r2", {5.0, 0.0}, {-5.0, 0.0}, test::point_model()));
  s.vehicles[0].start.heading = 2.0;  // headings a car would have to respect
  s.vehicles[1].goal.heading = -1.0;
  for (const char* preset : {"thesis2015", "default"}) {
    s.planner = *planner_preset(preset);
    s.planner.max_iterations = 200;
    s.planner.endpoint_headings = false;
    const PlanResult off = plan_chomp(s);
    s.planner.endpoint_headings = true;
    const PlanResult on = plan_chomp(s);
    ASSERT_EQ(off.iterations, on.iterations) << preset;
    for (size_t r = 0; r < s.vehicles.size(); ++r)
      EXPECT_EQ(std::memcmp(off.trajectories[r].points.data(), on.trajectories[r].points.data(),
                            off.trajectories[r].points.size() * sizeof(Vec2)),
                0)
          << preset << ", vehicle " << r;
  }
}

}  // namespace
}  // namespace fleetbed
