// The rear-axle path and the tracker closed with a kinematic bicycle, without physics
// (docs/execution.md, "Tracker"): steady circles in both gears, a straight stop and an arc
// into the goal, forward and in reverse.
#include "fleetbed/track/tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace fleetbed {
namespace {

// A trajectory of the centre at `points` arc lengths s(t_k) of a curve c(s), t_k = k dt.
Trajectory sampled(double dt, double duration, const std::function<Vec2(double)>& curve,
                   const std::function<double(double)>& s_of_t, Gear gear = Gear::forward) {
  Trajectory tr;
  tr.dt = dt;
  const int n = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k <= n; ++k) tr.points.push_back(curve(s_of_t(k * dt)));
  if (gear == Gear::reverse) tr.gears.assign(tr.points.size() - 1, gear);
  return tr;
}

// Rest to rest over `length` m: up at a to v, held, down at a (a trapezoid); s(t).
std::function<double(double)> trapezoid(double length, double v, double a) {
  const double ramp = v / a, ramp_s = 0.5 * v * ramp;
  const double hold = (length - 2.0 * ramp_s) / v;
  return [=](double t) {
    if (t <= 0.0) return 0.0;
    if (t < ramp) return 0.5 * a * t * t;
    if (t < ramp + hold) return ramp_s + v * (t - ramp);
    const double d = std::min(t - ramp - hold, ramp);
    return std::min(length, ramp_s + v * hold + v * d - 0.5 * a * d * d);
  };
}

double trapezoid_duration(double length, double v, double a) { return length / v + v / a; }

// The tracker closed with the kinematic bicycle (rear axle r along the heading at u,
// heading' = u tan(delta) / L) with the model's steering-rate and acceleration limits, from
// the pose (centre, heading) for `seconds` at 100 Hz. Returns the last decision; `worst`
// gets the largest cross-track error after `settle` s.
struct Loop {
  TrackerOutput last;
  double worst_after_settle = 0.0;
  double speed = 0.0;
  double heading = 0.0;
  Vec2 centre = Vec2::Zero();
};

Loop drive(const TrackedPath& path, const VehicleModel& model, const TrackerParams& params,
           Vec2 centre, double heading, double seconds, double settle) {
  const double dt = 0.01, L = model.wheelbase;
  Vec2 rear = centre - 0.5 * L * Vec2(std::cos(heading), std::sin(heading));
  VehicleState state;
  TrackerMemory memory;
  Loop loop;
  for (int i = 0; i * dt < seconds; ++i) {
    const double t = i * dt;
    state.pose = {rear.x() + 0.5 * L * std::cos(heading), rear.y() + 0.5 * L * std::sin(heading),
                  heading};
    loop.last = pure_pursuit(path, model, params, state, t, memory);
    memory = loop.last.memory;
    if (t >= settle)
      loop.worst_after_settle = std::max(loop.worst_after_settle, loop.last.projection.distance);
    const double rate = model.max_steer_rate * dt;
    state.steer += std::clamp(loop.last.steer_cmd - state.steer, -rate, rate);
    const double accel = model.max_accel * dt;
    state.speed += std::clamp(loop.last.speed_cmd - state.speed, -accel, accel);
    rear += dt * state.speed * Vec2(std::cos(heading), std::sin(heading));
    heading += dt * state.speed * std::tan(state.steer) / L;
  }
  loop.speed = state.speed;
  loop.heading = heading;
  loop.centre = rear + 0.5 * L * Vec2(std::cos(heading), std::sin(heading));
  return loop;
}

