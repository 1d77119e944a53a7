// The search planner's curvature ramps (plan/search_ramp.h) against hand-computed figures:
// the ramp length of a car's steering rate; a straight meeting an arc smoothed into a linear
// ramp of curvature that never exceeds the arc's, with its ends, its chord lengths and its
// final direction kept; a cusp kept where it was; no ramp, no change.
#include "plan/search_ramp.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fleetbed::search {
namespace {

constexpr double kSpacing = 0.05;  // m between samples
// Bounds that hold whatever the ramp does: point bodies, no curvature or speed limit.
const RampBounds kFree{0.0, 1e9, 1e9, 0.05};

// Samples every kSpacing m from the origin along +x for `straight` m, then on a circle of
// radius `radius` (left, centre above) for `arc` m, in `gear`.
Samples straight_then_arc(double straight, double radius, double arc, Gear gear = Gear::forward) {
  Samples s;
  const double total = straight + arc;
  for (int k = 0; k * kSpacing <= total + 1e-9; ++k) {
    const double d = k * kSpacing;
    Pose p{d, 0.0, 0.0};
    if (d > straight) {
      const double a = (d - straight) / radius;
      p = {straight + radius * std::sin(a), radius * (1.0 - std::cos(a)), a};
    }
    s.poses.push_back(p);
    s.gears.push_back(gear);
  }
  return s;
}

// Menger curvature of samples k - 1, k, k + 1 (1/m, signed, positive left).
double menger(const Samples& s, std::size_t k) {
  const Vec2 a = s.poses[k - 1].position(), b = s.poses[k].position(),
             c = s.poses[k + 1].position();
  const Vec2 u = b - a, v = c - b, w = c - a;
  return 2.0 * (u.x() * v.y() - u.y() * v.x()) / (u.norm() * v.norm() * w.norm());
}

double direction(const Samples& s, std::size_t k) {  // of the chord from sample k to k + 1
  const Vec2 d = s.poses[k + 1].position() - s.poses[k].position();
  return std::atan2(d.y(), d.x());
}

TEST(SearchRamp, TheRampIsTheDistanceTheSteeringTakesToTurnFromOneArcToTheOpposite) {
  VehicleModel m;  // wheelbase 1 m, 30 deg/s: the CL-CBS car
  m.wheelbase = 1.0;
  m.max_steer_rate = kPi / 6.0;
  // Arcs of the rear axle at 6 m: atan(1 / 6) = 0.165149 rad of steering each way, 0.330297
  // rad in all, 0.630822 s at 30 deg/s, 1.009315 m at 1.6 m/s.
  EXPECT_NEAR(curvature_ramp_length(m, 1.6, 1.0 / 6.0), 1.009315, 1e-6);
  EXPECT_NEAR(curvature_ramp_length(m, 1.6, -1.0 / 6.0), 1.009315, 1e-6);
  EXPECT_EQ(curvature_ramp_length(m, 0.0, 1.0 / 6.0), 0.0);
  m.max_steer_rate = 0.0;
  EXPECT_EQ(curvature_ramp_length(m, 1.6, 1.0 / 6.0), 0.0);
}

TEST(SearchRamp, AStraightMeetingAnArcTurnsItsCurvatureLinearlyOverTheRamp) {
  const double radius = 4.0, ramp = 1.0;
  const Samples s = straight_then_arc(5.0, radius, 5.0);
  const Samples r = *ramp_curvature(s, ramp, 0.0, 5.0 / radius, kFree);
  ASSERT_EQ(r.poses.size(), s.poses.size());
  const std::size_t n = s.poses.size();
  // The ends where they were, each chord as long, the last one as it was.
  EXPECT_EQ(r.poses.front().position(), s.poses.front().position());
  EXPECT_EQ(r.poses.back().position(), s.poses.back().position());
  for (std::size_t k = 0; k + 1 < n; ++k)
    EXPECT_NEAR((r.poses[k + 1].position() - r.poses[k].position()).norm(),
                (s.poses[k + 1].position() - s.poses[k].position()).norm(), 1e-4);
  // The ramp moves the path inwards by kappa ramp^2 / 24 = 0.0104 m: the end's gap, at most
  // twice that, spread by 3u^2 - 2u^3 over the stretch's 10 m turns the last chord by about
  // 6 gap kSpacing / 10^2 = 6.3e-6 rad and bends the path by at most 6 gap / 10^2 1/m.
  const double kappa = 1.0 / radius;
  const double gap = 2.0 * kappa * ramp * ramp / 24.0;
  EXPECT_NEAR(direction(r, n - 2), direction(s, n - 2), 6.0 * gap * kSpacing / 100.0);
  // The junction is sample 100. Half a ramp before it the path is straight, half a ramp after
  // it on the arc, at it halfway: a ramp of 1 / radius over `ramp` m, so no two samples differ
  // by more than kSpacing / (radius ramp), and nowhere tighter than the arc but for the
  // spread's bend.
  EXPECT_NEAR(menger(r, 100 - 12), 0.0, 0.02 * kappa);
  EXPECT_NEAR(menger(r, 100), 0.5 * kappa, 0.03 * kappa);
  EXPECT_NEAR(menger(r, 100 + 12), kappa, 0.02 * kappa);
  for (std::size_t k = 1; k + 1 < n; ++k) EXPECT_LE(menger(r, k), kappa + 6.0 * gap / 100.0) << k;
  for (std::size_t k = 1; k + 2 < n; ++k)
    EXPECT_LE(std::abs(menger(r, k + 1) - menger(r, k)), kappa * kSpacing / ramp * 1.05) << k;
  for (std::size_t k = 0; k < n; ++k)
    EXPECT_LE((r.poses[k].position() - s.poses[k].position()).norm(), gap) << k;
  // Before the ramps the curvature jumps at the junction (what this is for).
  EXPECT_GT(std::abs(menger(s, 101) - menger(s, 100)), 0.4 * kappa);
}

TEST(SearchRamp, ARampThatBendsAnArcAtTheLockPastItIsRefused) {
  // The end's spread bends the arc of the test above by about 1e-3 1/m.
  const Samples s = straight_then_arc(5.0, 4.0, 5.0);
  EXPECT_FALSE(ramp_curvature(s, 1.0, 0.0, 5.0 / 4.0, RampBounds{0.0, 0.25, 1e9, 0.05}));
  EXPECT_TRUE(ramp_curvature(s, 1.0, 0.0, 5.0 / 4.0, RampBounds{0.0, 0.25 + 2e-3, 1e9, 0.05}));
}

TEST(SearchRamp, ACuspStaysWhereItWasAndEachGearIsRampedOnItsOwn) {
  // Forward 3 m along +x, then back the way it came on an arc.
  Samples s = straight_then_arc(3.0, 1.0, 0.0);
  const std::size_t cusp = s.poses.size() - 1;
  for (int k = 1; k <= 40; ++k) {
    const double a = k * kSpacing / 4.0;  // reverse on a circle of radius 4 below the path
    s.poses.push_back({3.0 - 4.0 * std::sin(a), -4.0 * (1.0 - std::cos(a)), a});
    s.gears.push_back(Gear::reverse);
  }
  const Samples r = *ramp_curvature(s, 1.0, 0.0, 40 * kSpacing / 4.0, kFree);
  EXPECT_EQ(r.poses[cusp].position(), s.poses[cusp].position());
  EXPECT_EQ(r.poses.back().position(), s.poses.back().position());
  // The straight stays straight up to the cusp: nothing of the arc after it leaks in.
  for (std::size_t k = 0; k <= cusp; ++k) EXPECT_NEAR(r.poses[k].y, 0.0, 1e-12) << k;
  for (std::size_t k = cusp + 1; k + 1 < s.poses.size(); ++k)
    EXPECT_LE(std::abs(menger(r, k)), 0.25 * (1 + 1e-3)) << k;
}

TEST(SearchRamp, NoRampLeavesTheSamplesAsTheyWere) {
  const Samples s = straight_then_arc(2.0, 3.0, 2.0);
  const Samples r = *ramp_curvature(s, 0.0, 0.0, 2.0 / 3.0, kFree);
  for (std::size_t k = 0; k < s.poses.size(); ++k) {
    EXPECT_EQ(r.poses[k].position(), s.poses[k].position());
    EXPECT_EQ(r.poses[k].heading, s.poses[k].heading);
  }
}

}  // namespace
}  // namespace fleetbed::search
