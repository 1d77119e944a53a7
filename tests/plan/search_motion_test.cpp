// The search planner's speed profiles (plan/search_motion.h) against closed forms: the
// distance of a ramp, a cruise and a creep; a straight stretch's trapezoid; a stretch too
// short to brake in; a cusp's dwell; a piece shorter than a sample; the end put on the goal.
#include "plan/search_motion.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fleetbed::search {
namespace {

constexpr double kDt = 0.02;

// Largest |v_(k+1) - v_k| / dt over the samples' mean speeds, at rest before and after
// (those two over dt / 2).
double max_accel(const Pose& from, const Samples& s) {
  std::vector<double> v{0.0};
  Vec2 previous = from.position();
  for (std::size_t i = 0; i < s.poses.size(); ++i) {
    v.push_back(gear_sign(s.gears[i]) * (s.poses[i].position() - previous).norm() / kDt);
    previous = s.poses[i].position();
  }
  v.push_back(0.0);
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < v.size(); ++k) {
    const double span = k == 0 || k + 2 == v.size() ? 0.5 * kDt : kDt;
    worst = std::max(worst, std::abs(v[k + 1] - v[k]) / span);
  }
  return worst;
}

TEST(SearchMotion, RampsCruisesAndCreepsCoverTheirClosedFormDistances) {
  // From rest to 1.2 m/s over 50 samples (1 s): 0.6 m; j samples in: 1.2 (j dt)^2 / 2.
  const Motion up{0.0, Gear::forward, 0, 50, 0.0, 1.2, false};
  EXPECT_NEAR(motion_distance(up, 50, kDt), 0.6, 1e-12);
  EXPECT_NEAR(motion_distance(up, 10, kDt), 0.5 * 1.2 * 0.2 * 0.2, 1e-12);
  EXPECT_EQ(motion_samples(up), 50);
  EXPECT_TRUE(ends_moving(up));
  const Motion down{0.0, Gear::forward, 0, 50, 1.2, 0.0, false};
  EXPECT_NEAR(motion_distance(down, 50, kDt), 0.6, 1e-12);
  EXPECT_FALSE(ends_moving(down));
  const Motion cruise{0.0, Gear::forward, 0, 10, 1.2, 1.2, false};
  EXPECT_NEAR(motion_distance(cruise, 10, kDt), 1.2 * 0.2, 1e-12);
  // A creep: up to 0.5 m/s in 25 samples and down in 25: 0.5 * 0.5 m, 50 samples, at rest.
  const Motion creep{0.0, Gear::reverse, 3, 25, 0.0, 0.5, true};
  EXPECT_EQ(motion_samples(creep), 50);
  EXPECT_NEAR(motion_distance(creep, 50, kDt), 0.25, 1e-12);
  EXPECT_NEAR(motion_distance(creep, 25, kDt), 0.125, 1e-12);
  EXPECT_FALSE(ends_moving(creep));
  Samples s;
  append_motion({0, 0, 0}, Gear::forward, creep, kDt, s);
  ASSERT_EQ(s.poses.size(), 53u);  // three standing, then fifty reversing
  EXPECT_EQ(s.gears[2], Gear::forward);
  EXPECT_EQ(s.gears[3], Gear::reverse);
  EXPECT_NEAR(s.poses.back().x, -0.25, 1e-12);
  EXPECT_LE(max_accel({0, 0, 0}, s), 0.5 / 0.5 * (1 + 1e-9));  // 0.5 m/s in 0.5 s
}

ShotProfile profile(double v0 = 0.0) {
  ShotProfile p;
  p.forward_speed = 1.2;
  p.reverse_speed = 0.6;
  p.accel = 0.5;
  p.v0 = v0;
  p.dwell = 10;
  return p;
}

TEST(SearchMotion, AStraightStretchIsATrapezoidFromRestToRest) {
  // 10 m at 1.2 m/s and 0.5 m/s^2: 2.4 s up over 1.44 m, 7.12 m / 1.2, 2.4 s down.
  const auto s = sample_curve({0, 0, 0}, Gear::forward, {{0.0, 10.0}}, profile(), kDt);
  ASSERT_TRUE(s);
  const double duration = 2.4 + 7.12 / 1.2 + 2.4;
  EXPECT_EQ(s->poses.size(), static_cast<std::size_t>(std::ceil(duration / kDt - 1e-9)));
  EXPECT_EQ(s->poses.back().x, 10.0);
  EXPECT_NEAR(s->poses[0].x, 0.5 * 0.5 * kDt * kDt, 1e-15);
  EXPECT_NEAR(s->poses[99].x, 0.5 * 0.5 * 2.0 * 2.0, 1e-12);  // 2 s in, still speeding up
  EXPECT_LE(max_accel({0, 0, 0}, *s), 0.5 * (1 + 1e-9));
  // Too short for the full speed: a triangle to sqrt(0.5 * 1) m/s over 1 m.
  const auto short_one = sample_curve({0, 0, 0}, Gear::forward, {{0.0, 1.0}}, profile(), kDt);
  ASSERT_TRUE(short_one);
  EXPECT_EQ(short_one->poses.size(),
            static_cast<std::size_t>(std::ceil(2.0 * std::sqrt(0.5) / 0.5 / kDt - 1e-9)));
  EXPECT_LE(max_accel({0, 0, 0}, *short_one), 0.5 * (1 + 1e-9));
}

