// Pure pursuit in reverse and at cusps, without physics (docs/execution.md, "Reverse and
// cusps"): the steering law behind the car, the signed speed, the stop and gear change.
#include "fleetbed/track/tracker.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fleetbed {
namespace {

Trajectory line(Vec2 a, Vec2 b, int segments, double dt, Gear gear) {
  Trajectory tr;
  tr.dt = dt;
  for (int k = 0; k <= segments; ++k)
    tr.points.push_back(a + (b - a) * (static_cast<double>(k) / segments));
  if (gear == Gear::reverse) tr.gears.assign(static_cast<size_t>(segments), gear);
  return tr;
}

// 5 m east forward, then 5 m back west in reverse: one cusp at (5, 0).
Trajectory there_and_back() {
  Trajectory tr;
  tr.dt = 1.0;
  for (int k = 0; k <= 5; ++k) tr.points.emplace_back(k, 0.0);
  for (int k = 4; k >= 0; --k) tr.points.emplace_back(k, 0.0);
  tr.gears.assign(5, Gear::forward);
  tr.gears.resize(10, Gear::reverse);
  return tr;
}

TEST(TrackedPath, OneStretchWithoutReverseAndOnePerGearWithCusps) {
  const TrackedPath forward = make_tracked_path(line({0, 0}, {4, 0}, 4, 1.0, Gear::forward), 0);
  ASSERT_EQ(forward.stretches.size(), 1u);
  EXPECT_EQ(forward.stretches[0].end_segment, 4u);
  EXPECT_EQ(forward.stretches[0].end_arc, forward.total_length);
  const TrackedPath cusp = make_tracked_path(there_and_back(), 0.0);
  ASSERT_EQ(cusp.stretches.size(), 2u);
  EXPECT_EQ(cusp.stretches[0].end_segment, 5u);
  EXPECT_EQ(cusp.stretches[0].end_arc, 5.0);
  EXPECT_EQ(cusp.stretches[0].end_point, Vec2(5, 0));
  EXPECT_EQ(cusp.stretches[0].end_direction, Vec2(1, 0));  // travel east, past the cusp
  EXPECT_EQ(cusp.stretches[1].first_segment, 5u);
  EXPECT_EQ(cusp.stretches[1].gear, Gear::reverse);
  EXPECT_EQ(cusp.stretches[1].end_direction, Vec2(-1, 0));  // travel west, past the goal
}

TEST(PurePursuitReverse, SteersTheRearAxleArcThroughAPointBehind) {
  VehicleModel model;
  TrackerParams params;
  // Backing west along y = 1, the car at the origin facing east: the path is on its left.
  const TrackedPath path =
      make_tracked_path(line({0, 1}, {-20, 1}, 20, 1.0, Gear::reverse), 0.0, 0.0, model.wheelbase);
  VehicleState state;
  const TrackerOutput out = pure_pursuit(path, model, params, state, 0.5, {});
  // The rear-axle path, facing east: y = 1 from x = -0.4 to -20.4. The rear axle (-0.4, 0)
  // projects onto (-0.4, 1) at arc 0; at rest l_d = l_min = 0.6 along it, westwards:
  // (-1, 1). From the rear axle d = (-0.6, 1), so kappa = 2 (f x d) / |d|^2 = 2 / 1.36 and
  // delta = atan(L kappa), to the left.
  EXPECT_NEAR(out.rear_projection.point.x(), -0.4, 1e-12);
  EXPECT_NEAR(out.lookahead_point.x(), -1.0, 1e-12);
  EXPECT_NEAR(out.lookahead_point.y(), 1.0, 1e-12);
  EXPECT_NEAR(out.curvature_demanded, 2.0 / 1.36, 1e-12);
  EXPECT_NEAR(out.steer_demanded, std::atan(model.wheelbase * 2.0 / 1.36), 1e-12);
  // Schedule: s_plan(0.5) = 0.5 at 1 m/s, so 1 + 1 * (0.5 - 0) = 1.5 m/s, held to the
  // reverse limit, backwards.
  EXPECT_EQ(out.speed_cmd, -model.max_reverse_speed);
}

TEST(PurePursuitReverse, AKinematicBicycleBackingOnItConvergesToThePath) {
  // Closed loop with the bicycle's kinematics in reverse (x' = u cos th, y' = u sin th at the
  // rear axle, th' = u tan(delta) / L, u < 0): from 0.5 m beside the path the steering sign
  // must bring the car onto it; the wrong sign would drive it away.
  VehicleModel model;
  TrackerParams params;
  const double dt = 0.01;
  const Trajectory tr = line({0, 0.5}, {-30, 0.5}, 60, 1.0, Gear::reverse);
  const TrackedPath path = make_tracked_path(tr, 0.0, 0.0, model.wheelbase);
  VehicleState state;
  TrackerMemory memory;
  Vec2 rear(-0.5 * model.wheelbase, 0.0);
  double heading = 0.0;
  double worst_late = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double t = i * dt;
    state.pose = {rear.x() + 0.5 * model.wheelbase * std::cos(heading),
                  rear.y() + 0.5 * model.wheelbase * std::sin(heading), heading};
    const TrackerOutput out = pure_pursuit(path, model, params, state, t, memory);
    memory = out.memory;
    ASSERT_LE(out.speed_cmd, 0.0);
    state.steer = out.steer_cmd;
    state.speed = out.speed_cmd;  // an ideal drive
    rear += dt * state.speed * Vec2(std::cos(heading), std::sin(heading));
    heading += dt * state.speed * std::tan(state.steer) / model.wheelbase;
    if (t > 10.0) worst_late = std::max(worst_late, out.projection.distance);
  }
  EXPECT_LT(worst_late, 0.05);
  EXPECT_LT(state.pose.x, -5.0);  // it did back along the path
}

