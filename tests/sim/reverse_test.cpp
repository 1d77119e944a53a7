// Reverse gear end to end: plans with reverse segments and cusps, judged by the checker and
// executed by the tracker in Box2D (docs/execution.md, "Reverse and cusps").
#include "fleetbed/plan/plan_check.h"
#include "fleetbed/sim/runner.h"
#include "sim_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace fleetbed {
namespace {

using test::expect_clean;
using test::plan_of;
using test::samples_of;

/// A path built from pieces driven at a constant speed: arcs and straights of the car's
/// reference point (the body centre, which the planner plans and the checker checks), the
/// heading the tangent in forward and the tangent + pi in reverse, and pauses at the cusps.
class PieceBuilder {
 public:
  PieceBuilder(Pose start, double speed, double dt) : pose_(start), speed_(speed), dt_(dt) {
    tr_.vehicle = "car";
    tr_.dt = dt;
    tr_.points.push_back(start.position());
  }
  /// Drives `length` metres in `gear` on a path of curvature `kappa` (1/m, signed: positive
  /// turns the car's heading counter-clockwise per metre driven forward).
  void drive(Gear gear, double kappa, double length) {
    const int steps = static_cast<int>(std::ceil(length / (speed_ * dt_) - 1e-9));
    const double ds = length / steps;
    const double g = gear_sign(gear);
    for (int i = 0; i < steps; ++i) {
      // Exact arc (or straight) of ds: the heading turns by c ds, c = g kappa, and the
      // centre moves by g times the integral of (cos h, sin h).
      const double h0 = pose_.heading;
      const double c = g * kappa;
      const double h1 = h0 + c * ds;
      const Vec2 step =
          c != 0.0 ? Vec2(std::sin(h1) - std::sin(h0), std::cos(h0) - std::cos(h1)) * (g / c)
                   : Vec2(std::cos(h0), std::sin(h0)) * (g * ds);
      pose_ = Pose{pose_.x + step.x(), pose_.y + step.y(), h1};
      tr_.points.push_back(pose_.position());
      tr_.gears.push_back(gear);
    }
  }
  /// Stands still for `steps` waypoints in the gear it arrived in.
  void pause(int steps) {
    for (int i = 0; i < steps; ++i) {
      tr_.points.push_back(pose_.position());
      tr_.gears.push_back(tr_.gears.back());
    }
  }
  const Trajectory& trajectory() const { return tr_; }
  Pose pose() const { return pose_; }

