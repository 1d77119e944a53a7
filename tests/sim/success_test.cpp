// Honest success (sim/src/measurement.h vehicle_outcome(), docs/execution.md "What is
// measured"): a vehicle succeeds when it rests at its goal within tracker.goal_tolerance and
// tracker.heading_tolerance without any contact, a run when every vehicle does. First the
// rule on hand-made end states, then plans executed in Box2D that must pass and must fail.
#include "fleetbed/record/run_folder.h"
#include "fleetbed/sim/run_report.h"
#include "fleetbed/sim/runner.h"
#include "measurement.h"
#include "sim_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace fleetbed {
namespace {

using sim::vehicle_outcome;
using sim::VehicleFailure;
using sim::VehicleOutcome;
using test::agv;
using test::plan_of;
using test::ramp_schedule;
using test::sampled_trajectory;

using Failures = std::vector<VehicleFailure>;

const VehicleSpec kCar = agv("a", {0.0, 0.0, 0.0}, {10.0, 0.0, 0.0});

/// The outcome of kCar ending at `pose` with `speed`, having reached its goal, no contact.
VehicleOutcome ended_at(const Pose& pose, double speed = 0.0) {
  return vehicle_outcome(kCar, TrackerParams{}, pose, speed, true, 0, true);
}

// --- the rule ---------------------------------------------------------------------------

TEST(VehicleOutcome, AtRestAtItsGoalWithinBothTolerancesSucceeds) {
  const VehicleOutcome o = ended_at({10.0, 0.12, deg_to_rad(10.0)});
  EXPECT_TRUE(o.succeeded());
  EXPECT_NEAR(o.goal_distance, 0.12, 1e-12);
  EXPECT_NEAR(o.heading_error, deg_to_rad(10.0), 1e-12);
  EXPECT_TRUE(o.at_rest);
}

/// rad: how far off its goal heading pure pursuit ends after a goal arc of radius r. Once
/// the lookahead point reaches the path's end the tracker steers at the goal point and no
/// longer turns with the arc: the car keeps about the heading it had l_min before the end,
/// the arc's turn over that length, l_min / r.
double goal_arc_lag(double r) { return TrackerParams{}.lookahead / r; }

TEST(VehicleOutcome, TheDefaultHeadingToleranceHoldsAFullLockGoalArc) {
  // The tightest goal arc a named model drives is the agv's at R_min = 0.8 / tan 35 deg; the
  // default tolerance must pass a car that ends that far off, and fail one 40 deg off.
  const TrackerParams t;
  const double lag = goal_arc_lag(kCar.model.min_turning_radius());
  EXPECT_NEAR(rad_to_deg(lag), 30.09, 0.01);  // 0.6 tan 35 deg / 0.8
  EXPECT_GT(t.heading_tolerance, lag);
  EXPECT_LT(t.heading_tolerance, deg_to_rad(40.0));
}

TEST(VehicleOutcome, FortyDegreesOffFailsOnTheHeadingAlone) {
  const VehicleOutcome o = ended_at({10.0, 0.0, deg_to_rad(-40.0)});
  EXPECT_EQ(o.failures, Failures{VehicleFailure::heading});
  EXPECT_NEAR(rad_to_deg(o.heading_error), 40.0, 1e-9);
}

TEST(VehicleOutcome, HeadingErrorIsTheShortWayRound) {
  VehicleSpec car = kCar;
  car.goal.heading = deg_to_rad(179.0);
  const VehicleOutcome o =
      vehicle_outcome(car, TrackerParams{}, {10.0, 0.0, deg_to_rad(-179.0)}, 0.0, true, 0, true);
  EXPECT_NEAR(rad_to_deg(o.heading_error), 2.0, 1e-9);
  EXPECT_TRUE(o.succeeded());
}

TEST(VehicleOutcome, EveryReasonThatAppliesIsListed) {
  const TrackerParams t;
  const Pose goal = kCar.goal;
  // Moving at its goal, and 0.2 m off it (goal_tolerance 0.15 m).
  EXPECT_EQ(ended_at({10.2, 0.0, 0.0}, 0.5).failures,
            (Failures{VehicleFailure::off_goal, VehicleFailure::moving}));
  // Rolling backwards counts as moving too: |v|.
  EXPECT_EQ(ended_at(goal, -0.02).failures, Failures{VehicleFailure::moving});
  EXPECT_TRUE(ended_at(goal, 0.009).succeeded());  // below 0.01 m/s it rests
  // A contact fails it even at rest on its goal.
  EXPECT_EQ(vehicle_outcome(kCar, t, goal, 0.0, true, 1, true).failures,
            Failures{VehicleFailure::collision});
  // Never at its goal: a timeout, and its heading or speed there says nothing more.
  EXPECT_EQ(vehicle_outcome(kCar, t, {3.0, 0.0, 2.0}, 0.4, false, 2, true).failures,
            (Failures{VehicleFailure::collision, VehicleFailure::timeout}));
  // A run that failed numerically fails every vehicle.
  EXPECT_EQ(vehicle_outcome(kCar, t, goal, 0.0, true, 0, false).failures,
            Failures{VehicleFailure::run_failed});
}

TEST(VehicleOutcome, TheToleranceIsAKey) {
  TrackerParams loose;
  loose.heading_tolerance = deg_to_rad(45.0);
  EXPECT_TRUE(
      vehicle_outcome(kCar, loose, {10.0, 0.0, deg_to_rad(40.0)}, 0.0, true, 0, true).succeeded());
}

TEST(VehicleOutcome, CollisionsAreCountedForBothParties) {
  std::vector<CollisionEvent> events(3);
  events[0].a = "a";
  events[0].b = "b";
  events[1].a = "b";
  events[1].b = "wall";
  events[2].a = "a";
  events[2].b = "obstacle[0]";
  EXPECT_EQ(sim::collisions_of(events, "a"), 2);
  EXPECT_EQ(sim::collisions_of(events, "b"), 2);
  EXPECT_EQ(sim::collisions_of(events, "c"), 0);
}

// --- executed in Box2D ------------------------------------------------------------------

/// A straight plan along the x axis from 0 to `length` at 1 m/s (0.5 m/s^2 ramp).
Trajectory straight_along_x(double length) {
  return sampled_trajectory(
      "a", 0.1, 2.0 + length, [](double s) { return Vec2(s, 0.0); },
      ramp_schedule(0.5, 1.0, length));
}

sim::RunResult run_straight_to(double goal_heading_deg) {
  Scenario sc;
  sc.vehicles.push_back(agv("a", {0.0, 0.0, 0.0}, {10.0, 0.0, deg_to_rad(goal_heading_deg)}));
  return sim::execute_plan(sc, plan_of({straight_along_x(10.0)}));
}

TEST(Success, ACarArrivingAlongItsGoalHeadingSucceeds) {
  const sim::RunResult run = run_straight_to(0.0);
  test::expect_clean(run);
  const sim::VehicleMetrics& v = run.vehicles[0];
  EXPECT_TRUE(v.reached_goal);
  EXPECT_TRUE(v.outcome.succeeded());
  EXPECT_TRUE(v.outcome.at_rest);
  EXPECT_LT(v.outcome.goal_distance, TrackerParams{}.goal_tolerance);
  EXPECT_LT(rad_to_deg(v.outcome.heading_error), 1.0);  // a straight line is held exactly
  EXPECT_TRUE(run.success);
}

TEST(Success, ACarArrivingFortyDegreesOffItsGoalHeadingFails) {
  // The plan drives straight along x; the goal pose asks for 40 deg. The car stops on its
  // goal point, at rest and without contact, facing 0 deg: the old rule called this a success.
  const sim::RunResult run = run_straight_to(40.0);
  test::expect_clean(run);
  const sim::VehicleMetrics& v = run.vehicles[0];
  EXPECT_TRUE(v.reached_goal);
  EXPECT_TRUE(run.collisions.empty());
  EXPECT_EQ(v.outcome.failures, Failures{VehicleFailure::heading});
  EXPECT_NEAR(rad_to_deg(v.outcome.heading_error), 40.0, 1.0);
  EXPECT_FALSE(run.success);
}

TEST(Success, AFullLockGoalArcEndsWithinTheDefaultTolerance) {
  // 4 m straight, then a quarter circle at R_min to the left, ending at heading 90 deg.
  const VehicleModel model;
  const double r = model.min_turning_radius();
  const double arc = 0.5 * kPi * r;
  const double length = 4.0 + arc;
  auto path = [=](double s) {
    if (s <= 4.0) return Vec2(s, 0.0);
    const double phi = std::min(s - 4.0, arc) / r;
    return Vec2(4.0 + r * std::sin(phi), r - r * std::cos(phi));
  };
  Scenario sc;
  sc.vehicles.push_back(agv("a", {0.0, 0.0, 0.0}, {4.0 + r, r, kPi / 2}));
  const Trajectory plan =
      sampled_trajectory("a", 0.1, 3.0 + length / 0.5, path, ramp_schedule(0.5, 0.5, length));
  const sim::RunResult run = sim::execute_plan(sc, plan_of({plan}));
  test::expect_clean(run);
  const sim::VehicleOutcome& o = run.vehicles[0].outcome;
  std::printf("full-lock goal arc: ends %.2f deg off (l_min / R_min %.2f deg)\n",
              rad_to_deg(o.heading_error), rad_to_deg(goal_arc_lag(r)));
  // The tracker steers the rear axle along the rear-axle path with a lookahead that shrinks
  // to the end (docs/execution.md), so it no longer lags l_min / r: it ends with about the
  // bicycle's heading on the arc, atan(L / (2 sqrt(r^2 - L^2 / 4))) = 20.5 deg off the
  // centre's tangent here (measured 23.5 deg; the rear axle would need a circle tighter
  // than the lock). The default tolerance was sized by l_min / R_min, which stays the bound.
  EXPECT_LE(o.heading_error, goal_arc_lag(r));
  EXPECT_TRUE(o.succeeded());
  EXPECT_TRUE(run.success);
}

TEST(Success, ACarThatHitsAnObstacleFailsOnTheCollision) {
  Scenario sc;
  sc.world.obstacles.push_back(Obstacle::circle({5.0, 0.0}, 0.5));
  sc.vehicles.push_back(agv("a", {0.0, 0.0, 0.0}, {10.0, 0.0, 0.0}));
  sc.sim.duration = 20.0;
  const sim::RunResult run = sim::execute_plan(sc, plan_of({straight_along_x(10.0)}));
  ASSERT_FALSE(run.collisions.empty());
  const sim::VehicleOutcome& o = run.vehicles[0].outcome;
  EXPECT_EQ(o.collisions, static_cast<int>(run.collisions.size()));
  ASSERT_FALSE(o.failures.empty());
  EXPECT_EQ(o.failures.front(), VehicleFailure::collision);
  EXPECT_FALSE(run.success);
}

TEST(Success, ReportJsonCarriesTheOutcomeAndReadsItBack) {
  Scenario sc;
  sc.vehicles.push_back(agv("a", {0.0, 0.0, 0.0}, {10.0, 0.0, deg_to_rad(40.0)}));
  const RunRecord record =
      sim::run_record(sc, sim::execute_plan(sc, plan_of({straight_along_x(10.0)})));
  const std::string text = report_json(record);
  for (const char* key :
       {"\"succeeded\"", "\"failures\"", "\"heading_error\"", "\"goal_distance\"", "\"at_rest\""})
    EXPECT_NE(text.find(key), std::string::npos) << key;
  RunRecord back;
  back.scenario = record.scenario;
  back.plan.trajectories = record.plan.trajectories;
  ASSERT_EQ(parse_report_json(text, back), "");
  ASSERT_TRUE(back.execution);
  const VehicleExecution& v = back.execution->vehicles.at(0);
  EXPECT_FALSE(v.succeeded);
  EXPECT_EQ(v.failures, std::vector<std::string>{"heading"});
  EXPECT_EQ(v.heading_error, record.execution->vehicles[0].heading_error);
  EXPECT_FALSE(back.execution->success);
}

}  // namespace
}  // namespace fleetbed
