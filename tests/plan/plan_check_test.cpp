// The plan checker on hand-made plans whose verdict is known: poses, curvature (interior and
// the arcs at both ends), speed, and overlaps found continuously in time.
#include "fleetbed/plan/plan_check.h"
#include "fleetbed/core/physics_limits.h"

#include "planner_test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fleetbed {
namespace {

/// An agv (1.2 m x 0.7 m, R_min = 0.8 / tan 35 deg, 1.5 m/s) of unlimited acceleration.
VehicleSpec car(const std::string& name, Pose start, Pose goal) {
  VehicleSpec v = test::agv(name, start, goal);
  // These plans start and stop at full speed; accelerations have tests of their own
  // (PlanCheck.Acceleration...), with the agv's own max_accel.
  v.model.max_accel = 1e6;
  return v;
}

/// A straight plan from `a` to `b` with `n` segments of `dt` seconds.
Trajectory line(const std::string& name, Vec2 a, Vec2 b, int n, double dt) {
  Trajectory t;
  t.vehicle = name;
  t.dt = dt;
  for (int k = 0; k <= n; ++k) t.points.push_back(a + (b - a) * (static_cast<double>(k) / n));
  return t;
}

std::vector<PlanViolationKind> kinds(const PlanVerdict& v) {
  std::vector<PlanViolationKind> out;
  for (const PlanViolation& x : v.violations) out.push_back(x.kind);
  return out;
}

TEST(PlanCheck, AStraightDriveAtTopSpeedIsValid) {
  Scenario s;
  s.vehicles = {car("a", {0, 0, 0}, {15, 0, 0})};
  const PlanVerdict v = check_plan(s, {line("a", {0, 0}, {15, 0}, 10, 1.0)});  // 1.5 m/s
  EXPECT_TRUE(v.valid());
  EXPECT_EQ(v.vehicles_checked, 1);
}

TEST(PlanCheck, PosesAndSpeed) {
  Scenario s;
  s.vehicles = {car("a", {0, 0, 0}, {15, 0, 0})};
  // Starts 0.5 m off, ends at (15, 0); 10 m in 5 s is 2 m/s > 1.5 m/s on every segment.
  PlanVerdict v = check_plan(s, {line("a", {0.5, 0}, {15, 0}, 5, 1.45)});
  ASSERT_FALSE(v.valid());
  EXPECT_EQ(v.violations[0].kind, PlanViolationKind::start_pose);
  EXPECT_NEAR(v.violations[0].amount, 0.5, 1e-12);
  ASSERT_EQ(v.violations.size(), 6u);
  EXPECT_EQ(v.violations[1].kind, PlanViolationKind::speed);
  EXPECT_NEAR(v.violations[1].amount, 2.9 / 1.45 / 1.5, 1e-12);
  v = check_plan(s, {line("a", {0, 0}, {14, 0}, 10, 1.0)});
  EXPECT_EQ(kinds(v), std::vector<PlanViolationKind>{PlanViolationKind::goal_pose});
  // A missing trajectory is a violation of that vehicle, not a crash.
  v = check_plan(s, {});
  EXPECT_EQ(kinds(v), std::vector<PlanViolationKind>{PlanViolationKind::start_pose});
}

/// A quarter circle of radius r from (0, 0) heading +x, turning left, in n segments at
/// speed 1 m/s.
Trajectory arc(double r, int n) {
  Trajectory t;
  t.vehicle = "a";
  const double step = 0.5 * kPi / n;
  t.dt = r * step;  // chord ~ arc length r * step at 1 m/s
  for (int k = 0; k <= n; ++k)
    t.points.push_back({r * std::sin(k * step), r - r * std::cos(k * step)});
  return t;
}

TEST(PlanCheck, CurvatureAgainstTheTurningRadiusInsideAndAtBothEnds) {
  const double r_min = test::agv_model().min_turning_radius();
  for (const double factor : {1.1, 0.9}) {
    const double r = factor * r_min;
    Scenario s;
    s.vehicles = {car("a", {0, 0, 0}, {r, r, kPi / 2})};
    const PlanVerdict v = check_plan(s, {arc(r, 12)});
    if (factor > 1.0) {
      EXPECT_TRUE(v.valid()) << plan_violation_name(v.violations[0].kind);
      continue;
    }
    // Every interior waypoint asks the body centre for 1 / (0.9 R_min) (Menger curvature of
    // points on a circle is exact); the rear axle, L / 2 behind the centre, then runs a
    // circle of radius sqrt(r^2 - (L/2)^2), which the checker measures. At the two ends the
    // checker solves for the axle arc that takes the car from its end pose to the neighbour
    // 0.14 m away (closer than 2 L): the centre of a turning car moves off its heading
    // towards the turn, so from a heading along the centre's own circle that arc is gentle.
    const double half = 0.5 * s.vehicles[0].model.wheelbase;
    const double axle_radius = std::sqrt(r * r - half * half);
    ASSERT_EQ(v.violations.size(), 11u);
    for (const PlanViolation& x : v.violations) {
      EXPECT_EQ(x.kind, PlanViolationKind::curvature);
      EXPECT_GT(x.time, 0.0);
      EXPECT_LT(x.time, 0.5 * kPi * r - 1e-9);  // before the goal
      EXPECT_NEAR(x.amount, r_min / axle_radius, 1e-9);
    }
  }
}

TEST(PlanCheck, TheTurnIntoTheGoalHeadingIsPartOfThePlan) {
  Scenario s;
  // A straight plan ending where the car must face +y: the arc into that heading through
  // the last waypoint 1.5 m back
  // has its chord at 90 deg to the heading: kappa = 2 / 1.5 > 1 / R_min.
  s.vehicles = {car("a", {0, 0, 0}, {15, 0, kPi / 2})};
  const PlanVerdict v = check_plan(s, {line("a", {0, 0}, {15, 0}, 10, 1.0)});
  ASSERT_EQ(v.violations.size(), 1u);
  EXPECT_EQ(v.violations[0].kind, PlanViolationKind::curvature);
  EXPECT_DOUBLE_EQ(v.violations[0].time, 10.0);
  // Measured at the rear axle, 0.4 m behind the centre (below): the chord of the axle is
  // at least 90 deg off the heading too, so the curvature is at least 2 / d for an axle
  // chord d of at most 1.5 + 0.8 m and at most 2 / (1.5 - 0.8): far above 1 / R_min.
  const double r_min = s.vehicles[0].model.min_turning_radius();
  EXPECT_GE(v.violations[0].amount, 2.0 / 2.3 * r_min);
  EXPECT_LE(v.violations[0].amount, 2.0 / 0.7 * r_min);
  EXPECT_GT(v.violations[0].amount, 1.2);
}

/// The body-centre plan of a car whose rear axle runs a circle of radius `axle_radius` about
/// the origin counter-clockwise from angle 0, `n` steps of `step` m of axle arc, 1 s each.
/// The car's heading is the axle circle's tangent; the centre leads the axle by L / 2.
struct AxleArc {
  Trajectory plan;
  Pose start, goal;
};
AxleArc axle_arc(double axle_radius, double wheelbase, int n, double step) {
  AxleArc a;
  a.plan.vehicle = "a";
  a.plan.dt = 1.0;
  const auto pose_at = [&](double phi) {
    const double heading = phi + 0.5 * kPi;
    return Pose{axle_radius * std::cos(phi) + 0.5 * wheelbase * std::cos(heading),
                axle_radius * std::sin(phi) + 0.5 * wheelbase * std::sin(heading), heading};
  };
  for (int k = 0; k <= n; ++k) a.plan.points.push_back(pose_at(k * step / axle_radius).position());
  a.start = pose_at(0.0);
  a.goal = pose_at(n * step / axle_radius);
  return a;
}

// The steering bounds the rear axle's path (R_min = L / tan(max_steer) is its radius), and a
// plan is the body centre's, which on an arc runs a wider circle and leaves the start 9.5 deg
// off the heading for the clcbs car (atan(0.5 / 3)). A car at full lock is valid, inside and
// at both ends; its axle on 0.98 R_min is not, by 1 / 0.98 everywhere; and a plan that puts
// the centre on a circle of R_min asks the axle for sqrt(R^2 - (L/2)^2) < R_min.
TEST(PlanCheck, CurvatureIsTheRearAxlesAtFullLockAndAtBothEnds) {
  const VehicleModel model = *named_vehicle_model("clcbs");  // L = 1 m, R_min = 3 m, 2 m/s
  const double r_min = model.min_turning_radius();
  const auto check = [&](double axle_radius) {
    const AxleArc a = axle_arc(axle_radius, model.wheelbase, 6, 2.0);
    Scenario s;
    s.vehicles = {car("a", a.start, a.goal)};
    s.vehicles[0].model = model;
    s.vehicles[0].model.max_accel = 1e6;  // the plan starts at speed
    return check_plan(s, {a.plan});
  };
  const PlanVerdict full_lock = check(r_min);
  EXPECT_TRUE(full_lock.valid()) << plan_violation_name(full_lock.violations[0].kind) << " at "
                                 << full_lock.violations[0].time << ": "
                                 << full_lock.violations[0].amount;
  const PlanVerdict tight = check(0.98 * r_min);
  ASSERT_EQ(tight.violations.size(), 7u);
  for (const PlanViolation& x : tight.violations) {
    EXPECT_EQ(x.kind, PlanViolationKind::curvature);
    EXPECT_NEAR(x.amount, 1.0 / 0.98, 1e-9);
  }
  // The centre on a circle of R_min: the axle runs sqrt(R_min^2 - 1/4).
  const double centre_on_r_min = std::sqrt(r_min * r_min - 0.25);
  const PlanVerdict centre = check(centre_on_r_min);
  ASSERT_EQ(centre.violations.size(), 7u);
  EXPECT_NEAR(centre.violations[3].amount, r_min / centre_on_r_min, 1e-9);
}

TEST(PlanCheck, HeadOnOverlapIsFoundBetweenWaypointsOnce) {
  Scenario s;
  s.vehicles = {car("a", {-6, 0, 0}, {6, 0, 0}), car("b", {6, 0, kPi}, {-6, 0, kPi})};
  const PlanVerdict v =
      check_plan(s, {line("a", {-6, 0}, {6, 0}, 8, 1.0), line("b", {6, 0}, {-6, 0}, 8, 1.0)});
  ASSERT_EQ(v.violations.size(), 1u);
  const PlanViolation& x = v.violations[0];
  EXPECT_EQ(x.kind, PlanViolationKind::vehicle_overlap);
  EXPECT_EQ(x.vehicles, (std::vector<std::string>{"a", "b"}));
  // The fronts come within Box2D's contact distance of two skins, 0.02 m, when
  // 12 - 3 t = 1.2 + 0.02: t = 3.5933 s, reported at a sample within one of it (samples are
  // 0.05 / 1.5 s apart: at most 0.05 m of motion per footprint point).
  const double contact = physics::kCarCarContactDistance;
  EXPECT_NEAR(x.time, (12.0 - 1.2 - contact) / 3.0, 0.05 / 1.5 + 1e-9);
  // Deepest when the bodies coincide: the smallest separating-axis overlap is their width,
  // plus the contact distance.
  EXPECT_NEAR(x.amount, 0.7 + contact, 1e-6);
}

TEST(PlanCheck, CrossingPathsMeetOnlyBetweenTheirTwoWaypoints) {
  // One segment each: at both waypoint times the cars are 8.5 m apart; at t = 4 s both are at
  // the origin. A check at equal time indices alone would call this plan valid.
  Scenario s;
  s.vehicles = {car("a", {-6, 0, 0}, {6, 0, 0}), car("b", {0, -6, kPi / 2}, {0, 6, kPi / 2})};
  const PlanVerdict v =
      check_plan(s, {line("a", {-6, 0}, {6, 0}, 1, 8.0), line("b", {0, -6}, {0, 6}, 1, 8.0)});
  ASSERT_EQ(v.violations.size(), 1u);
  EXPECT_EQ(v.violations[0].kind, PlanViolationKind::vehicle_overlap);
  EXPECT_GT(v.violations[0].time, 3.0);
  EXPECT_LT(v.violations[0].time, 4.0);
  // Half a minute later b's plan starts: they pass one after the other, valid.
  Trajectory late = line("b", {0, -6}, {0, 6}, 9, 1.0);
  late.points.insert(late.points.begin(), 8, late.points.front());  // wait 8 s, then go
  EXPECT_TRUE(check_plan(s, {line("a", {-6, 0}, {6, 0}, 1, 8.0), late}).valid());
}

TEST(PlanCheck, ObstaclesAndWalls) {
  Scenario s;
  s.world.bounds = Bounds{Vec2(-10, -10), Vec2(10, 10)};
  s.vehicles = {car("a", {-8, 0, 0}, {7, 0, 0})};
  // A disc of radius 0.8 whose edge is `gap` from the car's side as it drives past: Box2D
  // counts contact within 0.01 m of a circle. At 15 mm no sample spacing of 0.05 m settles it
  // (the gap's excess of 5 mm is less than half a sample's motion): bisection does.
  const double disc = physics::car_obstacle_contact_distance(Obstacle::circle(Vec2(0, 0), 1.0));
  EXPECT_DOUBLE_EQ(disc, 0.01);
  for (const double gap : {-1.15, 0.005, 0.015, 0.2}) {
    s.world.obstacles = {Obstacle::circle(Vec2(0, 0.35 + 0.8 + gap), 0.8)};
    const PlanVerdict v = check_plan(s, {line("a", {-8, 0}, {7, 0}, 10, 1.0)});
    if (gap < disc) {
      ASSERT_EQ(v.violations.size(), 1u) << gap;
      EXPECT_EQ(v.violations[0].kind, PlanViolationKind::obstacle_overlap);
      EXPECT_EQ(v.violations[0].obstacle, 0);
      EXPECT_NEAR(v.violations[0].amount, disc - gap, 1e-6) << gap;
    } else {
      EXPECT_TRUE(v.valid()) << gap;
    }
  }
  s.world.obstacles.clear();
  s.vehicles = {car("a", {0, 0, 0}, {0, 9.8, kPi / 2})};
  s.vehicles[0].start.heading = kPi / 2;
  const PlanVerdict v = check_plan(s, {line("a", {0, 0}, {0, 9.8}, 10, 1.0)});
  ASSERT_EQ(v.violations.size(), 1u);
  EXPECT_EQ(v.violations[0].kind, PlanViolationKind::wall_overlap);
  // The nose 0.4 m past the wall, which Box2D touches from 0.02 m on.
  EXPECT_NEAR(v.violations[0].amount, 0.6 - 0.2 + physics::kCarWallContactDistance, 1e-6);
  // Along the wall 15 mm from it the car touches (two skins, 0.02 m); 25 mm from it, not.
  s.vehicles = {car("a", {-8, 9.65 - 0.015, 0}, {7, 9.65 - 0.015, 0})};
  EXPECT_FALSE(check_plan(s, {line("a", {-8, 9.635}, {7, 9.635}, 10, 1.0)}).valid());
  s.vehicles = {car("a", {-8, 9.65 - 0.025, 0}, {7, 9.65 - 0.025, 0})};
  EXPECT_TRUE(check_plan(s, {line("a", {-8, 9.625}, {7, 9.625}, 10, 1.0)}).valid());
}

// A car parked with its back 15 mm from a disc drives away: the start is clear of
// Box2D's contact distance and so is every moment after, though no footprint grown by half a
// sample's motion would be. 5 mm away it touches from the first moment.
TEST(PlanCheck, AStartNextToAnObstacleCanBeLeft) {
  Scenario s;
  s.vehicles = {car("a", {0, 0, 0}, {10, 0, 0})};
  for (const double gap : {0.005, 0.015}) {
    s.world.obstacles = {Obstacle::circle(Vec2(-0.6 - 0.8 - gap, 0.0), 0.8)};
    const PlanVerdict v = check_plan(s, {line("a", {0, 0}, {10, 0}, 10, 1.0)});
    if (gap < 0.01) {
      ASSERT_EQ(v.violations.size(), 1u);
      EXPECT_EQ(v.violations[0].kind, PlanViolationKind::obstacle_overlap);
      EXPECT_EQ(v.violations[0].time, 0.0);
    } else {
      EXPECT_TRUE(v.valid());
    }
  }
}

// A trapezoid speed profile sampled at dt: the waypoints are s(k dt) of a profile that
// accelerates at `accel` from rest to `peak`, cruises, and brakes at `accel` to rest. Segment
// speeds are then the profile's means over each dt, whose differences are accel * dt inside a
// ramp (a_k = accel exactly) and less where a ramp begins or ends.
Trajectory trapezoid(double accel, double peak, double cruise_s, double dt) {
  const double ramp = peak / accel, total = 2.0 * ramp + cruise_s;
  const auto s = [&](double t) {
    if (t < ramp) return 0.5 * accel * t * t;
    if (t < ramp + cruise_s) return 0.5 * peak * ramp + peak * (t - ramp);
    const double left = total - t;
    return peak * (ramp + cruise_s) - 0.5 * accel * left * left;
  };
  Trajectory tr;
  tr.vehicle = "a";
  tr.dt = dt;
  const int n = static_cast<int>(std::lround(total / dt));
  for (int k = 0; k <= n; ++k) tr.points.push_back({s(k * dt), 0.0});
  return tr;
}

Scenario one_agv(double goal_x) {
  Scenario s;
  s.vehicles = {test::agv("a", {0, 0, 0}, {goal_x, 0, 0})};  // 1 m/s^2, 1.5 m/s
  return s;
}

TEST(PlanCheck, AccelerationTrapezoidAtMaxAccelIsValidAndTwoPercentMoreIsNot) {
  const double a_max = test::agv_model().max_accel;
  ASSERT_EQ(a_max, 1.0);
  // 1 s up to 1 m/s, 2 s at it, 1 s down: 3 m. Waypoints 0.1 s apart, exact in binary to
  // within rounding, so every a_k is a_max to ~1e-14.
  const Trajectory at_limit = trapezoid(a_max, 1.0, 2.0, 0.1);
  const PlanVerdict valid = check_plan(one_agv(at_limit.points.back().x()), {at_limit});
  EXPECT_TRUE(valid.valid()) << plan_violation_name(valid.violations[0].kind) << " at "
                             << valid.violations[0].time << ": " << valid.violations[0].amount;

  const Trajectory over = trapezoid(1.02 * a_max, 1.02, 2.0, 0.1);
  const PlanVerdict invalid = check_plan(one_agv(over.points.back().x()), {over});
  ASSERT_FALSE(invalid.valid());
  // The ramps' inner waypoints (a_k = 1.02 a_max), not waypoint 0 (the first segment's mean
  // speed is half a step's worth, a_0 = 0.51 a_max) nor the ramps' ends.
  for (const PlanViolation& v : invalid.violations) {
    EXPECT_EQ(v.kind, PlanViolationKind::acceleration);
    EXPECT_NEAR(v.amount, 1.02, 1e-9);
    EXPECT_GT(v.time, 0.05);
  }
  EXPECT_NEAR(invalid.violations.front().time, 0.1, 1e-12);
}

TEST(PlanCheck, APlanThatStartsAtCruiseSpeedAsksForTheImpossibleAtZero) {
  // 1 m/s from the first segment: the car at rest before it must reach 1 m/s within one dt
  // (0.5 s): 2 m/s^2, and stop as fast at the end.
  Scenario s = one_agv(5.0);
  const PlanVerdict v = check_plan(s, {line("a", {0, 0}, {5, 0}, 10, 0.5)});
  ASSERT_EQ(v.violations.size(), 2u);
  EXPECT_EQ(v.violations[0].kind, PlanViolationKind::acceleration);
  EXPECT_EQ(v.violations[0].time, 0.0);
  EXPECT_NEAR(v.violations[0].amount, 2.0, 1e-12);
  EXPECT_NEAR(v.violations[1].time, 5.0, 1e-12);
  // A key of the scenario: a tolerance of 100 % passes it.
  s.check.accel_tolerance = 1.0;
  EXPECT_TRUE(check_plan(s, {line("a", {0, 0}, {5, 0}, 10, 0.5)}).valid());
}

TEST(PlanCheck, EndHeadingsThePlanCarriesAreJudgedAgainstTheScenario) {
  Scenario s;
  s.vehicles = {car("a", {0, 0, 0}, {15, 0, 0})};
  Trajectory tr = line("a", {0, 0}, {15, 0}, 10, 1.0);
  tr.end_headings = EndHeadings{0.0, 0.02};  // ends 0.02 rad off the goal heading
  const PlanVerdict v = check_plan(s, {tr});
  ASSERT_EQ(kinds(v), std::vector<PlanViolationKind>{PlanViolationKind::goal_pose});
  EXPECT_NEAR(v.violations[0].amount, 0.02, 1e-15);
  EXPECT_NEAR(v.violations[0].time, 10.0, 1e-15);
  s.check.heading_tolerance = 0.03;
  EXPECT_TRUE(check_plan(s, {tr}).valid());
  tr.end_headings = EndHeadings{-0.05, 0.0};  // the start, the short way round
  EXPECT_EQ(kinds(check_plan(s, {tr})),
            std::vector<PlanViolationKind>{PlanViolationKind::start_pose});
}

// Waypoints rounded to 2 decimals (a file's precision) move a full-lock arc's Menger
// curvature above kappa_max; judged within the rounding (coordinate_resolution, the
// rounding's half-unit in both coordinates) the plan is what it was made as, valid.
TEST(PlanCheck, RoundedWaypointsAreJudgedWithinTheirRounding) {
  const VehicleModel model = *named_vehicle_model("clcbs");
  AxleArc a = axle_arc(model.min_turning_radius(), model.wheelbase, 6, 2.0);
  for (Vec2& p : a.plan.points)
    p = {std::round(p.x() * 100.0) / 100.0, std::round(p.y() * 100.0) / 100.0};
  Scenario s;
  s.vehicles = {car("a", a.start, a.goal)};
  s.vehicles[0].model = model;
  s.vehicles[0].model.max_accel = 1e6;
  const PlanVerdict exact = check_plan(s, {a.plan});
  ASSERT_FALSE(exact.valid());
  for (const PlanViolation& v : exact.violations) {
    EXPECT_EQ(v.kind, PlanViolationKind::curvature);
    // A rounding's worth: about 4 * 0.0071 m / (2 m)^2 = 0.0071 /m, 2 % of kappa_max, and
    // as much again from the sides.
    EXPECT_LT(v.amount, 1.05);
  }
  s.check.coordinate_resolution = 0.005 * std::sqrt(2.0);
  const PlanVerdict within = check_plan(s, {a.plan});
  EXPECT_TRUE(within.valid()) << plan_violation_name(within.violations[0].kind) << " at "
                              << within.violations[0].time;
}

}  // namespace
}  // namespace fleetbed
