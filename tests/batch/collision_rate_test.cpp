// Collision-rate tests: seeded batches, small enough for CI, asserting on Wilson bounds
// (never on a lucky point estimate) and printing the figures.
//  - the straight baseline collides in nearly every antipodal run;
//  - CHOMP's `default` preset does far better on the same scenarios;
//  - the `unit` and `obstacle` interference methods compared on a denser antipodal ring.
#include "fleetbed/scenario/generators.h"
#include "fleetbed/scenario/scenario_loader.h"
#include "fleetbed/sim/batch.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>

namespace fleetbed::sim {
namespace {

constexpr long kRuns = 60;
constexpr std::uint64_t kSeed = 20260;

/// A generator batch of `kRuns` runs of `kind` with `vehicles` vehicles, optionally with
/// another interference method, run with two threads.
Proportion collision_rate(const std::string& kind, int vehicles, PlannerChoice planner,
                          const std::string& interference, Proportion* success = nullptr) {
  BatchSpec spec;
  spec.count = kRuns;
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
  EXPECT_EQ(outcome.summary["executed_runs"].get<long>(), kRuns) << name;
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

}  // namespace
}  // namespace fleetbed::sim
