// Trajectory queries: the curvature at the two ends against the planned headings.
#include "fleetbed/core/trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace fleetbed {
namespace {

// Waits one step at the start, leaves to (1, 1), and arrives at (3, 0) one step early.
Trajectory waiting_at_both_ends() {
  return {"v", 1.0, {{0, 0}, {0, 0}, {1, 1}, {2, 1}, {3, 0}, {3, 0}}, std::nullopt, {}};
}

TEST(Trajectory, EndCurvaturesUseTheFirstAndLastWaypointThatMoved) {
  const Trajectory tr = waiting_at_both_ends();
  const EndCurvatures c = end_curvatures(tr, 0.0, 0.0);
  // Start heading +x, first distinct waypoint (1, 1): 2 sin 45 / sqrt 2 = 1, a left turn.
  EXPECT_NEAR(c.start, 1.0, 1e-12);
  // Into (3, 0) along +x from (2, 1): the circle about (3, 1) of radius 1, driven
  // counter-clockwise (a left turn).
  EXPECT_NEAR(c.goal, 1.0, 1e-12);
  // Arriving along -y instead: the chord (1, -1) lies 45 deg left of -y, so the arc leaves
  // (2, 1) along +x and turns right into -y, the circle about (2, 0) of radius 1.
  EXPECT_NEAR(end_curvatures(tr, 0.0, -0.5 * kPi).goal, -1.0, 1e-12);
  // Along the chords themselves there is nothing to turn.
  EXPECT_NEAR(end_curvatures(tr, 0.25 * kPi, -0.25 * kPi).start, 0.0, 1e-12);
  EXPECT_NEAR(end_curvatures(tr, 0.25 * kPi, -0.25 * kPi).goal, 0.0, 1e-12);
}

TEST(Trajectory, EndCurvaturesOfAVehicleThatNeverMoves) {
  const Trajectory tr{"v", 1.0, {{2, 2}, {2, 2}, {2, 2}}, std::nullopt, {}};
  const EndCurvatures c = end_curvatures(tr, 1.0, 2.0);
  EXPECT_EQ(c.start, 0.0);
  EXPECT_EQ(c.goal, 0.0);
}

TEST(Trajectory, WaypointCurvaturesHaveEndsOnlyWithPlannedHeadings) {
  Trajectory tr = waiting_at_both_ends();
  const std::vector<double> positions_only = waypoint_curvatures(tr);
  EXPECT_EQ(positions_only.front(), 0.0);
  EXPECT_EQ(positions_only.back(), 0.0);
  tr.end_headings = EndHeadings{0.5 * kPi, 0.0};
  const std::vector<double> headed = waypoint_curvatures(tr);
  ASSERT_EQ(headed.size(), positions_only.size());
  // Facing +y, (1, 1) lies 45 deg to the right: kappa -1.
  EXPECT_NEAR(headed.front(), -1.0, 1e-12);
  EXPECT_NEAR(headed.back(), 1.0, 1e-12);
  for (size_t k = 1; k + 1 < headed.size(); ++k)
    EXPECT_EQ(headed[k], positions_only[k]) << "waypoint " << k;
  EXPECT_NEAR(headed[2], menger_curvature({0, 0}, {1, 1}, {2, 1}), 1e-15);
}

// Forward 2 m east, then 2 m back west on the same line: one cusp at (2, 0), where the car
// faces east all along.
Trajectory there_and_back() {
  Trajectory tr{"v", 1.0, {{0, 0}, {1, 0}, {2, 0}, {1, 0}, {0, 0}}, std::nullopt, {}};
  tr.gears = {Gear::forward, Gear::forward, Gear::reverse, Gear::reverse};
  return tr;
}

TEST(Trajectory, GearStretchesSplitAtCusps) {
  const Trajectory tr = there_and_back();
  const std::vector<GearStretch> s = gear_stretches(tr);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].first, 0u);
  EXPECT_EQ(s[0].last, 2u);
  EXPECT_EQ(s[0].gear, Gear::forward);
  EXPECT_EQ(s[1].first, 2u);
  EXPECT_EQ(s[1].last, 4u);
  EXPECT_EQ(s[1].gear, Gear::reverse);
  EXPECT_TRUE(is_cusp(tr, 2));
  EXPECT_FALSE(is_cusp(tr, 1));
  EXPECT_FALSE(is_cusp(tr, 3));
  Trajectory forward = tr;
  forward.gears.clear();
  ASSERT_EQ(gear_stretches(forward).size(), 1u);
  EXPECT_EQ(gear_stretches(forward)[0].last, 4u);
}

TEST(Trajectory, HeadingsFaceAwayFromTheMotionInReverse) {
  const Trajectory tr = there_and_back();
  const std::vector<double> h = waypoint_headings(tr, 0.0, 0.0);
  // East on the way out, still east backing west, and east at the cusp (the unfolded chord).
  for (double x : h) EXPECT_NEAR(x, 0.0, 1e-15);
  // Folded forward-only, the same points turn the car round.
  Trajectory forward = tr;
  forward.gears.clear();
  EXPECT_NEAR(std::abs(waypoint_headings(forward, 0.0, 0.0)[3]), kPi, 1e-15);
}

// A car whose rear axle drives a circle of radius r about the origin, anticlockwise, its
// body centre lead = L / 2 ahead: poses at n equal turns of `step` from heading 0.
Trajectory car_on_a_circle(double r, double lead, int n, double step, std::vector<double>* h) {
  Trajectory tr;
  for (int k = 0; k <= n; ++k) {
    const double heading = k * step;  // the rear axle at (r sin, -r cos) faces along it
    const Vec2 rear(r * std::sin(heading), -r * std::cos(heading));
    tr.points.push_back(rear + lead * Vec2(std::cos(heading), std::sin(heading)));
    h->push_back(heading);
  }
  return tr;
}