TEST(SearchMotion, AStretchTooShortToBrakeFromCruiseIsRefused) {
  // From 1.2 m/s the car needs 1.44 m to stop at 0.5 m/s^2.
  EXPECT_FALSE(sample_curve({0, 0, 0}, Gear::forward, {{0.0, 1.4}}, profile(1.2), kDt));
  const auto enough = sample_curve({0, 0, 0}, Gear::forward, {{0.0, 1.5}}, profile(1.2), kDt);
  ASSERT_TRUE(enough);
  // It goes on from cruise: the first sample moves 1.2 dt less at most 0.5 dt^2 / 2.
  EXPECT_NEAR(enough->poses[0].x, 1.2 * kDt, 0.5 * 0.5 * kDt * kDt);
  EXPECT_EQ(enough->poses.back().x, 1.5);
  // Nor can it reverse at once from cruise forward.
  EXPECT_FALSE(sample_curve({0, 0, 0}, Gear::forward, {{0.0, -3.0}}, profile(1.2), kDt));
}

TEST(SearchMotion, ACuspStandsItsDwellBetweenTwoStretchesEachFromRestToRest) {
  const auto s = sample_curve({0, 0, 0}, Gear::forward, {{0.0, 2.0}, {0.0, -1.0}}, profile(), kDt);
  ASSERT_TRUE(s);
  std::size_t cusp = 0;
  while (s->gears[cusp] == Gear::forward) ++cusp;
  // The forward stretch ends at x = 2, then ten samples stand there before reversing.
  EXPECT_EQ(s->poses[cusp - 11].x, 2.0);
  for (std::size_t i = cusp - 10; i < cusp; ++i) EXPECT_EQ(s->poses[i].x, 2.0);
  EXPECT_EQ(s->poses.back().x, 1.0);
  EXPECT_LE(max_accel({0, 0, 0}, *s), 0.5 * (1 + 1e-9));
}

TEST(SearchMotion, APieceShorterThanASampleFallsBetweenSamples) {
  // An arc of 2 m and one of 3e-5 m on the same circle: sampled as one 2.00003 m stretch.
  const double kappa = 0.5;
  const auto two =
      sample_curve({0, 0, 0}, Gear::forward, {{kappa, 2.0}, {kappa, 3e-5}}, profile(), kDt);
  const auto one = sample_curve({0, 0, 0}, Gear::forward, {{kappa, 2.0 + 3e-5}}, profile(), kDt);
  ASSERT_TRUE(two && one);
  ASSERT_EQ(two->poses.size(), one->poses.size());
  for (std::size_t i = 0; i < one->poses.size(); ++i)
    EXPECT_LT((two->poses[i].position() - one->poses[i].position()).norm(), 1e-12) << i;
  // The last chord, braking to rest, on the circle: its tangent arc from the end heading has
  // the circle's curvature.
  const Pose end = one->poses.back();
  const Vec2 before = one->poses[one->poses.size() - 2].position();
  EXPECT_NEAR((end.position() - before).norm(), 0.5 * 0.5 * kDt * kDt, 1e-12);
  EXPECT_NEAR(std::abs(tangent_arc_curvature(end.position(), end.heading + kPi, before)), kappa,
              1e-6 * kappa);
}

TEST(SearchMotion, TheEndGoesOnTheGoalWithoutBendingTheLastChord) {
  auto s = sample_curve({0, 0, 0}, Gear::forward, {{0.0, 3.0}}, profile(), kDt);
  ASSERT_TRUE(s);
  const Pose goal{3.0, 5e-7, 0.0};  // half a micrometre off the curve's end
  EXPECT_FALSE(end_exactly_at(*s, {0, 0, 0}, goal, 1e-7));
  ASSERT_TRUE(end_exactly_at(*s, {0, 0, 0}, goal, 1e-6));
  EXPECT_EQ(s->poses.back().position(), goal.position());
  // Every chord turns by the gap over the length, 5e-7 / 3 rad, the last one too.
  for (std::size_t i = 1; i < s->poses.size(); ++i) {
    const Vec2 d = s->poses[i].position() - s->poses[i - 1].position();
    if (d.norm() > 0.0) {
      EXPECT_NEAR(std::atan2(d.y(), d.x()), 5e-7 / 3.0, 1e-9) << i;
    }
  }
}

TEST(SearchMotion, OnAnArcTheSamplesAreTheBicyclesBodyAsTheCheckerPutsIt) {
  // An agv (wheelbase 0.8) on an arc of the centre's radius 1.5 faces asin(0.4 / 1.5) into
  // the turn from the centre's tangent, forward and in reverse; a straight has no slip.
  const double wheelbase = 0.8, kappa = 1.0 / 1.5, slip = std::asin(0.4 / 1.5);
  for (Gear gear : {Gear::forward, Gear::reverse}) {
    const Motion arc{kappa, gear, 2, 10, 0.0, 1.0, false};
    Samples path, body;
    append_motion({0, 0, 0}, gear, arc, kDt, path);
    append_motion({0, 0, 0}, gear, arc, kDt, body, wheelbase);
    ASSERT_EQ(path.poses.size(), body.poses.size());
    for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(body.poses[i].heading, 0.0);  // the dwell
    for (std::size_t i = 2; i < body.poses.size(); ++i) {
      EXPECT_EQ(body.poses[i].position(), path.poses[i].position());
      EXPECT_NEAR(wrap_angle(path.poses[i].heading - body.poses[i].heading), slip, 1e-12);
    }
  }
  ShotProfile p = profile();
  p.wheelbase = wheelbase;
  p.dwell = 3;
  p.start_slip = slip;  // standing where an arc ended: a cusp's dwell keeps that body
  p.dwell_first = true;
  const auto s = sample_curve({0, 0, 0}, Gear::forward, {{0.0, -2.0}}, p, kDt);
  ASSERT_TRUE(s);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s->poses[std::size_t(i)].heading, -slip, 1e-15);
  EXPECT_NEAR(s->poses[3].heading, 0.0, 1e-15);
}

}  // namespace
}  // namespace fleetbed::search