TEST(PurePursuitReverse, StopsAtTheCuspThenChangesGear) {
  VehicleModel model;
  TrackerParams params;
  // Facing east throughout: the rear-axle path runs from -0.4 to 4.6 and back.
  const TrackedPath path = make_tracked_path(there_and_back(), 0.0, 0.0, model.wheelbase);
  const double cusp = 5.0 - 0.5 * model.wheelbase;
  EXPECT_EQ(path.stretches[0].rear_end_point, Vec2(cusp, 0.0));
  EXPECT_EQ(path.rear_segments[5].start, Vec2(cusp, 0.0));
  VehicleState state;
  // Before the cusp the lookahead point stays on this stretch: 0.5 m left of it for the
  // rear axle (at 4.1), l_d shrinks to 0.5 and the point is the cusp.
  state.pose = {4.5, 0.0, 0.0};
  state.speed = 0.5;
  TrackerMemory memory;
  memory.segment = memory.rear_segment = 4;
  const TrackerOutput before = pure_pursuit(path, model, params, state, 4.5, memory);
  EXPECT_NEAR(before.lookahead, 0.5, 1e-12);
  EXPECT_NEAR(before.lookahead_point.x(), cusp, 1e-12);
  EXPECT_GT(before.speed_cmd, 0.0);
  EXPECT_EQ(before.memory.stretch, 0u);
  // At rest short of the cusp: still the forward stretch.
  state.pose = {3.0, 0.0, 0.0};
  state.speed = 0.0;
  const TrackerOutput resting = pure_pursuit(path, model, params, state, 3.5, memory);
  EXPECT_EQ(resting.memory.stretch, 0u);
  EXPECT_GT(resting.speed_cmd, 0.0);
  // Within the goal tolerance of the cusp, still rolling: braking for it (eq. PP-4 with
  // 0.1 m left: sqrt(2 * 0.8 * 1 * 0.1)), same stretch.
  state.pose = {4.9, 0.02, 0.0};
  state.speed = 0.3;
  const TrackerOutput braking = pure_pursuit(path, model, params, state, 5.0, before.memory);
  EXPECT_EQ(braking.memory.stretch, 0u);
  EXPECT_NEAR(braking.speed_cmd, std::sqrt(2.0 * params.goal_decel_fraction * 0.1), 1e-12);
  EXPECT_FALSE(braking.arrived);
  // Rolling on past it (the rear axle projects onto the cusp): nothing left to drive,
  // speed 0, still the same stretch.
  state.pose.x = 5.1;
  state.speed = 0.1;
  const TrackerOutput still = pure_pursuit(path, model, params, state, 5.1, braking.memory);
  EXPECT_EQ(still.speed_cmd, 0.0);
  EXPECT_EQ(still.memory.stretch, 0u);
  // Stopped: the next stretch, in reverse, at once.
  state.speed = 0.0;
  const TrackerOutput reversing = pure_pursuit(path, model, params, state, 6.0, still.memory);
  EXPECT_EQ(reversing.memory.stretch, 1u);
  EXPECT_LT(reversing.speed_cmd, 0.0);
  EXPECT_LT(reversing.lookahead_point.x(), 5.0);
  EXPECT_GE(reversing.projection.segment, 5u);
  EXPECT_FALSE(reversing.arrived);
  // At the goal, the end of the last stretch, it stops for good.
  state.pose = {0.0, 0.0, 0.0};
  state.speed = -0.2;
  TrackerMemory last = reversing.memory;
  last.segment = last.rear_segment = 9;
  const TrackerOutput goal = pure_pursuit(path, model, params, state, 11.0, last);
  EXPECT_TRUE(goal.arrived);
  EXPECT_EQ(goal.speed_cmd, 0.0);
}

}  // namespace
}  // namespace fleetbed
