// Collision-rate requirements on every generator at 4 vehicles (docs/batch.md,
// "Collision-rate tests"): at most 2 % of runs with a collision, decided by the 95 % Wilson
// interval; where the default planner misses the requirement, a KnownFailure_ test that
// passes while it misses it and fails, asking to be promoted, once it no longer does.
#include "batch/collision_rate.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace fleetbed::sim {
namespace {

// Requirements on every generator at 4 vehicles (the generators' default). Issue 13 asks
// for >= 98 % success at 4 vehicles on random, terminal, antipodal and intersection; a run
// with a collision is not a success, so that requires at most 2 % of runs with a
// collision, whatever else success comes to ask. A collision-free planner promises 0 %;
// no finite batch shows 0 %, but 0 collisions in 190 runs put the 95 % Wilson upper bound
// at 3.84 / (190 + 3.84) = 0.0198, below 2 %. The verdict is decided by the interval:
// met when its upper bound is at most 2 %, missed when its lower bound is above, and
// otherwise undecided (more runs needed), which fails the requirement tests as well.
constexpr double kCollisionRateRequired = 0.02;
constexpr long kRequirementRuns = 190;  // 0 collisions decide "met" from 189 runs on
constexpr long kKnownFailureRuns = 80;  // shows today's shortfall (9/80 each, lower bound 0.060)

enum class Verdict { met, missed, undecided };

Verdict judge(const Proportion& collisions) {
  if (collisions.upper <= kCollisionRateRequired) return Verdict::met;
  if (collisions.lower > kCollisionRateRequired) return Verdict::missed;
  return Verdict::undecided;
}

std::string describe(const Proportion& p) {
  char buf[120];
  std::snprintf(buf, sizeof buf, "%ld/%ld runs with a collision, 95%% Wilson [%.3f, %.3f]", p.count,
                p.runs, p.lower, p.upper);
  return buf;
}

/// The requirement on `kind`: decided as met.
void expect_requirement_met(const std::string& kind) {
  const Proportion c = collision_rate(kind, 4, PlannerChoice::chomp, "", nullptr, kRequirementRuns);
  EXPECT_EQ(judge(c), Verdict::met)
      << kind << ", 4 vehicles, default planner: " << describe(c)
      << "; required: at most 2 % of runs with a collision (upper bound <= 0.02)";
}

/// A known failure on `kind`: passes while the default planner is decided to miss the
/// requirement, and fails, asking for promotion, once it no longer clearly misses it.
void expect_known_failure(const std::string& kind, const std::string& test_name) {
  const Proportion c =
      collision_rate(kind, 4, PlannerChoice::chomp, "", nullptr, kKnownFailureRuns);
  const Verdict v = judge(c);
  EXPECT_EQ(v, Verdict::missed)
      << kind << ", 4 vehicles, default planner: " << describe(c) << ". "
      << (v == Verdict::met
              ? "The planner now MEETS the requirement (at most 2 % of runs with a collision): "
                "promote " +
                    test_name + " to a requirement test (expect_requirement_met, " +
                    std::to_string(kRequirementRuns) + " runs) and update docs/batch.md."
              : "The planner no longer clearly misses the requirement: rerun with more seeds "
                "(kRequirementRuns); when it meets it, promote " +
                    test_name + " to a requirement test and update docs/batch.md.");
}

// The verdict itself, on intervals computed by hand: 0/190 has upper bound 0.0198 (met),
// 9/80 lower bound 0.060 (missed), 3/60 [0.017, 0.137] and 0/180 [0, 0.0209] (undecided).
TEST(CollisionRateRequirement, VerdictIsDecidedByTheWilsonInterval) {
  EXPECT_EQ(judge(wilson_interval(0, 190)), Verdict::met);
  EXPECT_EQ(judge(wilson_interval(9, 80)), Verdict::missed);
  EXPECT_EQ(judge(wilson_interval(3, 60)), Verdict::undecided);
  EXPECT_EQ(judge(wilson_interval(0, 180)), Verdict::undecided);
}

TEST(CollisionRateRequirement, Antipodal4_AtMostTwoPercentOfRunsCollide) {
  expect_requirement_met("antipodal");
}

TEST(CollisionRateRequirement, Intersection4_AtMostTwoPercentOfRunsCollide) {
  expect_requirement_met("intersection");
}

TEST(CollisionRateRequirement, KnownFailure_RandomYard4_AtMostTwoPercentOfRunsCollide) {
  expect_known_failure("random", "KnownFailure_RandomYard4_AtMostTwoPercentOfRunsCollide");
}

TEST(CollisionRateRequirement, KnownFailure_Terminal4_AtMostTwoPercentOfRunsCollide) {
  expect_known_failure("terminal", "KnownFailure_Terminal4_AtMostTwoPercentOfRunsCollide");
}

}  // namespace
}  // namespace fleetbed::sim
