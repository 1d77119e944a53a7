// Batch throughput: runs per minute of generated scenarios (plan with CHOMP `default`,
// execute in Box2D, write the row) for 4 and 8 vehicles with 1 and 2 worker threads.
// Each iteration is a whole batch of kRuns runs into a fresh folder, so the figures
// include what a real batch pays: generation, planning, simulation, results.csv fsyncs
// and summary.json.
#include "fleetbed/scenario/generators.h"
#include "fleetbed/sim/batch.h"

#include <benchmark/benchmark.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

namespace {

constexpr long kRuns = 24;

fleetbed::sim::BatchSpec batch_of(const std::string& kind, int vehicles,
                                  fleetbed::sim::PlannerChoice planner) {
  fleetbed::sim::BatchSpec spec;
  spec.count = kRuns;
  spec.planner = planner;
  spec.make_run = [kind, vehicles](long index) {
    fleetbed::GeneratorRequest request;
    request.kind = kind;
    request.vehicles = vehicles;
    request.seed = 7000 + static_cast<std::uint64_t>(index);
    fleetbed::GeneratorResult g = fleetbed::generate_scenario(request);
    fleetbed::sim::RunInput input;
    input.seed = request.seed;
    input.scenario_id = kind;
    input.scenario = std::move(g.scenario);
    input.error = g.error;
    return input;
  };
  return spec;
}

/// Arguments: vehicles, jobs, generator (0 antipodal, 1 terminal), planner (0 chomp, 1 straight).
void BM_Batch(benchmark::State& state) {
  const int vehicles = static_cast<int>(state.range(0));
  const int jobs = static_cast<int>(state.range(1));
  const std::string kind = state.range(2) == 0 ? "antipodal" : "terminal";
  const auto planner = state.range(3) == 0 ? fleetbed::sim::PlannerChoice::chomp
                                           : fleetbed::sim::PlannerChoice::straight;
  const auto spec = batch_of(kind, vehicles, planner);
  fleetbed::sim::BatchOptions options;
  options.jobs = jobs;
  options.progress = false;
  options.out_dir = (std::filesystem::temp_directory_path() /
                     ("fleetbed-batch-bench-" + std::to_string(::getpid())))
                        .string();
  long runs = 0;
  double seconds = 0.0;
  for (auto _ : state) {
    std::filesystem::remove_all(options.out_dir);
    const auto start = std::chrono::steady_clock::now();
    const auto outcome = fleetbed::sim::run_batch(spec, options);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    runs += outcome.executed;
    benchmark::DoNotOptimize(outcome.summary);
  }
  std::filesystem::remove_all(options.out_dir);
  // Wall clock: the work happens in the batch's worker threads, not in this one.
  state.counters["runs_per_min"] = benchmark::Counter(seconds > 0.0 ? 60.0 * runs / seconds : 0.0);
  state.SetLabel(kind + (planner == fleetbed::sim::PlannerChoice::chomp ? " chomp" : " straight"));
}

BENCHMARK(BM_Batch)
    ->ArgNames({"vehicles", "jobs", "terminal", "straight"})
    ->Args({4, 1, 0, 0})
    ->Args({4, 2, 0, 0})
    ->Args({8, 1, 0, 0})
    ->Args({8, 2, 0, 0})
    ->Args({4, 1, 1, 0})
    ->Args({4, 2, 1, 0})
    ->Args({8, 1, 1, 0})
    ->Args({8, 2, 1, 0})
    ->Args({4, 1, 0, 1})
    ->Args({8, 1, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
