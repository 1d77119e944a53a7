// Pure pursuit without physics: the steering law, the lookahead, the projection.
#include "fleetbed/track/tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace fleetbed {
namespace {

Trajectory line_trajectory(Vec2 a, Vec2 b, int segments, double dt) {
  Trajectory tr;
  tr.dt = dt;
  for (int k = 0; k <= segments; ++k)
    tr.points.push_back(a + (b - a) * (static_cast<double>(k) / segments));
  return tr;
}

TEST(PurePursuitSteer, HandComputedCases) {
  // delta = atan(2 L sin(alpha) / l_d)
  // alpha = 30 deg, l_d = 2, L = 0.8: 2 * 0.8 * 0.5 / 2 = 0.4 -> atan(0.4) = 0.380506377
  EXPECT_NEAR(pure_pursuit_steer(deg_to_rad(30.0), 2.0, 0.8), 0.3805063771123649, 1e-12);
  // alpha = 90 deg, l_d = 1, L = 1: atan(2) = 1.107148718
  EXPECT_NEAR(pure_pursuit_steer(kPi / 2, 1.0, 1.0), 1.1071487177940904, 1e-12);
  // alpha = -45 deg, l_d = 1.5, L = 2.5: 2 * 2.5 * (-0.70710678) / 1.5 = -2.357022604 ->
  // -1.169549185
  EXPECT_NEAR(pure_pursuit_steer(-kPi / 4, 1.5, 2.5), std::atan(-2.0 * 2.5 * std::sqrt(0.5) / 1.5),
              1e-12);
  EXPECT_NEAR(pure_pursuit_steer(-kPi / 4, 1.5, 2.5), -1.1695491849, 1e-9);
  // Straight ahead: no steering.
  EXPECT_EQ(pure_pursuit_steer(0.0, 1.0, 0.8), 0.0);
  // kappa = 2 sin(alpha) / l_d
  EXPECT_NEAR(pure_pursuit_curvature(deg_to_rad(30.0), 2.0), 0.5, 1e-12);
  EXPECT_EQ(pure_pursuit_curvature(0.3, 0.0), 0.0);
}

TEST(PurePursuitSteer, OnACircleTheArcIsTheCircle) {
  // Rear axle on a circle of radius R, target on the same circle at chord D ahead:
  // alpha = asin(D / (2 R)) and the demanded curvature is exactly 1 / R.
  const double r = 3.0, d = 1.7;
  EXPECT_NEAR(pure_pursuit_curvature(std::asin(d / (2 * r)), d), 1.0 / r, 1e-12);
}

TEST(Lookahead, ClampedBetweenMinAndMax) {
  TrackerParams p;
  p.lookahead = 0.6;
  p.lookahead_max = 2.0;
  p.lookahead_gain = 0.8;
  EXPECT_DOUBLE_EQ(lookahead_distance(0.0, p), 0.6);
  EXPECT_DOUBLE_EQ(lookahead_distance(1.0, p), 0.8);
  EXPECT_DOUBLE_EQ(lookahead_distance(-1.0, p), 0.8);
  EXPECT_DOUBLE_EQ(lookahead_distance(5.0, p), 2.0);
}

TEST(ScheduleSpeed, FeedbackAndClamp) {
  EXPECT_DOUBLE_EQ(schedule_speed(1.0, 5.0, 4.5, 1.0, 1.5), 1.5);  // 1 + 0.5, at the limit
  EXPECT_DOUBLE_EQ(schedule_speed(1.0, 5.0, 4.8, 1.0, 1.5), 1.2);
  EXPECT_DOUBLE_EQ(schedule_speed(0.5, 5.0, 6.0, 1.0, 1.5), 0.0);  // ahead of schedule: wait
  EXPECT_DOUBLE_EQ(schedule_speed(1.0, 5.0, 4.0, 2.0, 9.0), 3.0);
  EXPECT_DOUBLE_EQ(stopping_speed(2.0, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(stopping_speed(-1.0, 1.0), 0.0);
}

TEST(TrackedPath, PointAtArcLengthInterpolatesAndExtends) {
  Trajectory tr;
  tr.points = {{0, 0}, {2, 0}, {2, 2}};
  const TrackedPath path = make_tracked_path(tr, 0.0);
  EXPECT_DOUBLE_EQ(path.length(), 4.0);
  EXPECT_TRUE(point_at_arc_length(path, 1.5).isApprox(Vec2(1.5, 0.0)));
  EXPECT_TRUE(point_at_arc_length(path, 3.25).isApprox(Vec2(2.0, 1.25)));
  EXPECT_TRUE(point_at_arc_length(path, -1.0).isApprox(Vec2(0.0, 0.0)));
  // Past the end it continues along the last segment (up), not the goal heading (0).
  EXPECT_TRUE(point_at_arc_length(path, 5.0).isApprox(Vec2(2.0, 3.0)));
}

TEST(TrackedPath, ScheduleIsLinearInTime) {
  Trajectory tr;
  tr.dt = 2.0;
  tr.points = {{0, 0}, {1, 0}, {4, 0}};
  const TrackedPath path = make_tracked_path(tr, 0.0);
  EXPECT_DOUBLE_EQ(plan_schedule_at(path, 1.0).arc_length, 0.5);
  EXPECT_DOUBLE_EQ(plan_schedule_at(path, 1.0).speed, 0.5);
  EXPECT_DOUBLE_EQ(plan_schedule_at(path, 3.0).arc_length, 2.5);
  EXPECT_DOUBLE_EQ(plan_schedule_at(path, 3.0).speed, 1.5);
  EXPECT_DOUBLE_EQ(plan_schedule_at(path, 9.0).arc_length, 4.0);
  EXPECT_DOUBLE_EQ(plan_schedule_at(path, 9.0).speed, 0.0);
}

TEST(Projection, DoesNotJumpToALaterPassOfASelfCrossingPath) {
  // A figure that comes back through the origin after a long loop: (0,0) -> (10,0) ->
  // (10,10) -> (0,10) -> (0,-5) ... the later pass crosses the first segment at (0, 0).
  Trajectory tr;
  tr.points = {{-1, 0}, {10, 0}, {10, 10}, {0, 10}, {0, -5}};
  const TrackedPath path = make_tracked_path(tr, 0.0);
  // Without a hint window the closest point of (0, 0.01) could be on the last segment;
  // with the hint at the start it stays on the first pass.
  const PathProjection p = project_onto_path(path, {0.0, 0.01}, 0, 3.0);
  EXPECT_EQ(p.segment, 0u);
  EXPECT_NEAR(p.arc_length, 1.0, 1e-12);
  // Later, with the hint on the last segment, the same point projects onto the later pass.
  const PathProjection q = project_onto_path(path, {0.0, 0.01}, 3, 3.0);
  EXPECT_EQ(q.segment, 3u);
  EXPECT_NEAR(q.arc_length, 11.0 + 10.0 + 10.0 + 9.99, 1e-9);
}

TEST(PurePursuit, SteersTowardsAPathToTheLeft) {
  VehicleModel model;
  TrackerParams params;
  const TrackedPath path = make_tracked_path(line_trajectory({0, 1}, {20, 1}, 20, 1.0), 0.0);
  VehicleState state;  // at the origin heading +x, the path 1 m to the left
  const TrackerOutput out = pure_pursuit(path, model, params, state, 0.0, {});
  EXPECT_GT(out.steer_cmd, 0.0);
  EXPECT_NEAR(out.projection.distance, 1.0, 1e-12);
  // Recompute the law by hand from the lookahead point (l_d = l_min at rest, from x = 0).
  const Vec2 target(params.lookahead, 1.0);
  const Vec2 rear(-0.5 * model.wheelbase, 0.0);
  const double alpha = std::atan2(target.y() - rear.y(), target.x() - rear.x());
  const double expected = std::atan(2 * model.wheelbase * std::sin(alpha) / (target - rear).norm());
  EXPECT_NEAR(out.steer_demanded, expected, 1e-12);
  EXPECT_TRUE(out.saturated ==
              (std::abs(std::tan(expected)) / model.wheelbase > model.max_curvature()));
  EXPECT_LE(std::abs(out.steer_cmd), model.max_steer);
}

TEST(PurePursuit, ClampsToTheLockAndFlagsSaturation) {
  VehicleModel model;
  TrackerParams params;
  const TrackedPath path = make_tracked_path(line_trajectory({0, 0}, {0, 20}, 20, 1.0), kPi / 2);
  VehicleState state;  // heading +x while the path goes straight up from beside us
  state.pose = {0.3, 0.0, 0.0};
  const TrackerOutput out = pure_pursuit(path, model, params, state, 0.0, {});
  EXPECT_TRUE(out.saturated);
  EXPECT_DOUBLE_EQ(out.steer_cmd, model.max_steer);
  EXPECT_GT(out.steer_demanded, model.max_steer);
}

TEST(PurePursuit, StopsAndLatchesAtTheGoal) {
  VehicleModel model;
  TrackerParams params;
  const TrackedPath path =
      make_tracked_path(line_trajectory({0, 0}, {5, 0}, 5, 1.0), 0.0, 0.0, model.wheelbase);
  VehicleState state;
  state.pose = {4.9, 0.02, 0.0};
  state.speed = 0.2;
  state.steer = 0.05;
  TrackerMemory near_the_end;  // progress so far: the last segment
  near_the_end.segment = near_the_end.rear_segment = 4;
  // Within the tolerance but still rolling, 0.1 m short: it drives on to the end, braking.
  const TrackerOutput rolling = pure_pursuit(path, model, params, state, 10.0, near_the_end);
  EXPECT_FALSE(rolling.arrived);
  // The schedule after the plan's end: k_s (s_plan - s) = 1 * 0.1, below braking's
  // sqrt(2 * 0.8 * 1 * 0.1) = 0.4.
  EXPECT_NEAR(rolling.speed_cmd, params.speed_gain * 0.1, 1e-12);
  // Its rear axle at its end (L/2 behind the goal): arrived.
  state.pose.x = 5.0;
  const TrackerOutput out = pure_pursuit(path, model, params, state, 10.0, near_the_end);
  EXPECT_TRUE(out.arrived);
  EXPECT_EQ(out.speed_cmd, 0.0);
  EXPECT_EQ(out.steer_cmd, 0.05);
  // Latched: a small drift past the tolerance keeps it stopped.
  state.pose.x = 5.3;
  const TrackerOutput again = pure_pursuit(path, model, params, state, 10.1, out.memory);
  EXPECT_TRUE(again.arrived);
  // Far from the goal the speed is limited by braking distance: sqrt(2 * 0.8 * 1 * 1) at 1 m.
  state.pose = {4.0, 0.0, 0.0};  // the rear axle 1 m short of its end, at 3.6
  params.speed_gain = 5.0;       // the schedule asks for full speed: 1 + 5 * 1 > max_speed
  const TrackerOutput braking =
      pure_pursuit(path, model, params, state, 10.0, TrackerMemory{3, false});
  EXPECT_FALSE(braking.arrived);
  EXPECT_NEAR(braking.speed_cmd,
              std::sqrt(2.0 * params.goal_decel_fraction * model.max_accel * 1.0), 1e-12);
}

TEST(PurePursuit, ProgressIsSearchedOnlyWithinTheWindowAheadOfTheHint) {
  VehicleModel model;
  TrackerParams params;  // projection_window 3 m
  const TrackedPath path = make_tracked_path(line_trajectory({0, 0}, {20, 0}, 20, 1.0), 0.0);
  VehicleState state;
  state.pose = {10.5, 0.0, 0.0};
  EXPECT_NEAR(pure_pursuit(path, model, params, state, 0.0, {}).projection.arc_length, 4.0, 1e-12);
  const TrackerOutput out = pure_pursuit(path, model, params, state, 0.0, TrackerMemory{8, false});
  EXPECT_NEAR(out.projection.arc_length, 10.5, 1e-12);
  EXPECT_EQ(out.memory.segment, 10u);  // the hint moves on with the vehicle
}

// Segments longer than the window (a 200 m trip in 40 waypoints: 4.9 m each, window 3 m):
// the next segment is searched all the same, so progress passes every waypoint. (It did
// not: progress stopped at the end of the first segment and the car drove on past its goal.)
TEST(PurePursuit, ProgressPassesSegmentsLongerThanTheWindow) {
  VehicleModel model;
  TrackerParams params;  // projection_window 3 m
  const TrackedPath path = make_tracked_path(line_trajectory({0, 0}, {200, 0}, 41, 1.0), 0.0);
  ASSERT_GT(path.segments[0].length, params.projection_window);
  TrackerMemory memory;
  VehicleState state;
  for (double x = 0.0; x <= 199.0; x += 0.25) {
    state.pose = {x, 0.1, 0.0};
    const TrackerOutput out = pure_pursuit(path, model, params, state, 0.0, memory);
    ASSERT_NEAR(out.projection.arc_length, x, 1e-9) << x;
    ASSERT_NEAR(out.projection.distance, 0.1, 1e-9) << x;
    memory = out.memory;
  }
  EXPECT_EQ(memory.segment, path.segments.size() - 1);
  // The window still bounds the search beyond the next segment: from segment 0, a point at
  // x = 12 projects onto the end of segment 1 (at 9.76 m), not onto segment 2 beneath it.
  state.pose = {12.0, 0.0, 0.0};
  const TrackerOutput far = pure_pursuit(path, model, params, state, 0.0, {});
  EXPECT_EQ(far.projection.segment, 1u);
  EXPECT_NEAR(far.projection.arc_length, 2 * 200.0 / 41.0, 1e-9);
}

TEST(PurePursuit, SpeedKeepsTheSchedule) {
  VehicleModel model;
  TrackerParams params;
  // 20 m at 1 m/s; at t = 5 the plan is at s = 5, the vehicle at s = 4.7.
  const TrackedPath path = make_tracked_path(line_trajectory({0, 0}, {20, 0}, 20, 1.0), 0.0);
  VehicleState state;
  state.pose = {4.7, 0.0, 0.0};
  const TrackerOutput out = pure_pursuit(path, model, params, state, 5.0, TrackerMemory{4, false});
  EXPECT_NEAR(out.schedule_error, 0.3, 1e-12);
  EXPECT_NEAR(out.speed_cmd, 1.0 + params.speed_gain * 0.3, 1e-12);
}

// The projection and the schedule read the path's segment table (start, delta, 1/|delta|^2,
// length, arc start). Checked against the definitions on the raw waypoints: the closest
// point over every segment the window admits, by brute force, and the schedule by
// interpolating the waypoints' arc lengths in time.
// Arc length at waypoint k of the path (k up to segment_count()).
double arc_at(const TrackedPath& path, std::size_t k) {
  return k < path.segments.size() ? path.segments[k].arc_start : path.length();
}

TEST(Projection, MatchesABruteForceSearchOverTheWindow) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> step(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    Trajectory tr;
    tr.dt = 0.5;
    Vec2 p(0.0, 0.0);
    for (int k = 0; k < 30; ++k) {
      tr.points.push_back(p);
      p += Vec2(0.6 + 0.5 * step(rng), 0.8 * step(rng));
      if (k == 10 || k == 20) tr.points.push_back(tr.points.back());  // a degenerate segment
    }
    const TrackedPath path = make_tracked_path(tr, 0.0);
    ASSERT_EQ(path.segments.size(), tr.points.size() - 1);
    EXPECT_DOUBLE_EQ(path.length(), cumulative_arc_length(tr).back());
    EXPECT_EQ(path.start_point(), tr.points.front());
    EXPECT_EQ(path.end_point, tr.points.back());
    for (int q = 0; q < 20; ++q) {
      const std::size_t hint = static_cast<std::size_t>(q) % (tr.points.size() - 1);
      const Vec2 query = tr.points[hint] + Vec2(2.0 * step(rng), 2.0 * step(rng));
      const double window = 3.0;
      // Brute force: every segment from the hint that starts within the window (and the next
      // one in any case), exact distance.
      double best = std::numeric_limits<double>::infinity();
      std::size_t best_k = hint;
      double best_s = 0.0;
      for (std::size_t k = hint; k + 1 < tr.points.size(); ++k) {
        if (k > hint + 1 && arc_at(path, k) > arc_at(path, hint) + window) break;
        const Vec2 a = tr.points[k], b = tr.points[k + 1];
        const double len = (b - a).norm();
        const double f =
            len > 1e-9 ? std::clamp((query - a).dot(b - a) / (len * len), 0.0, 1.0) : 0.0;
        const double d = (query - (a + f * (b - a))).norm();
        if (d < best - 1e-12) {
          best = d;
          best_k = k;
          best_s = arc_at(path, k) + f * len;
        }
      }
      const PathProjection got = project_onto_path(path, query, hint, window);
      EXPECT_NEAR(got.distance, best, 1e-12);
      EXPECT_NEAR(got.arc_length, best_s, 1e-9);
      EXPECT_EQ(got.segment, best_k);
    }
    for (double t = 0.05; t < 16.0; t += 0.37) {
      const double u = t / tr.dt;
      const std::size_t k = static_cast<std::size_t>(std::floor(u));
      const PlanSchedule got = plan_schedule_at(path, t);
      if (k + 1 >= tr.points.size()) {
        EXPECT_DOUBLE_EQ(got.arc_length, path.length());
        EXPECT_EQ(got.speed, 0.0);
        continue;
      }
      const double len = arc_at(path, k + 1) - arc_at(path, k);
      EXPECT_NEAR(got.arc_length, arc_at(path, k) + (u - static_cast<double>(k)) * len, 1e-12);
      EXPECT_NEAR(got.speed, len / tr.dt, 1e-12);
    }
  }
}

// A sensed heading vector (VehicleState::forward) equal to (cos, sin) of the heading decides
// exactly as the tracker's own; a different one (a rotation in float) steers from it.
TEST(PurePursuit, SensedForwardVectorIsUsedAsGiven) {
  VehicleModel model;
  TrackerParams params;
  Trajectory tr = line_trajectory({0, 0}, {10, 3}, 20, 0.5);
  const TrackedPath path = make_tracked_path(tr, 0.0);
  for (double heading : {-2.0, -0.3, 0.0, 0.4, 1.2, 3.0}) {
    VehicleState state;
    state.pose = {0.3, -0.2, heading};
    state.speed = 0.7;
    const TrackerOutput plain = pure_pursuit(path, model, params, state, 1.3, {});
    VehicleState sensed = state;
    sensed.forward = Vec2(std::cos(heading), std::sin(heading));
    const TrackerOutput same = pure_pursuit(path, model, params, sensed, 1.3, {});
    EXPECT_EQ(plain.steer_cmd, same.steer_cmd);
    EXPECT_EQ(plain.speed_cmd, same.speed_cmd);
    EXPECT_EQ(plain.curvature_demanded, same.curvature_demanded);
    EXPECT_EQ(plain.saturated, same.saturated);
    sensed.forward = Vec2(std::cos(heading + 0.1), std::sin(heading + 0.1));
    EXPECT_NE(pure_pursuit(path, model, params, sensed, 1.3, {}).curvature_demanded,
              plain.curvature_demanded);
  }
}

// The tracker keeps a certificate (TrackerMemory::margin) that spares the projection its
// search while the vehicle stays near where it last searched. Along drives over random
// paths (zigzags with short and degenerate segments, self-crossings, a circle walked around
// twice), every decision taken with the certificates must equal, bit for bit, the one taken
// with a memory whose certificate was dropped (a full search every call), and most calls
// must have used one.
TEST(PurePursuit, CertifiedProjectionDecidesAsTheFullSearch) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  VehicleModel model;
  TrackerParams params;
  long calls = 0, certified = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Trajectory tr;
    tr.dt = 0.4;
    Vec2 p(0.0, 0.0);
    const int kind = trial % 4;
    for (int k = 0; k < 60; ++k) {
      tr.points.push_back(p);
      if (kind == 0) {
        p += Vec2(0.5 + 0.4 * unit(rng), 0.6 * unit(rng));  // zigzag
      } else if (kind == 1) {
        p += Vec2(0.05 + 0.05 * unit(rng), 0.05 * unit(rng));  // dense, centimetre segments
      } else if (kind == 2) {
        const double a = 0.25 * k;  // a circle of radius 2.4 m walked around twice
        p = Vec2(2.4 * std::sin(a), 2.4 - 2.4 * std::cos(a));
      } else {
        p += Vec2(0.7 * std::cos(0.4 * k), 0.7 * std::sin(0.9 * k));  // loops that cross
      }
      if (k % 17 == 5) tr.points.push_back(tr.points.back());  // a degenerate segment
    }
    const TrackedPath path = make_tracked_path(tr, 0.0);
    // A point that drives along the path at 1-3 cm a call with lateral wander and, now and
    // then, a jump (a collision shove).
    TrackerMemory kept;
    VehicleState state;
    state.pose = {tr.points[0].x(), tr.points[0].y(), 0.0};
    state.speed = 0.8;
    double s = 0.0;
    Vec2 wander(0.0, 0.0);
    for (int call = 0; call < 3000 && s < path.length(); ++call) {
      s += 0.02 + 0.01 * unit(rng);
      wander = (0.98 * wander + 0.01 * Vec2(unit(rng), unit(rng))).eval();
      Vec2 q = point_at_arc_length(path, s) + wander;
      if (call % 400 == 399) q += Vec2(1.5 * unit(rng), 1.5 * unit(rng));
      state.pose.x = q.x();
      state.pose.y = q.y();
      state.pose.heading = 0.3 * unit(rng);
      const double t = 0.01 * call;
      TrackerMemory searched = kept;
      searched.margin = -1.0;  // the same memory without its certificate
      const TrackerOutput with = pure_pursuit(path, model, params, state, t, kept);
      const TrackerOutput without = pure_pursuit(path, model, params, state, t, searched);
      ++calls;
      if (kept.margin > 0.0 && with.memory.anchor == kept.anchor) ++certified;
      ASSERT_EQ(with.projection.segment, without.projection.segment) << trial << " " << call;
      ASSERT_EQ(with.projection.distance, without.projection.distance) << trial << " " << call;
      ASSERT_EQ(with.projection.arc_length, without.projection.arc_length) << trial << " " << call;
      ASSERT_EQ(with.projection.point, without.projection.point) << trial << " " << call;
      ASSERT_EQ(with.steer_cmd, without.steer_cmd) << trial << " " << call;
      ASSERT_EQ(with.speed_cmd, without.speed_cmd) << trial << " " << call;
      ASSERT_EQ(with.curvature_demanded, without.curvature_demanded) << trial << " " << call;
      ASSERT_EQ(with.memory.segment, without.memory.segment) << trial << " " << call;
      ASSERT_EQ(with.arrived, without.arrived) << trial << " " << call;
      kept = with.memory;
    }
  }
  EXPECT_GT(calls, 40000);
  EXPECT_GT(certified, calls / 2) << certified << " of " << calls << " calls certified";
}