TEST(RearAxlePath, OnACircleItSettlesOnTheBicyclesConcentricCircle) {
  // Centre on a circle of radius R about the origin: a bicycle's rear axle, L/2 behind it
  // along the heading and moving along it, rides on radius sqrt(R^2 - L^2/4). Forward it
  // is pulled from the start (heading along the centre's tangent there), in reverse from
  // the end; both settle within a wheelbase or two and keep to it within the 5 mm step.
  const double r = 1.5, L = 0.8, dt = 0.05, v = 0.5;
  const auto circle = [r](double s) { return Vec2(r * std::cos(s / r), r * std::sin(s / r)); };
  const double expected = std::sqrt(r * r - 0.25 * L * L);
  for (Gear gear : {Gear::forward, Gear::reverse}) {
    const Trajectory tr = sampled(
        dt, 20.0, circle, [v](double t) { return v * t; }, gear);
    const double sign = gear_sign(gear);
    const double start = sign * kPi / 2, goal = start + 10.0 / r;
    const TrackedPath path = make_tracked_path(tr, start, goal, L);
    ASSERT_EQ(path.rear_segments.size(), path.segments.size());
    for (std::size_t k = 0; k < path.rear_segments.size(); ++k) {
      const PathSegment& g = path.rear_segments[k];
      // Settled: more than 2 m from the end the stretch was pulled from.
      const double from_seed = gear == Gear::forward ? g.arc_start : 10.0 - g.arc_start;
      if (from_seed < 2.0) continue;
      EXPECT_NEAR(g.start.norm(), expected, 0.005) << k;
      // L/2 from the centre at the same time, and the centre L/2 ahead along its motion.
      EXPECT_NEAR((tr.points[k] - g.start).norm(), 0.5 * L, 1e-9);
    }
    // The seeded end: L/2 behind the centre along the heading given.
    const Vec2 seeded = gear == Gear::forward ? path.rear_segments.front().start
                                              : path.stretches.back().rear_end_point;
    const Vec2 centre = gear == Gear::forward ? tr.points.front() : tr.points.back();
    const double h = gear == Gear::forward ? start : goal;
    EXPECT_NEAR((centre - 0.5 * L * Vec2(std::cos(h), std::sin(h)) - seeded).norm(), 0.0, 1e-12);
  }
}

TEST(RearAxlePath, WithoutAWheelbaseItIsTheCentresPath) {
  const Trajectory tr = sampled(
      1.0, 5.0, [](double s) { return Vec2(s, 1.0); }, [](double t) { return t; });
  const TrackedPath path = make_tracked_path(tr, 0.0);
  for (std::size_t k = 0; k < path.segments.size(); ++k) {
    EXPECT_EQ(path.rear_segments[k].start, path.segments[k].start);
    EXPECT_EQ(path.rear_segments[k].delta, path.segments[k].delta);
  }
  EXPECT_EQ(path.stretches[0].rear_end_point, Vec2(5.0, 1.0));
}

// A car on a circle it can drive (rear axle radius 1.2 R_min, above the lock's R_min),
// started as the bicycle rides it, in both gears: the cross-track error of its centre goes
// to zero; in steady state it is below the rear path's 5 mm integration step.
TEST(TrackerLoop, OnACircleTheCrossTrackErrorVanishes) {
  VehicleModel model;
  TrackerParams params;
  const double L = model.wheelbase, rear_r = 1.2 * model.min_turning_radius();
  const double r = std::hypot(rear_r, 0.5 * L);  // the centre's radius
  const double beta = std::atan2(0.5 * L, rear_r);
  const auto circle = [r](double s) { return Vec2(r * std::cos(s / r), r * std::sin(s / r)); };
  for (Gear gear : {Gear::forward, Gear::reverse}) {
    const double sign = gear_sign(gear), v = 0.5;
    const Trajectory tr = sampled(
        0.02, 30.0, circle, [v](double t) { return v * t; }, gear);
    const double start = sign * kPi / 2, goal = start + 15.0 / r;
    const TrackedPath path = make_tracked_path(tr, start, goal, L);
    // The bicycle on the circle faces beta off the centre's tangent, turned so that its rear
    // axle lies on the rear circle (behind the centre forward, ahead of it in reverse).
    const Loop loop = drive(path, model, params, Vec2(r, 0.0), start - sign * beta, 25.0, 8.0);
    EXPECT_LT(loop.worst_after_settle, 0.005) << (gear == Gear::forward ? "forward" : "reverse");
    EXPECT_FALSE(loop.last.saturated);
    // The steering that rides the rear circle: tan(delta) = L / rear_r.
    EXPECT_NEAR(std::abs(std::tan(loop.last.steer_cmd)), L / rear_r, 0.02);
  }
}

