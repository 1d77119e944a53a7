// Search planner benchmarks (docs/planner.md, "The search planner"): time per plan_search()
// call on a fixed set, a generated 4-agv random yard (seed 1000000) and a CL-CBS 50x50
// instance with 10 cars and 25 disc obstacles (tests/data/clcbs), each planned with the
// planner's defaults and with the baseline in the same process: heuristic_weight 1 and no
// retry, the A* that expands by g + h. Counters: converged, expansions, the plan's flowtime (sum
// over vehicles of the time of their last motion, s) and, on the default runs, the baseline's time
// over this one's (`speedup`).
#include "fleetbed/plan/search_planner.h"
#include "fleetbed/scenario/generators.h"
#include "fleetbed/scenario/import_clcbs.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <stdexcept>
#include <string>

namespace fleetbed {
namespace {

Scenario yard() {
  GeneratorRequest request;
  request.kind = "random";
  request.seed = 1000000;
  request.vehicles = 4;
  GeneratorResult result = generate_scenario(request);
  if (!result.ok()) throw std::runtime_error(result.error);
  return *result.scenario;
}

Scenario clcbs10() {
  ClcbsImportResult result = import_clcbs_file(
      std::string(FLEETBED_SOURCE_DIR) + "/tests/data/clcbs/map_50by50_obst25_agents10_ex0.yaml");
  if (!result.ok()) throw std::runtime_error(result.error->message);
  return result.import->scenario;
}

const Scenario& fixture(const std::string& name) {
  static const std::map<std::string, Scenario> fixtures{{"yard", yard()}, {"clcbs10", clcbs10()}};
  return fixtures.at(name);
}

// Sum over the vehicles of the time of their last motion (s).
double flowtime(const PlanResult& plan) {
  double total = 0.0;
  for (const Trajectory& tr : plan.trajectories)
    for (std::size_t k = tr.points.size(); k-- > 1;)
      if ((tr.points[k] - tr.points[k - 1]).norm() > 1e-9) {
        total += static_cast<double>(k) * tr.dt;
        break;
      }
  return total;
}

SearchParams baseline_params() {
  SearchParams sp;
  sp.heuristic_weight = 1.0;
  sp.retry_weight = 0.0;
  sp.first_expansions = sp.max_expansions;
  return sp;
}

// Seconds of one baseline plan of `name`, measured once per process.
double baseline_seconds(const std::string& name) {
  static std::map<std::string, double> seconds;
  const auto found = seconds.find(name);
  if (found != seconds.end()) return found->second;
  const auto t0 = std::chrono::steady_clock::now();
  const PlanResult plan = plan_search(fixture(name), baseline_params());
  benchmark::DoNotOptimize(plan.trajectories.data());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  seconds[name] = s;
  return s;
}

void run(benchmark::State& state, const std::string& name, bool baseline) {
  const Scenario& scenario = fixture(name);
  const SearchParams sp = baseline ? baseline_params() : SearchParams{};
  const double reference = baseline ? 0.0 : baseline_seconds(name);
  PlanResult plan;
  double seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    plan = plan_search(scenario, sp);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(plan.trajectories.data());
  }
  // 1 when every vehicle got a plan (the baseline may run out of its budget).
  state.counters["converged"] = plan.status == PlannerStatus::converged ? 1.0 : 0.0;
  state.counters["expansions"] = plan.iterations;
  state.counters["flowtime_s"] = flowtime(plan);
  if (!baseline && seconds > 0.0)
    state.counters["speedup"] = reference / (seconds / static_cast<double>(state.iterations()));
}

void BM_SearchYard(benchmark::State& state) { run(state, "yard", false); }
void BM_SearchYardBaseline(benchmark::State& state) { run(state, "yard", true); }
void BM_SearchClcbs10(benchmark::State& state) { run(state, "clcbs10", false); }
void BM_SearchClcbs10Baseline(benchmark::State& state) { run(state, "clcbs10", true); }

BENCHMARK(BM_SearchYardBaseline)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_SearchYard)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_SearchClcbs10Baseline)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SearchClcbs10)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace fleetbed

BENCHMARK_MAIN();
