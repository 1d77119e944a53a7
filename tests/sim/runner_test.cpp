// Plans executed in Box2D and measured: tracking, schedule, collisions, turning radius,
// determinism. Scenarios and plans are built in code so that the expected figures can be
// derived by hand.
#include "fleetbed/sim/runner.h"
#include "fleetbed/core/physics_limits.h"
#include "fleetbed/sim/run_report.h"
#include "fleetbed/sim/simulation.h"
#include "sim_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

namespace fleetbed {
namespace {

using sim::execute_plan;
using sim::RunResult;
using test::agv;
using test::plan_of;
using test::ramp_schedule;
using test::sampled_trajectory;

Vec2 on_x_axis_from(Vec2 origin, Vec2 direction, double s) { return origin + s * direction; }

Trajectory straight_line(const std::string& name, Vec2 from, Vec2 to, double accel, double speed,
                         double dt = 0.1) {
  const double length = (to - from).norm();
  const Vec2 dir = (to - from) / length;
  const double duration = speed / accel + length / speed;  // a little past the arrival
  return sampled_trajectory(
      name, dt, duration, [=](double s) { return on_x_axis_from(from, dir, s); },
      ramp_schedule(accel, speed, length));
}

// --- tracking ---------------------------------------------------------------------------

TEST(Tracking, StraightLineFromALateralOffsetSettlesBelowTwoCentimetres) {
  Scenario sc;
  sc.vehicles.push_back(agv("a", {0.0, 0.3, 0.0}, {20.0, 0.0, 0.0}));  // starts 0.3 m off the plan
  const Trajectory plan = straight_line("a", {0, 0}, {20, 0}, 0.5, 1.0);
  const RunResult run = execute_plan(sc, plan_of({plan}));
  test::expect_clean(run);
  EXPECT_TRUE(run.vehicles[0].reached_goal);
  EXPECT_GT(run.vehicles[0].cross_track_max, 0.25);  // the offset was seen...
  const double settled = test::cross_track_max_after(run.trace, 0, plan, 8.0);
  EXPECT_LT(settled, 0.02);  // ...and tracked out
  std::printf("straight: cross-track after 8 s %.4f m\n", settled);
}

TEST(Tracking, LaneChangeSettlesBelowTwoCentimetres) {
  Scenario sc;
  sc.vehicles.push_back(agv("a", {0.0, 0.0, 0.0}, {24.0, 1.0, 0.0}));
  // y = 0 up to x = 6, a 1 m cosine lane change over x in [6, 12], y = 1 after; speed 1 m/s.
  auto lane = [](double x) {
    if (x < 6.0) return 0.0;
    if (x > 12.0) return 1.0;
    return 0.5 * (1.0 - std::cos(kPi * (x - 6.0) / 6.0));
  };
  Trajectory plan;
  plan.vehicle = "a";
  plan.dt = 0.1;
  const auto s_of_t = ramp_schedule(0.5, 1.0, 24.0);
  // Parametrised by x; the schedule is applied to x, close enough to arc length for this test.
  for (int k = 0; k * 0.1 <= 26.0; ++k) {
    const double x = s_of_t(k * 0.1);
    plan.points.push_back({x, lane(x)});
  }
  const RunResult run = execute_plan(sc, plan_of({plan}));
  test::expect_clean(run);
  EXPECT_TRUE(run.vehicles[0].reached_goal);
  // Settled: 3 m after the lane change ends.
  const TrackedPath path = make_tracked_path(plan, 0.0);
  double after = 0.0, during = 0.0;
  for (const TraceSample& s : test::samples_of(run.trace, 0)) {
    const double e = project_onto_path(path, {s.x, s.y}, 0, 1e9).distance;
    if (s.x >= 15.0) after = std::max(after, e);
    if (s.x >= 6.0 && s.x <= 12.0) during = std::max(during, e);
  }
  EXPECT_LT(after, 0.02);
  std::printf("lane change: cross-track during %.4f m, settled %.4f m\n", during, after);
}

TEST(Tracking, KeepsTheScheduleThroughASpeedChange) {
  Scenario sc;
  sc.vehicles.push_back(agv("a", {0.0, 0.0, 0.0}, {40.0, 0.0, 0.0}));
  // 0.8 m/s from t = 0 (a start no car can follow: it lags at first), then at t = 10 s a
  // ramp at 0.5 m/s^2 up to 1.2 m/s.
  auto s_of_t = [](double t) {
    if (t <= 10.0) return 0.8 * t;
    const double ramp = std::min(t - 10.0, 0.8);
    const double s = 8.0 + 0.8 * ramp + 0.25 * ramp * ramp;
    return std::min(40.0, s + 1.2 * std::max(0.0, t - 10.8));
  };
  const Trajectory plan = sampled_trajectory(
      "a", 0.2, 36.0, [](double s) { return Vec2(s, 0.0); }, s_of_t);
  const RunResult run = execute_plan(sc, plan_of({plan}));
  test::expect_clean(run);
  const TrackedPath path = make_tracked_path(plan, 0.0);
  double startup = 0.0, after = 0.0;
  for (const TraceSample& s : test::samples_of(run.trace, 0)) {
    if (s.t > plan.duration()) break;
    const double error = std::abs(plan_schedule_at(path, s.t).arc_length - s.x);
    if (s.t < 2.0) startup = std::max(startup, error);
    if (s.t >= 5.0) after = std::max(after, error);
  }
  EXPECT_GT(startup, 0.2);  // the start-up lag is real...
  EXPECT_LT(after, 0.3);    // ...and made up for, through the speed change
  EXPECT_GE(run.vehicles[0].schedule_error_max, startup - 0.01);
  std::printf("schedule: start-up lag %.3f m, after start-up %.3f m\n", startup, after);
}

// --- collisions -------------------------------------------------------------------------

TEST(Collisions, HeadOnCarsMeetOnceAtTheAnalyticTime) {
  Scenario sc;
  sc.sim.duration = 10.0;
  sc.vehicles.push_back(agv("a", {-5.0, 0.0, 0.0}, {5.0, 0.0, 0.0}));
  sc.vehicles.push_back(agv("b", {5.0, 0.0, kPi}, {-5.0, 0.0, kPi}));
  const RunResult run = execute_plan(sc, plan_of({straight_line("a", {-5, 0}, {5, 0}, 0.5, 1.0),
                                                  straight_line("b", {5, 0}, {-5, 0}, 0.5, 1.0)}));
  test::expect_clean(run);
  ASSERT_EQ(run.collisions.size(), 1u);
  const CollisionEvent& e = run.collisions[0];
  EXPECT_EQ(e.kind, CollisionKind::vehicle_vehicle);
  EXPECT_EQ(e.a, "a");
  EXPECT_EQ(e.b, "b");
  // Fronts meet when each centre has covered (10 - 1.2) / 2 = 4.4 m: 1 m in the 2 s ramp at
  // 0.5 m/s^2, then 3.4 m at 1 m/s: t = 5.4 s.
  EXPECT_NEAR(e.t, 5.4, 0.05);
  EXPECT_NEAR(e.x, 0.0, 0.05);
  EXPECT_NEAR(e.relative_speed, 2.0, 0.1);
  EXPECT_FALSE(run.success);
  ASSERT_TRUE(run.min_vehicle_separation.has_value());
  EXPECT_LT(*run.min_vehicle_separation, 0.01);
}

TEST(Collisions, CarDrivenIntoAnObstacleGivesOneEvent) {
  Scenario sc;
  sc.sim.duration = 15.0;
  sc.world.obstacles.push_back(Obstacle::box({5.0, 0.0}, {1.0, 1.0}, 0.0));
  sc.vehicles.push_back(agv("a", {0.0, 0.0, 0.0}, {10.0, 0.0, 0.0}));
  const RunResult run = execute_plan(sc, plan_of({straight_line("a", {0, 0}, {10, 0}, 0.5, 1.0)}));
  test::expect_clean(run);
  ASSERT_EQ(run.collisions.size(), 1u);
  EXPECT_EQ(run.collisions[0].kind, CollisionKind::vehicle_obstacle);
  EXPECT_EQ(run.collisions[0].b, "obstacle[0]");
  EXPECT_NEAR(run.collisions[0].x, 4.5, 0.05);  // the box's near face
  EXPECT_FALSE(run.vehicles[0].reached_goal);
  ASSERT_TRUE(run.min_obstacle_clearance.has_value());
  EXPECT_LT(*run.min_obstacle_clearance, 0.03);  // Box2D keeps its polygon skin (0.01 m) apart
}

// Box2D holds a car body as a polygon with a skin of kPolygonRadius (1 cm) and reports contact
// once two outlines come within the sum of their skins: a car that drives past a circle
// 5 mm from its side touches it, one 15 mm away does not; past a box (a polygon: 2 cm) at
// 15 mm it touches, at 25 mm it does not. The loader and footprint_conflicts() refuse starts
// and goals within these distances (physics::car_obstacle_contact_distance()).
TEST(Collisions, ACarPassingWithinBox2DsContactDistanceTouches) {
  const auto touches = [](const Obstacle& o) {
    Scenario sc;
    sc.sim.duration = 15.0;
    sc.world.obstacles.push_back(o);
    sc.vehicles.push_back(agv("a", {0.0, 0.0, 0.0}, {10.0, 0.0, 0.0}));
    const RunResult run =
        execute_plan(sc, plan_of({straight_line("a", {0, 0}, {10, 0}, 0.5, 1.0)}));
    test::expect_clean(run);
    return !run.collisions.empty();
  };
  const double side = 0.35;  // the agv is 0.7 m wide
  const double disc = physics::car_obstacle_contact_distance(Obstacle::circle({0, 0}, 0.5));
  const double box = physics::car_obstacle_contact_distance(Obstacle::box({0, 0}, {1, 1}, 0.0));
  EXPECT_DOUBLE_EQ(disc, 0.01);
  EXPECT_DOUBLE_EQ(box, 0.02);
  EXPECT_TRUE(touches(Obstacle::circle({5.0, side + 0.5 + disc - 0.005}, 0.5)));
  EXPECT_FALSE(touches(Obstacle::circle({5.0, side + 0.5 + disc + 0.005}, 0.5)));
  EXPECT_TRUE(touches(Obstacle::box({5.0, side + 0.5 + box - 0.005}, {1.0, 1.0}, 0.0)));
  EXPECT_FALSE(touches(Obstacle::box({5.0, side + 0.5 + box + 0.005}, {1.0, 1.0}, 0.0)));
}

TEST(Collisions, CarDrivenIntoTheWallGivesOneWallEvent) {
  Scenario sc;
  sc.sim.duration = 12.0;
  sc.world.bounds = Bounds{{-2.0, -3.0}, {6.0, 3.0}};
  sc.vehicles.push_back(agv("a", {0.0, 0.0, 0.0}, {5.5, 0.0, 0.0}));
  // The plan runs on through the wall at x = 6.
  const RunResult run = execute_plan(sc, plan_of({straight_line("a", {0, 0}, {9, 0}, 0.5, 1.0)}));
  ASSERT_EQ(run.collisions.size(), 1u);
  EXPECT_EQ(run.collisions[0].kind, CollisionKind::vehicle_wall);
  EXPECT_EQ(run.collisions[0].b, "wall");
  EXPECT_NEAR(run.collisions[0].x, 6.0, 0.05);
}

TEST(Collisions, WellSeparatedCarsNeverTouch) {
  Scenario sc;
  sc.vehicles.push_back(agv("a", {0.0, 0.0, 0.0}, {10.0, 0.0, 0.0}));
  sc.vehicles.push_back(agv("b", {0.0, 5.0, 0.0}, {10.0, 5.0, 0.0}));
  const RunResult run = execute_plan(sc, plan_of({straight_line("a", {0, 0}, {10, 0}, 0.5, 1.0),
                                                  straight_line("b", {0, 5}, {10, 5}, 0.5, 1.0)}));
  test::expect_clean(run);
  EXPECT_TRUE(run.collisions.empty());
  EXPECT_TRUE(run.success);
  ASSERT_TRUE(run.min_vehicle_separation.has_value());
  EXPECT_NEAR(*run.min_vehicle_separation, 5.0 - 0.7, 0.02);
  EXPECT_FALSE(run.min_obstacle_clearance.has_value());
  for (const auto& v : run.vehicles) {
    EXPECT_TRUE(v.reached_goal);
    EXPECT_GT(v.time_to_goal, 10.0);
    EXPECT_NEAR(v.path_length, 10.0, 0.2);
  }
}

// --- turning radius ---------------------------------------------------------------------

// 3 m straight along +x, a 90 degree left arc of radius r, 3 m straight up; 0.5 m/s.
Trajectory corner(double r) {
  const double arc = 0.5 * kPi * r;
  const double length = 6.0 + arc;
  auto path = [=](double s) -> Vec2 {
    if (s <= 3.0) return {s, 0.0};
    if (s <= 3.0 + arc) {
      const double phi = (s - 3.0) / r;
      return {3.0 + r * std::sin(phi), r - r * std::cos(phi)};
    }
    return {3.0 + r, r + (s - 3.0 - arc)};
  };
  return sampled_trajectory("a", 0.1, 1.0 + length / 0.5, path, ramp_schedule(0.5, 0.5, length));
}

RunResult run_corner(double r) {
  Scenario sc;
  const Trajectory plan = corner(r);
  sc.vehicles.push_back(
      agv("a", {0.0, 0.0, 0.0}, {plan.points.back().x(), plan.points.back().y(), kPi / 2}));
  return execute_plan(sc, plan_of({plan}));
}

TEST(TurningRadius, APlanTighterThanRminIsFlaggedInPlanAndExecution) {
  const RunResult run = run_corner(0.6);  // R_min of the agv is 0.8 / tan(35 deg) = 1.143 m
  test::expect_clean(run);
  EXPECT_GT(run.vehicles[0].plan_violations, 0);
  EXPECT_GT(run.vehicles[0].plan_curvature_ratio_max, 1.5);
  EXPECT_GT(run.vehicles[0].steer_saturation_s, 0.0);
  EXPECT_GT(run.vehicles[0].demanded_curvature_max, 1.0);
}

TEST(TurningRadius, APlanWithinRminIsClean) {
  const RunResult run = run_corner(3.0);
  test::expect_clean(run);
  EXPECT_EQ(run.vehicles[0].plan_violations, 0);
  EXPECT_EQ(run.vehicles[0].steer_saturation_s, 0.0);
  EXPECT_LT(run.vehicles[0].demanded_curvature_max, 1.0);
  EXPECT_TRUE(run.vehicles[0].reached_goal);
}

// --- determinism, bad input -------------------------------------------------------------

Scenario crossing_scenario() {
  Scenario sc;
  sc.world.bounds = Bounds{{-10.0, -10.0}, {10.0, 10.0}};
  sc.world.obstacles.push_back(Obstacle::circle({3.0, 3.0}, 1.0));
  sc.world.obstacles.push_back(Obstacle::polygon({{-6, 3}, {-4, 3}, {-5, 5}}));
  sc.vehicles.push_back(agv("a", {-8.0, 0.0, 0.0}, {8.0, 0.0, 0.0}));
  sc.vehicles.push_back(agv("b", {0.0, -8.0, kPi / 2}, {0.0, 8.0, kPi / 2}));
  sc.vehicles.push_back(agv("c", {8.0, -2.0, kPi}, {-8.0, -2.0, kPi}));
  return sc;
}

TEST(Determinism, TwoRunsGiveIdenticalReportsAndTraces) {
  const Scenario sc = crossing_scenario();
  const PlanResult plan = plan_straight(sc);
  ASSERT_EQ(plan.trajectories.size(), 3u);
  const RunResult first = execute_plan(sc, plan);
  const RunResult second = execute_plan(sc, plan);
  test::expect_clean(first);
  const std::vector<std::string> names{"a", "b", "c"};
  // report.json of both, without the wall-clock profile (the only part that may differ).
  RunRecord a = sim::run_record(sc, first), b = sim::run_record(sc, second);
  a.execution->timing = b.execution->timing = RunTiming{};
  EXPECT_EQ(report_json(a), report_json(b));
  EXPECT_EQ(trace_csv(first.trace, names), trace_csv(second.trace, names));
  EXPECT_FALSE(first.trace.empty());
  // Crossing at the origin on straight lines at the same speed: a and b do meet.
  EXPECT_GE(first.collision_count(CollisionKind::vehicle_vehicle), 1);
}

TEST(Determinism, RunsOnTwoThreadsAtOnceMatchASerialRun) {
  const Scenario sc = crossing_scenario();
  const PlanResult plan = plan_straight(sc);
  const std::vector<std::string> names{"a", "b", "c"};
  const std::string serial = trace_csv(execute_plan(sc, plan).trace, names);
  std::string on_thread[2];
  std::vector<std::thread> threads;
  for (int i = 0; i < 2; ++i)
    threads.emplace_back([&, i] { on_thread[i] = trace_csv(execute_plan(sc, plan).trace, names); });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(on_thread[0], serial);
  EXPECT_EQ(on_thread[1], serial);
}

TEST(Execution, TraceIsSampledAtTraceDt) {
  Scenario sc = crossing_scenario();
  sc.sim.duration = 2.0;
  sc.sim.trace_dt = 0.05;
  const RunResult run = execute_plan(sc, plan_straight(sc));
  // t = 0, 0.05, ..., 2.0 for each of 3 vehicles.
  ASSERT_EQ(run.trace.size(), 41u * 3u);
  EXPECT_NEAR(run.trace[3 * 7].t, 0.35, 1e-9);
  EXPECT_NEAR(run.trace.back().t, 2.0, 1e-9);
  EXPECT_NEAR(run.simulated_time, 2.0, 1e-9);
}

TEST(Execution, PointModelsCannotBeDriven) {
  Scenario sc = crossing_scenario();
  sc.vehicles[1].model = *named_vehicle_model("point");
  const auto problem = sim::execution_problem(sc);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("--vehicle-model agv"), std::string::npos);
  const RunResult run = execute_plan(sc, plan_straight(sc));
  EXPECT_EQ(run.status, sim::RunStatus::invalid_input);
  EXPECT_TRUE(run.trace.empty());
}

TEST(Execution, BadPlansComeBackAsAStatus) {
  Scenario sc = crossing_scenario();
  PlanResult plan = plan_straight(sc);
  plan.trajectories[2].points[3].x() = std::nan("");
  EXPECT_EQ(execute_plan(sc, plan).status, sim::RunStatus::invalid_input);
  plan.trajectories.pop_back();
  EXPECT_EQ(execute_plan(sc, plan).status, sim::RunStatus::invalid_input);
  PlanResult failed;
  failed.status = PlannerStatus::invalid_input;
  EXPECT_EQ(execute_plan(sc, failed).status, sim::RunStatus::plan_failed);
}

// A plan's duration decides a run's length when sim.duration is 0. The loader and the
// external-plan reader refuse plans beyond the limits; one that reaches the simulation
// anyway is cut at limits::kMaxSimSteps instead of overflowing the step count.
TEST(Execution, AHugePlanDurationIsCutAtTheStepLimit) {
  Scenario sc;
  sc.vehicles.push_back(agv("a", {0.0, 0.0, 0.0}, {5.0, 0.0, 0.0}));
  Trajectory plan = straight_line("a", {0, 0}, {5, 0}, 0.5, 1.0);
  plan.dt = 1e300;
  const sim::Simulation huge(sc, plan_of({plan}));
  EXPECT_EQ(huge.max_steps(), static_cast<long>(limits::kMaxSimSteps));
  plan.dt = 0.5;
  const sim::Simulation normal(sc, plan_of({plan}));
  EXPECT_EQ(normal.max_steps(), std::lround((plan.duration() + 20.0) / sc.sim.dt));
}

TEST(Execution, EndsEarlyOnceEveryVehicleRestsAtItsGoal) {
  Scenario sc;
  sc.vehicles.push_back(agv("a", {0.0, 0.0, 0.0}, {5.0, 0.0, 0.0}));
  const Trajectory plan = straight_line("a", {0, 0}, {5, 0}, 0.5, 1.0);
  const RunResult run = execute_plan(sc, plan_of({plan}));
  EXPECT_TRUE(run.success);
  EXPECT_LT(run.simulated_time, plan.duration() + 5.0);
  sc.sim.stop_when_arrived = false;
  const RunResult full = execute_plan(sc, plan_of({plan}));
  EXPECT_NEAR(full.simulated_time, plan.duration() + 20.0, 1e-9);
  EXPECT_NEAR(full.trace.back().x, 5.0, sc.tracker.goal_tolerance);
}

// A long trip planned in few waypoints has segments longer than the tracker's window (200 m
// in 40 waypoints: 4.9 m each, window 3 m). The car drives it to the goal on the line.
TEST(Tracking, ALongTripWithSegmentsLongerThanTheWindowReachesItsGoal) {
  Scenario sc;
  sc.vehicles.push_back(agv("far", {0.0, 0.0, 0.0}, {200.0, 0.0, 0.0}));
  const PlanResult plan = plan_straight(sc);
  ASSERT_GT(plan.trajectories[0].points[1].x(), sc.tracker.projection_window);
  const RunResult run = execute_plan(sc, plan);
  test::expect_clean(run);
  ASSERT_EQ(run.vehicles.size(), 1u);
  EXPECT_TRUE(run.vehicles[0].reached_goal);
  EXPECT_LT(run.vehicles[0].cross_track_max, 0.01);
  EXPECT_NEAR(run.vehicles[0].path_length, 200.0, sc.tracker.goal_tolerance + 0.05);
}

// Bad numbers are a status, not a crash (DESIGN.md): a runaway speed controller (gain 1e300,
// no speed or acceleration limit to speak of) drives the body's velocity to infinity in
// float, Box2D's translation clamp turns it into NaN, and the run stops with
// numerical_failure, the vehicle named, the warning counted and the trace kept up to the
// failure.
TEST(NumericalFailure, ARunawayControllerStopsTheRunWithAStatus) {
  Scenario sc;
  sc.vehicles.push_back(agv("runaway", {0.0, 0.0, 0.0}, {20.0, 0.0, 0.0}));
  sc.vehicles[0].model.max_speed = 1e300;
  sc.vehicles[0].model.max_accel = 1e300;
  sc.tracker.speed_gain = 1e300;
  sc.sim.duration = 5.0;
  const RunResult run = execute_plan(sc, plan_straight(sc));
  EXPECT_EQ(run.status, sim::RunStatus::numerical_failure);
  EXPECT_FALSE(run.success);
  EXPECT_GE(run.warnings.non_finite_state, 1);
  EXPECT_NE(run.message.find("vehicle runaway: non-finite body state"), std::string::npos)
      << run.message;
  EXPECT_LT(run.simulated_time, 1.0);  // stopped at once, not run to its 5 s
  ASSERT_FALSE(run.trace.empty());
  for (const TraceSample& s : run.trace)
    EXPECT_TRUE(std::isfinite(s.x) && std::isfinite(s.y)) << s.t;
  ASSERT_EQ(run.vehicles.size(), 1u);
  EXPECT_FALSE(run.vehicles[0].reached_goal);
  // The same run with a sane gain completes.
  sc.tracker.speed_gain = TrackerParams{}.speed_gain;
  EXPECT_EQ(execute_plan(sc, plan_straight(sc)).status, sim::RunStatus::completed);
}

}  // namespace
}  // namespace fleetbed
