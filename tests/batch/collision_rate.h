#pragma once
// Shared by the collision-rate tests (collision_rate_test.cpp,
// generator_collision_rate_test.cpp): one seeded generator batch, its collision rate with
// the 95 % Wilson interval, printed.
#include "fleetbed/scenario/generators.h"
#include "fleetbed/scenario/scenario_loader.h"
#include "fleetbed/sim/batch.h"
#include "fleetbed/sim/statistics.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

namespace fleetbed::sim {

/// Runs of a batch unless a test asks for more; seeds kSeed, kSeed + 1, ...
constexpr long kRuns = 60;
constexpr std::uint64_t kSeed = 20260;

/// A generator batch of `runs` runs of `kind` with `vehicles` vehicles, optionally with
/// another interference method, run with two threads. `planner` nullopt: the scenario's own
/// (the default preset's).
inline Proportion collision_rate(const std::string& kind, int vehicles,
                                 std::optional<PlannerChoice> planner,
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
  const std::string name = kind + std::to_string(vehicles) + "-" +
                           (planner ? enum_name(*planner) : "default") + "-" +
                           (interference.empty() ? "preset" : interference);
  // The process id keeps test cases that CTest runs in parallel apart.
  options.out_dir = (std::filesystem::path(FLEETBED_BINARY_DIR) / "test-output" / "collision-rate" /
                     std::to_string(::getpid()) / name)
                        .string();
  std::filesystem::remove_all(options.out_dir);
  const BatchOutcome outcome = run_batch(spec, options);
  std::filesystem::remove_all(options.out_dir);
  EXPECT_EQ(outcome.summary["runs"].get<long>(), runs) << name;  // planner failures included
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

}  // namespace fleetbed::sim
