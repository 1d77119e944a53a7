// Collision-rate tests: seeded batches, small enough for CI, asserting on Wilson bounds
// (never on a lucky point estimate) and printing the figures.
//  - the straight baseline collides in nearly every antipodal run;
//  - CHOMP's `default` preset does far better on the same scenarios;
//  - the `unit` and `obstacle` interference methods compared on a denser antipodal ring.
// The requirement tests on every generator are in generator_collision_rate_test.cpp.
#include "batch/collision_rate.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace fleetbed::sim {
namespace {

TEST(CollisionRate, StraightBaselineCollidesInNearlyEveryAntipodalRun) {
  const Proportion straight = collision_rate("antipodal", 4, PlannerChoice::straight, "");
  EXPECT_GT(straight.lower, 0.8);
}

TEST(CollisionRate, ChompDefaultDoesFarBetterOnTheSameAntipodalScenarios) {
  const Proportion straight = collision_rate("antipodal", 4, PlannerChoice::straight, "");
  Proportion success;
  const Proportion chomp = collision_rate("antipodal", 4, PlannerChoice::chomp, "", &success);
  EXPECT_LT(chomp.upper, straight.lower);
  EXPECT_LT(chomp.upper, 0.1);    // measured 0/60, [0.000, 0.060]: at most one collision passes
  EXPECT_GT(success.lower, 0.9);  // measured 60/60, [0.940, 1.000]
}

TEST(CollisionRate, InterferenceMethodsComparedOnADenseAntipodalRing) {
  // Twelve vehicles on one ring: every pair meets near the centre at about the same time.
  const Proportion straight = collision_rate("antipodal", 12, PlannerChoice::straight, "");
  const Proportion obstacle = collision_rate("antipodal", 12, PlannerChoice::chomp, "obstacle");
  const Proportion unit = collision_rate("antipodal", 12, PlannerChoice::chomp, "unit");
  // Both methods must beat the baseline clearly.
  EXPECT_LT(obstacle.upper, straight.lower);
  EXPECT_LT(unit.upper, straight.lower);
  // Which one is better is a measured fact, not a requirement: printed, and recorded in
  // docs/batch.md. The intervals tell whether the difference is significant.
  const bool separated = unit.upper < obstacle.lower || obstacle.upper < unit.lower;
  std::printf("unit vs obstacle: %s (%s)\n",
              unit.rate < obstacle.rate ? "unit collides less" : "obstacle collides less or equal",
              separated ? "the 95% intervals do not overlap" : "the 95% intervals overlap");
}

}  // namespace
}  // namespace fleetbed::sim
