// Requirements of the default planner on every generator at 4 vehicles (docs/batch.md,
// "Collision-rate tests"): at least 98 % of runs succeed, and so at most 2 % collide,
// decided by the 95 % Wilson interval; where the default planner misses a requirement, a
// KnownFailure_ test that passes while it misses it and fails, asking to be promoted, once
// it no longer does.
#include "batch/collision_rate.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace fleetbed::sim {
namespace {

// Issue 13 asks for >= 98 % success at 4 vehicles on random, terminal, antipodal and
// intersection. A run with a collision is not a success, so that requires at most 2 % of
// runs with a collision, whatever else success comes to ask; both are rates of bad runs
// held to 2 %. A planner that never fails promises 0 %; no finite batch shows 0 %, but 0
// bad runs in 190 put the 95 % Wilson upper bound at 3.84 / (190 + 3.84) = 0.0198, below
// 2 %. The verdict is decided by the interval: met when its upper bound is at most 2 %,
// missed when its lower bound is above, and otherwise undecided (more runs needed), which
// fails the requirement tests as well.
constexpr double kBadRunRateAllowed = 0.02;
constexpr long kRequirementRuns = 190;  // 0 bad runs decide "met" from 189 runs on
constexpr long kKnownFailureRuns = 80;  // shows today's shortfall on success (docs/batch.md)
// Intersections collide in about 1 % of runs: one collision in 190 leaves the verdict
// undecided ([0.001, 0.029]); 450 runs decide it while at most 3 collide (upper bound 0.0194).
constexpr long kIntersectionRuns = 450;

enum class Verdict { met, missed, undecided };

Verdict judge(const Proportion& bad) {
  if (bad.upper <= kBadRunRateAllowed) return Verdict::met;
  if (bad.lower > kBadRunRateAllowed) return Verdict::missed;
  return Verdict::undecided;
}

std::string describe(const Proportion& p, const char* what) {
  char buf[120];
  std::snprintf(buf, sizeof buf, "%ld/%ld runs %s, 95%% Wilson [%.3f, %.3f]", p.count, p.runs, what,
                p.lower, p.upper);
  return buf;
}

/// The runs that did not succeed, as a proportion with its interval.
Proportion failed_runs(const Proportion& success) {
  return wilson_interval(success.runs - success.count, success.runs);
}

/// The collision requirement on `kind` over `runs` runs: decided as met.
void expect_collisions_met(const std::string& kind, long runs = kRequirementRuns) {
  const Proportion c = collision_rate(kind, 4, std::nullopt, "", nullptr, runs);
  EXPECT_EQ(judge(c), Verdict::met)
      << kind << ", 4 vehicles, default planner: " << describe(c, "with a collision")
      << "; required: at most 2 % of runs with a collision (upper bound <= 0.02)";
}

/// A known failure of the success requirement on `kind`: passes while the default planner
/// is decided to miss it, and fails, asking for promotion, once it no longer clearly does.
void expect_success_known_failure(const std::string& kind, const std::string& test_name) {
  Proportion success;
  collision_rate(kind, 4, std::nullopt, "", &success, kKnownFailureRuns);
  const Proportion failed = failed_runs(success);
  const Verdict v = judge(failed);
  EXPECT_EQ(v, Verdict::missed)
      << kind << ", 4 vehicles, default planner: " << describe(failed, "failed") << ". "
      << (v == Verdict::met
              ? "The planner now MEETS the requirement (at least 98 % of runs succeed): "
                "promote " +
                    test_name + " to a requirement test (" + std::to_string(kRequirementRuns) +
                    " runs) and update docs/batch.md."
              : "The planner no longer clearly misses the requirement: rerun with more seeds; "
                "when it meets it, promote " +
                    test_name + " to a requirement test and update docs/batch.md.");
}

// The verdict itself, on intervals computed by hand: 0/190 has upper bound 0.0198 (met),
// 9/80 lower bound 0.060 (missed), 3/60 [0.017, 0.137] and 0/180 [0, 0.0209] (undecided).
TEST(CollisionRateRequirement, VerdictIsDecidedByTheWilsonInterval) {
  EXPECT_EQ(judge(wilson_interval(0, 190)), Verdict::met);
  EXPECT_EQ(judge(wilson_interval(9, 80)), Verdict::missed);
  EXPECT_EQ(judge(wilson_interval(3, 60)), Verdict::undecided);
  EXPECT_EQ(judge(wilson_interval(0, 180)), Verdict::undecided);
  // 180 successes of 190 are 10 failed runs: [0.029, 0.095], missed.
  EXPECT_EQ(judge(failed_runs(wilson_interval(180, 190))), Verdict::missed);
}

TEST(CollisionRateRequirement, Antipodal4_AtMostTwoPercentOfRunsCollide) {
  expect_collisions_met("antipodal");
}

TEST(CollisionRateRequirement, Intersection4_AtMostTwoPercentOfRunsCollide) {
  expect_collisions_met("intersection", kIntersectionRuns);
}

TEST(CollisionRateRequirement, KnownFailure_RandomYard4_AtLeast98PercentSucceed) {
  expect_success_known_failure("random", "KnownFailure_RandomYard4_AtLeast98PercentSucceed");
}

TEST(CollisionRateRequirement, KnownFailure_Terminal4_AtLeast98PercentSucceed) {
  expect_success_known_failure("terminal", "KnownFailure_Terminal4_AtLeast98PercentSucceed");
}

}  // namespace
}  // namespace fleetbed::sim