TEST(Trajectory, CarHeadingsAreTheBicyclesNotTheCentresTangent) {
  const double r = 1.3, wheelbase = 0.8;
  std::vector<double> truth;
  const Trajectory tr = car_on_a_circle(r, 0.5 * wheelbase, 12, 0.1, &truth);
  const std::vector<double> h = waypoint_headings(tr, truth.front(), truth.back(), wheelbase);
  // The centre runs the circle of radius hypot(r, L / 2) and moves atan(L / (2 r)) off the
  // body's heading, which the chord alone would report.
  const std::vector<double> chord = waypoint_headings(tr, truth.front(), truth.back());
  for (std::size_t k = 1; k + 1 < tr.points.size(); ++k) {
    EXPECT_NEAR(h[k], truth[k], 1e-12) << k;
    EXPECT_NEAR(chord[k] - truth[k], std::atan(0.5 * wheelbase / r), 1e-12) << k;
  }
  // Backed round the same circle the other way, the body faces as it did at each point.
  Trajectory back = tr;
  std::reverse(back.points.begin(), back.points.end());
  back.gears.assign(back.points.size() - 1, Gear::reverse);
  const std::vector<double> hb = waypoint_headings(back, truth.back(), truth.front(), wheelbase);
  for (std::size_t k = 1; k + 1 < back.points.size(); ++k)
    EXPECT_NEAR(hb[k], truth[truth.size() - 1 - k], 1e-12) << k;
  // A straight has no slip; the slip of a centre circle of radius R is asin(L / (2 R)).
  EXPECT_EQ(bicycle_slip(0.0, wheelbase), 0.0);
  EXPECT_NEAR(bicycle_slip(-1.0 / std::hypot(r, 0.4), wheelbase), -std::atan(0.4 / r), 1e-15);
  EXPECT_EQ(bicycle_slip(0.7, 0.0), 0.0);
}

TEST(Trajectory, CurvatureOfACuspIsThatOfThePathUnfoldedThere) {
  // Straight back along the way in: no curvature anywhere, the ends included.
  Trajectory tr = there_and_back();
  tr.end_headings = EndHeadings{0.0, 0.0};
  for (double c : waypoint_curvatures(tr)) EXPECT_NEAR(c, 0.0, 1e-15);
  // Backing out slightly to the left of the way in: the heading turns by atan(0.1) at the
  // cusp. Unfolded, the next point is (3, -0.1): Menger of (1, 0), (2, 0), (3, -0.1) is
  // 2 (-0.1) / (1 sqrt(1.01) sqrt(4.01)), about -0.1; the folded corner (1, 0), (2, 0),
  // (1, 0.1) would read 2 (0.1) / (1 sqrt(1.01) 0.1), about 2.
  Trajectory corner{"v", 1.0, {{0, 0}, {1, 0}, {2, 0}, {1, 0.1}, {0, 0.2}}, std::nullopt, {}};
  corner.gears = {Gear::forward, Gear::forward, Gear::reverse, Gear::reverse};
  EXPECT_NEAR(unfolded_next(corner, 2).x(), 3.0, 1e-15);
  EXPECT_NEAR(unfolded_next(corner, 2).y(), -0.1, 1e-15);
  const double unfolded = -0.2 / (std::sqrt(1.01) * std::sqrt(4.01));
  EXPECT_NEAR(interior_curvature(corner, 2), unfolded, 1e-12);
  EXPECT_NEAR(waypoint_curvatures(corner)[2], unfolded, 1e-12);
  // Inside the reverse stretch the Menger curvature of the points as they are: collinear.
  EXPECT_NEAR(waypoint_curvatures(corner)[3], 0.0, 1e-12);
  // Waiting at the cusp first does not hide the turn: the cusp is measured from the last
  // waypoint before the wait.
  Trajectory waiting{
      "v", 1.0, {{0, 0}, {1, 0}, {2, 0}, {2, 0}, {1, 0.1}, {0, 0.2}}, std::nullopt, {}};
  waiting.gears = {Gear::forward, Gear::forward, Gear::forward, Gear::reverse, Gear::reverse};
  ASSERT_TRUE(is_cusp(waiting, 3));
  EXPECT_NEAR(interior_curvature(waiting, 3), unfolded, 1e-12);
}

TEST(Trajectory, EndCurvaturesOfReverseEndsLeaveAndArriveBackwards) {
  // Backing out of the start facing east, towards (-1, 1): the arc leaves along west
  // (heading + pi). Tangent to west at the origin through (-1, 1): radius 1, turning right
  // for the motion (curvature -1).
  Trajectory tr{"v", 1.0, {{0, 0}, {-1, 1}, {-2, 2}}, std::nullopt, {}};
  tr.gears = {Gear::reverse, Gear::reverse};
  const EndCurvatures c = end_curvatures(tr, 0.0, 0.0);
  EXPECT_NEAR(c.start, -1.0, 1e-12);
  // Arriving backwards at (-2, 2) facing east: along west, from (-1, 1): the same circle
  // turned, curvature +1 for the motion.
  EXPECT_NEAR(c.goal, 1.0, 1e-12);
  // Driven forward the same points lie behind the start: the arc is held at its 90 deg
  // bound 2 / d = sqrt 2 (tangent_arc_curvature), tighter than the reverse arc.
  Trajectory forward = tr;
  forward.gears.clear();
  EXPECT_NEAR(end_curvatures(forward, 0.0, 0.0).start, std::sqrt(2.0), 1e-12);
}

}  // namespace
}  // namespace fleetbed