 private:
  Pose pose_;
  double speed_;
  double dt_;
  Trajectory tr_;
};

constexpr double kPlanSpeed = 0.5;  // m/s: below the agv's max_reverse_speed (0.75)
constexpr double kPlanDt = 0.2;     // s between waypoints

/// A three-point turn of the agv from facing east to facing west: forward left, reverse
/// (steering right, so the heading keeps turning left), forward left, each 60 deg of arc of
/// radius `reverse_radius` for the middle one and `radius` for the others, then 2 m
/// straight; two cusps, each with a 2 s pause.
Trajectory three_point_turn(double radius, double reverse_radius) {
  PieceBuilder b(Pose{0.0, 0.0, 0.0}, kPlanSpeed, kPlanDt);
  const double turn = kPi / 3.0;
  b.drive(Gear::forward, 1.0 / radius, turn * radius);
  b.pause(10);
  b.drive(Gear::reverse, -1.0 / reverse_radius, turn * reverse_radius);
  b.pause(10);
  b.drive(Gear::forward, 1.0 / radius, turn * radius);
  b.drive(Gear::forward, 0.0, 2.0);
  return b.trajectory();
}

/// The scenario of a plan for one agv: its start and goal the plan's ends, the headings
/// given, inside walls `margin` metres beyond every footprint of the plan's waypoints.
Scenario scenario_for(const Trajectory& tr, double start_heading, double goal_heading,
                      double margin) {
  Scenario s;
  s.name = "three-point-turn";
  const Vec2 a = tr.points.front();
  const Vec2 z = tr.points.back();
  s.vehicles.push_back(
      test::agv("car", Pose{a.x(), a.y(), start_heading}, Pose{z.x(), z.y(), goal_heading}));
  const auto headings = waypoint_headings(tr, start_heading, goal_heading);
  Bounds b{Vec2::Constant(1e9), Vec2::Constant(-1e9)};
  for (size_t k = 0; k < tr.points.size(); ++k) {
    const Pose p{tr.points[k].x(), tr.points[k].y(), headings[k]};
    for (const Vec2& c : vehicle_footprint(s.vehicles[0].model, p)) {
      b.min = b.min.cwiseMin(c);
      b.max = b.max.cwiseMax(c);
    }
  }
  b.min -= Vec2::Constant(margin);
  b.max += Vec2::Constant(margin);
  s.world.bounds = b;
  // The plans drive 0.5 m/s from their first segment and change gear between two
  // segments at speed (the tracker brakes for both): 2.5 m/s^2 in one 0.2 s step, which the
  // checker's acceleration measure rightly refuses. What these tests judge is the reverse
  // gear, so accelerations pass here; PlanCheck.Acceleration... tests them.
  s.check.accel_tolerance = 1e6;
  return s;
}

TEST(Reverse, StraightReverseBacksFiveMetresAlongTheAxis) {
  // The car faces east at the origin and backs 5 m west: a reverse plan at 0.6 m/s after a
  // ramp of 0.5 m/s^2, slower than the agv's max_reverse_speed of 0.75 m/s.
  const VehicleModel model;
  Scenario s;
  s.vehicles.push_back(test::agv("car", Pose{0, 0, 0}, Pose{-5, 0, 0}));
  Trajectory tr = test::sampled_trajectory(
      "car", 0.1, 10.0, [](double d) { return Vec2(-d, 0.0); }, test::ramp_schedule(0.5, 0.6, 5.0));
  tr.gears.assign(tr.points.size() - 1, Gear::reverse);
  // It arrives at 0.6 m/s and stops within one 0.1 s step (the tracker brakes for it): the
  // checker's only objection is that acceleration, at the arrival.
  for (const PlanViolation& v : check_plan(s, {tr}).violations) {
    EXPECT_EQ(v.kind, PlanViolationKind::acceleration);
    EXPECT_GE(v.time, 0.6 / 0.5 + (5.0 - 0.5 * 0.6 * 0.6 / 0.5) / 0.6 - 0.1);
  }
  const sim::RunResult run = sim::execute_plan(s, plan_of({tr}));
  expect_clean(run);
  EXPECT_TRUE(run.success);
  const auto samples = samples_of(run.trace, 0);
  ASSERT_FALSE(samples.empty());
  double slowest = 0.0;
  for (const TraceSample& x : samples) {
    // Backwards throughout, never faster than the reverse limit (float speeds from Box2D).
    EXPECT_LE(x.speed, 1e-6) << "t = " << x.t;
    EXPECT_GE(x.speed, -model.max_reverse_speed * (1.0 + 1e-6)) << "t = " << x.t;
    EXPECT_LE(x.speed_cmd, 0.0) << "t = " << x.t;
    // On the axis, facing east: nothing turns a straight reverse (steer 0 exactly).
    EXPECT_NEAR(x.y, 0.0, 1e-6) << "t = " << x.t;
    EXPECT_NEAR(x.heading, 0.0, 1e-6) << "t = " << x.t;
    slowest = std::min(slowest, x.speed);
  }
  EXPECT_LT(slowest, -0.55);  // it did drive the plan's 0.6 m/s backwards
  const TraceSample& end = samples.back();
  EXPECT_LE(std::hypot(end.x + 5.0, end.y), s.tracker.goal_tolerance);
  EXPECT_NEAR(std::abs(end.speed), 0.0, 0.01);
}

TEST(Reverse, CheckerAcceptsAFeasibleThreePointTurn) {
  // Arcs of 2 m radius against the agv's R_min of 1.14 m, speeds of 0.5 m/s against 1.5 forward
  // and 0.75 in reverse, walls 0.5 m beyond every footprint.
  const Trajectory tr = three_point_turn(2.0, 2.0);
  ASSERT_EQ(gear_stretches(tr).size(), 3u);
  const Scenario s = scenario_for(tr, 0.0, kPi, 0.5);
  const PlanVerdict verdict = check_plan(s, {tr});
  for (const PlanViolation& v : verdict.violations)
    ADD_FAILURE() << plan_violation_name(v.kind) << " at t = " << v.time << ", " << v.amount;
  EXPECT_TRUE(verdict.valid());
}

TEST(Reverse, CheckerRejectsAReverseStretchTighterThanTheMinimumRadius) {
  const double r_min = VehicleModel{}.min_turning_radius();
  const Trajectory tr = three_point_turn(2.0, 0.8 * r_min);
  const std::vector<GearStretch> stretches = gear_stretches(tr);
  ASSERT_EQ(stretches.size(), 3u);
  const Scenario s = scenario_for(tr, 0.0, kPi, 0.5);
  const PlanVerdict verdict = check_plan(s, {tr});
  int curvature = 0;
  for (const PlanViolation& v : verdict.violations) {
    ASSERT_EQ(v.kind, PlanViolationKind::curvature);
    // Only inside the reverse stretch, by R_min over the rear axle's radius (the checker
    // measures the axle, L / 2 behind the centre whose arc has R = 0.8 R_min):
    // R_min / sqrt(R^2 - (L/2)^2), +- the path's sampling.
    const double k = v.time / tr.dt;
    EXPECT_GT(k, static_cast<double>(stretches[1].first) - 0.5);
    EXPECT_LT(k, static_cast<double>(stretches[1].last) + 0.5);
    const double half = 0.5 * VehicleModel{}.wheelbase, r = 0.8 * r_min;
    EXPECT_NEAR(v.amount, r_min / std::sqrt(r * r - half * half), 0.01);
    ++curvature;
  }
  EXPECT_GT(curvature, 0);
}

TEST(Reverse, CheckerHoldsReverseSegmentsToTheReverseSpeed) {
  // 1 m/s straight back: within the agv's 1.5 m/s forward, above its 0.75 m/s in reverse.
  Scenario s;
  s.vehicles.push_back(test::agv("car", Pose{0, 0, 0}, Pose{-4, 0, 0}));
  Trajectory tr;
  tr.vehicle = "car";
  tr.dt = 1.0;
  for (int k = 0; k <= 4; ++k) tr.points.emplace_back(-k, 0.0);
  tr.gears.assign(4, Gear::reverse);
  const PlanVerdict verdict = check_plan(s, {tr});
  ASSERT_EQ(verdict.violations.size(), 4u);
  for (const PlanViolation& v : verdict.violations) {
    EXPECT_EQ(v.kind, PlanViolationKind::speed);
    EXPECT_NEAR(v.amount, 1.0 / 0.75, 1e-12);
  }
  // A car that cannot reverse: the amount is the speed itself.
  s.vehicles[0].model.max_reverse_speed = 0.0;
  const PlanVerdict none = check_plan(s, {tr});
  ASSERT_EQ(none.violations.size(), 4u);
  EXPECT_EQ(none.violations[0].amount, 1.0);
  // Facing west and driving forward the same points ask for nothing.
  Scenario west = s;
  west.vehicles[0].start.heading = kPi;
  west.vehicles[0].goal.heading = kPi;
  Trajectory forward = tr;
  forward.gears.clear();
  EXPECT_TRUE(check_plan(west, {forward}).valid());
}

/// Arc length from the projection of `p` onto the stretch's polyline to its last waypoint.
double arc_length_to_end(const Trajectory& tr, const GearStretch& g, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity(), remaining = 0.0, after = 0.0;
  for (size_t k = g.last; k-- > g.first;) {
    const Vec2 a = tr.points[k], d = tr.points[k + 1] - a;
    const double len = d.norm();
    const double u = len > 0.0 ? std::clamp((p - a).dot(d) / (len * len), 0.0, 1.0) : 0.0;
    const double dist = (a + u * d - p).norm();
    if (dist < best) {
      best = dist;
      remaining = after + (1.0 - u) * len;
    }
    after += len;
  }
  return remaining;
}

TEST(Reverse, TrackerExecutesAThreePointTurnToItsGoalWithoutContact) {
  const Trajectory tr = three_point_turn(2.0, 2.0);
  const Scenario s = scenario_for(tr, 0.0, kPi, 0.5);
  ASSERT_TRUE(check_plan(s, {tr}).valid());
  const sim::RunResult run = sim::execute_plan(s, plan_of({tr}));
  expect_clean(run);
  EXPECT_TRUE(run.collisions.empty());
  EXPECT_TRUE(run.success);
  const auto samples = samples_of(run.trace, 0);
  ASSERT_FALSE(samples.empty());
  // It changed gear twice, each time at rest and at a cusp: a gear change is where a
  // nonzero speed command takes the other sign than the last nonzero one.
  std::vector<Vec2> cusps;
  for (const GearStretch& g : gear_stretches(tr))
    if (g.last + 1 < tr.points.size()) cusps.push_back(tr.points[g.last]);
  ASSERT_EQ(cusps.size(), 2u);
  std::vector<Vec2> changes;
  double last_sign = 1.0;
  for (const TraceSample& x : samples) {
    if (x.speed_cmd == 0.0 || (x.speed_cmd > 0.0) == (last_sign > 0.0)) continue;
    last_sign = -last_sign;
    EXPECT_LT(std::abs(x.speed), 0.02) << "t = " << x.t;
    changes.emplace_back(x.x, x.y);
  }
  ASSERT_EQ(changes.size(), 2u);
  // The tracker's rule: it changes gear at rest within goal_tolerance of the cusp along the
  // path. In the plane the cross-track error adds to that: near a stretch's end pure pursuit
  // aims at the straight continuation of its last segment, the arc's tangent at the cusp,
  // from the rear axle about l = l_min + L / 2 behind its lookahead point, and cuts inside
  // the arc by at most the gap between an arc of radius R and its tangent over l, l^2 / (2 R)
  // (0.25 m for the agv at R = 2 m).
  const double l = s.tracker.lookahead + 0.5 * s.vehicles[0].model.wheelbase;
  const double cut = l * l / (2.0 * 2.0);
  std::vector<GearStretch> stretches = gear_stretches(tr);
  for (size_t c = 0; c < 2; ++c) {
    EXPECT_LE(arc_length_to_end(tr, stretches[c], changes[c]),
              s.tracker.goal_tolerance * (1.0 + 1e-9))
        << "cusp " << c;
    EXPECT_LE((changes[c] - cusps[c]).norm(), std::hypot(s.tracker.goal_tolerance, cut))
        << "cusp " << c;
  }
  // It drove both gears, and never faster than each allows.
  const VehicleModel model;
  double slowest = 0.0;
  for (const TraceSample& x : samples) {
    EXPECT_GE(x.speed, -model.max_reverse_speed * (1.0 + 1e-6));
    EXPECT_LE(x.speed, model.max_speed * (1.0 + 1e-6));
    slowest = std::min(slowest, x.speed);
  }
  EXPECT_LT(slowest, -0.3);
  // At the goal: the tracker stops within its goal tolerance; after 2 m of straight the
  // heading is within 5 degrees of the goal's.
  const TraceSample& end = samples.back();
  const Pose goal = s.vehicles[0].goal;
  EXPECT_LE(std::hypot(end.x - goal.x, end.y - goal.y), s.tracker.goal_tolerance);
  EXPECT_LE(std::abs(wrap_angle(end.heading - goal.heading)), deg_to_rad(5.0));
  EXPECT_NEAR(end.speed, 0.0, 0.01);
}

}  // namespace
}  // namespace fleetbed
