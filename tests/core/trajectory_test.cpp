// Trajectory queries: the curvature at the two ends against the planned headings.
#include "fleetbed/core/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fleetbed {
namespace {

// Waits one step at the start, leaves to (1, 1), and arrives at (3, 0) one step early.
Trajectory waiting_at_both_ends() {
  return {"v", 1.0, {{0, 0}, {0, 0}, {1, 1}, {2, 1}, {3, 0}, {3, 0}}, std::nullopt};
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
  const Trajectory tr{"v", 1.0, {{2, 2}, {2, 2}, {2, 2}}, std::nullopt};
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

}  // namespace
}  // namespace fleetbed