TEST(TrackerLoop, AStraightApproachStopsAtTheGoal) {
  VehicleModel model;
  TrackerParams params;
  const double length = 8.0, v = 1.0, a = 0.5;
  const double duration = trapezoid_duration(length, v, a);
  const Trajectory tr = sampled(
      0.05, duration, [](double s) { return Vec2(s, 2.0); }, trapezoid(length, v, a));
  const TrackedPath path = make_tracked_path(tr, 0.0, 0.0, model.wheelbase);
  const Loop loop = drive(path, model, params, Vec2(0.0, 2.0), 0.0, duration + 10.0, 0.0);
  EXPECT_TRUE(loop.last.arrived);
  EXPECT_LT(std::abs(loop.speed), kCuspStopSpeed);
  EXPECT_LT((loop.centre - Vec2(length, 2.0)).norm(), params.goal_tolerance);
  EXPECT_NEAR(loop.centre.y(), 2.0, 1e-9);   // on the line throughout
  EXPECT_LT(loop.worst_after_settle, 1e-3);  // (past its end by a last braking step at most)
}

// 3 m straight, then a quarter circle of the search planner's radius (rear axle on
// 1.15 R_min) into the goal, rest to rest: the car ends within goal_tolerance of the goal in
// the plane, at rest, in both gears, and never further than 0.1 m off its path.
TEST(TrackerLoop, AStretchEndingInAnArcEndsAtItsEnd) {
  VehicleModel model;
  TrackerParams params;
  const double L = model.wheelbase, rear_r = 1.15 * model.min_turning_radius();
  const double r = std::hypot(rear_r, 0.5 * L);
  const double straight = 3.0, arc = 0.5 * kPi * r, length = straight + arc;
  const auto curve = [=](double s) {
    if (s <= straight) return Vec2(s, 0.0);
    const double phi = (s - straight) / r;  // left turn about (straight, r)
    return Vec2(straight + r * std::sin(phi), r - r * std::cos(phi));
  };
  const Vec2 goal = curve(length);
  for (Gear gear : {Gear::forward, Gear::reverse}) {
    const double sign = gear_sign(gear);
    const double v = gear == Gear::forward ? 1.0 : 0.6, a = 0.5;
    const double duration = trapezoid_duration(length, v, a);
    const Trajectory tr = sampled(0.05, duration, curve, trapezoid(length, v, a), gear);
    const double start = sign > 0 ? 0.0 : kPi, end = start + kPi / 2;
    const TrackedPath path = make_tracked_path(tr, start, end, L);
    const Loop loop = drive(path, model, params, Vec2(0.0, 0.0), start, duration + 15.0, 0.0);
    const char* name = gear == Gear::forward ? "forward" : "reverse";
    EXPECT_TRUE(loop.last.arrived) << name;
    EXPECT_LT(std::abs(loop.speed), kCuspStopSpeed) << name;
    EXPECT_LT((loop.centre - goal).norm(), params.goal_tolerance) << name;
    EXPECT_LT(loop.worst_after_settle, 0.1) << name;
  }
}

TEST(PurePursuit, TheLookaheadShrinksTowardsTheStretchsEndDownToItsFloor) {
  VehicleModel model;
  TrackerParams params;  // l_min 0.6 m
  const Trajectory tr = sampled(
      1.0, 10.0, [](double s) { return Vec2(s, 0.0); }, [](double t) { return t; });
  const TrackedPath path = make_tracked_path(tr, 0.0, 0.0, model.wheelbase);
  // The rear-axle path is the line from -L/2 to 10 - L/2.
  EXPECT_NEAR(path.stretches[0].rear_end_point.x(), 10.0 - 0.5 * model.wheelbase, 1e-12);
  VehicleState state;
  TrackerMemory memory;
  memory.segment = memory.rear_segment = 9;
  // Rear axle 0.3 m before its end: l_d = 0.3, the point is the end itself.
  state.pose = {9.7, 0.1, 0.0};
  TrackerOutput out = pure_pursuit(path, model, params, state, 9.0, memory);
  EXPECT_NEAR(out.lookahead, 0.3, 1e-12);
  EXPECT_NEAR(out.lookahead_point.x(), 10.0 - 0.5 * model.wheelbase, 1e-12);
  // 0.05 m before it: the floor, a quarter of l_min, past the end along the line.
  state.pose = {9.95, 0.1, 0.0};
  state.speed = 0.2;  // still rolling: not arrived yet
  out = pure_pursuit(path, model, params, state, 9.0, memory);
  EXPECT_NEAR(out.lookahead, kLookaheadFloorFraction * params.lookahead, 1e-12);
  EXPECT_NEAR(out.lookahead_point.x(), 9.55 + 0.15, 1e-12);
}

}  // namespace
}  // namespace fleetbed
