// Collision-rate tests: seeded batches, small enough for CI, asserting on Wilson bounds
// (never on a lucky point estimate) and printing the figures.
//  - the straight baseline collides in nearly every antipodal run;
//  - CHOMP's `default` preset does far better on the same scenarios;
//  - the `unit` and `obstacle` interference methods compared on a denser antipodal ring;
//  - the requirement on every generator at 4 vehicles (docs/batch.md, "Collision-rate
//    requirements"): at most 2 % of runs with a collision, decided by the Wilson interval;
//    where the default planner falls short, a KnownFailure_ test that fails once it meets
//    the requirement.
#include "fleetbed/scenario/generators.h"
#include "fleetbed/scenario/scenario_loader.h"
#include "fleetbed/sim/batch.h"
#include "fleetbed/sim/statistics.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace fleetbed::sim {
namespace {

constexpr long kRuns = 60;
constexpr std::uint64_t kSeed = 20260;

/// A generator batch of `runs` runs of `kind` with `vehicles` vehicles, optionally with
/// another interference method, run with two threads.
Proportion collision_rate(const std::string& kind, int vehicles, PlannerChoice planner,
                          const std::string& interference, Proportion* success = nullptr,
                          long runs = kRuns) {
  BatchSpec spec;
  spec.count = runs;
  spec.planner = planner;
  spec.manifest = {{"kind", kind}, {"vehicles", vehicles}, {"interference", interference}};
  spec.make_run = [=](long index) {
    GeneratorRequest request;
    request.kind = kind;
    request.vehicles = vehicles;
    request.seed = kSeed + static_cast<std::uint64_t>(index);
    GeneratorResult g = generate_scenario(request);
    RunInput input;
    input.seed = request.seed;
    if (g.ok() && !interference.empty()) parse_enum(interference, g.scenario->planner.interference);
    input.scenario_id = g.ok() ? g.scenario->name : kind;
    input.scenario = std::move(g.scenario);
    input.error = g.error;
    return input;
  };
  BatchOptions options;
  options.jobs = 2;
  options.progress = false;
  const std::string name = kind + std::to_string(vehicles) + "-" + enum_name(planner) + "-" +
                           (interference.empty() ? "preset" : interference);
  // The process id keeps test cases that CTest runs in parallel apart.
  options.out_dir = (std::filesystem::path(FLEETBED_BINARY_DIR) / "test-output" / "collision-rate" /
                     std::to_string(::getpid()) / name)
                        .string();
  std::filesystem::remove_all(options.out_dir);
  const BatchOutcome outcome = run_batch(spec, options);
  std::filesystem::remove_all(options.out_dir);
  EXPECT_EQ(outcome.summary["executed_runs"].get<long>(), runs) << name;
  auto proportion = [](const nlohmann::json& p) {
    Proportion out;
    out.count = p["count"];
    out.runs = p["runs"];
    out.rate = p["rate"];
    out.lower = p["wilson95"][0];
    out.upper = p["wilson95"][1];
    return out;
  };
  const Proportion collisions = proportion(outcome.summary["collision"]);
  if (success) *success = proportion(outcome.summary["success"]);
  std::printf("%-44s collision rate %3ld/%ld = %.3f  95%% Wilson [%.3f, %.3f]\n", name.c_str(),
              collisions.count, collisions.runs, collisions.rate, collisions.lower,
              collisions.upper);
  return collisions;
}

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

// Requirements on every generator at 4 vehicles (the generators' default). Issue 13 asks
// for >= 98 % success at 4 vehicles on random, terminal, antipodal and intersection; a run
// with a collision is not a success, so that requires at most 2 % of runs with a
// collision, whatever else success comes to ask. A collision-free planner promises 0 %;
// no finite batch shows 0 %, but 0 collisions in 190 runs put the 95 % Wilson upper bound
// at 3.84 / (190 + 3.84) = 0.0198, below 2 %. The verdict is decided by the interval:
// met when its upper bound is at most 2 %, missed when its lower bound is above, and
// otherwise undecided (more runs needed), which fails the requirement tests as well.
constexpr double kCollisionRateRequired = 0.02;
constexpr long kRequirementRuns = 190;  // the fewest runs in which 0 collisions decide "met"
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
TEST(CollisionRate, VerdictIsDecidedByTheWilsonInterval) {
  EXPECT_EQ(judge(wilson_interval(0, 190)), Verdict::met);
  EXPECT_EQ(judge(wilson_interval(9, 80)), Verdict::missed);
  EXPECT_EQ(judge(wilson_interval(3, 60)), Verdict::undecided);
  EXPECT_EQ(judge(wilson_interval(0, 180)), Verdict::undecided);
}

TEST(CollisionRate, Antipodal4_AtMostTwoPercentOfRunsCollide) {
  expect_requirement_met("antipodal");
}

TEST(CollisionRate, Intersection4_AtMostTwoPercentOfRunsCollide) {
  expect_requirement_met("intersection");
}

TEST(CollisionRate, KnownFailure_RandomYard4_AtMostTwoPercentOfRunsCollide) {
  expect_known_failure("random", "KnownFailure_RandomYard4_AtMostTwoPercentOfRunsCollide");
}

TEST(CollisionRate, KnownFailure_Terminal4_AtMostTwoPercentOfRunsCollide) {
  expect_known_failure("terminal", "KnownFailure_Terminal4_AtMostTwoPercentOfRunsCollide");
}

}  // namespace
}  // namespace fleetbed::sim