// A certificate holds only near its anchor: a point moved past half the margin is searched
// for again (here it is closer to another segment of the window by then).
TEST(PurePursuit, CertificateLapsesAwayFromItsAnchor) {
  VehicleModel model;
  TrackerParams params;
  params.projection_window = 5.0;  // both legs in the window
  // An L: (0,0) -> (4,0) -> (4,4); a point near the first leg, then one near the second.
  Trajectory tr;
  tr.dt = 1.0;
  tr.points = {{0, 0}, {4, 0}, {4, 4}};
  const TrackedPath path = make_tracked_path(tr, 0.0);
  VehicleState state;
  state.pose = {1.0, 0.5, 0.0};
  const TrackerOutput first = pure_pursuit(path, model, params, state, 0.0, {});
  EXPECT_EQ(first.projection.segment, 0u);
  // Hand-computed: distance 0.5 to the first leg. The second (x = 4) is 3.0 m away, but the
  // midpoint test skipped it, so its bound is |p - m| - |delta| / 2 = sqrt(3^2 + 1.5^2) - 2;
  // the margin is that less 0.5 (and the 1e-9 m kept for rounding), below the true 2.5.
  EXPECT_NEAR(first.memory.margin, std::sqrt(11.25) - 2.0 - 0.5 - 1e-9, 1e-12);
  EXPECT_LT(first.memory.margin, 2.5);
  EXPECT_EQ(first.memory.anchor, Vec2(1.0, 0.5));
  state.pose = {3.9, 3.0, 0.0};  // 3.5 m from the anchor, closer to the second leg
  const TrackerOutput second = pure_pursuit(path, model, params, state, 1.0, first.memory);
  EXPECT_EQ(second.projection.segment, 1u);
  EXPECT_NEAR(second.projection.distance, 0.1, 1e-12);
}

}  // namespace
}  // namespace fleetbed
