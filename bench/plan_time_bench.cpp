// Planning time per instance over sets of imported CL-CBS instances (the planner issue's
// target: p50 <= 1 s and p90 <= 5 s at 25 agents on one core). Each set is a directory
// written by `fleetbed import clcbs DIR -o SET`; every valid instance in it
// (footprint_conflicts() empty) is planned once with the scenario's own planner
// (plan_scenario(); the default preset plans with `search`), planning only, one instance at a
// time on this one thread. Baseline in the same process: the CL-CBS 50x50 ex0 fixture
// (10 cars, tests/data/clcbs) planned with the defaults, three times before and three times
// after each set; the set's p50 and p90 of CPU time are also given as multiples of the
// baseline's median CPU time, so that the figures scale to another machine.
//
//   plan_time_bench --instances=SET [--instances=SET2 ...] [--times=FILE.csv] [benchmark flags]
//   FLEETBED_PLAN_TIME_SETS=SET[:SET2...] plan_time_bench
//
// Without a set it prints how to make one and runs nothing (exit status 0). Percentiles are
// fleetbed::sim::quantile() (linear between order statistics, Hyndman-Fan type 7), the
// definition of `fleetbed batch`'s summary.json, so the figures compare with docs/batch.md.
#include "fleetbed/plan/planners.h"
#include "fleetbed/scenario/import_clcbs.h"
#include "fleetbed/scenario/scenario_loader.h"
#include "fleetbed/sim/statistics.h"

#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace fleetbed {
namespace {

namespace fs = std::filesystem;

constexpr int kReferencePlans = 3;  // before the set, and as many after it

// --times=FILE: one row per plan (set, instance, vehicles, converged, wall_s, cpu_s).
std::FILE* times_file = nullptr;

// Wall and CPU seconds of one call (CPU time of this thread).
struct Seconds {
  double wall = 0.0;
  double cpu = 0.0;
};

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Plans `scenario` with its own planner; `converged` tells whether the planner said so.
Seconds time_plan(const Scenario& scenario, bool* converged) {
  const double cpu0 = thread_cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  const PlanResult plan = plan_scenario(scenario);
  const auto t1 = std::chrono::steady_clock::now();
  const double cpu1 = thread_cpu_seconds();
  benchmark::DoNotOptimize(plan.trajectories.data());
  if (converged) *converged = plan.status == PlannerStatus::converged;
  return {std::chrono::duration<double>(t1 - t0).count(), cpu1 - cpu0};
}

const Scenario& reference_scenario() {
  static const Scenario scenario = [] {
    const ClcbsImportResult result = import_clcbs_file(
        std::string(FLEETBED_SOURCE_DIR) + "/tests/data/clcbs/map_50by50_obst25_agents10_ex0.yaml");
    if (!result.ok()) throw std::runtime_error(result.error->to_string());
    return result.import->scenario;
  }();
  return scenario;
}

// The instances of one set: its *.yaml files in name order (index.csv and the rest ignored).
std::vector<fs::path> instance_files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// A set's name: its folder's name.
std::string set_name(const fs::path& dir) {
  fs::path normal = fs::absolute(dir).lexically_normal();
  if (normal.filename().empty()) normal = normal.parent_path();  // "set/"
  return normal.filename().string();
}

void plan_set(benchmark::State& state, const fs::path& dir) {
  const std::string set = set_name(dir);
  const auto record = [&](const Scenario& scenario, const Seconds& s, bool converged) {
    if (times_file)
      std::fprintf(times_file, "%s,%s,%zu,%d,%.6f,%.6f\n", set.c_str(), scenario.name.c_str(),
                   scenario.vehicles.size(), converged ? 1 : 0, s.wall, s.cpu);
  };
  // Load everything first, so that the timed loop plans only.
  std::vector<Scenario> valid;
  long files = 0;
  for (const fs::path& file : instance_files(dir)) {
    ++files;
    ScenarioLoad load = load_scenario_file(file.string(), PlacementCheck::off);
    if (!load.ok()) {
      state.SkipWithError(load.error->to_string().c_str());
      return;
    }
    if (footprint_conflicts(*load.scenario).empty()) valid.push_back(std::move(*load.scenario));
  }
  if (valid.empty()) {
    state.SkipWithError(("no valid instance in " + dir.string()).c_str());
    return;
  }
  std::vector<double> wall, cpu, reference_wall, reference_cpu;
  long solved = 0;
  bool reference_solved = true;
  const auto plan_reference = [&] {
    for (int i = 0; i < kReferencePlans; ++i) {
      bool converged = false;
      const Seconds s = time_plan(reference_scenario(), &converged);
      record(reference_scenario(), s, converged);
      reference_wall.push_back(s.wall);
      reference_cpu.push_back(s.cpu);
      reference_solved = reference_solved && converged;
    }
  };
  for (auto _ : state) {
    plan_reference();
    for (const Scenario& scenario : valid) {
      bool converged = false;
      const Seconds s = time_plan(scenario, &converged);
      record(scenario, s, converged);
      wall.push_back(s.wall);
      cpu.push_back(s.cpu);
      solved += converged ? 1 : 0;
    }
    plan_reference();
  }
  // The ratios are of CPU times, which other processes on the machine disturb less.
  const double ref_cpu = sim::quantile(reference_cpu, 0.5);
  const double cpu_p50 = sim::quantile(cpu, 0.5);
  const double cpu_p90 = sim::quantile(cpu, 0.9);
  state.counters["files"] = static_cast<double>(files);
  state.counters["instances"] = static_cast<double>(valid.size());
  state.counters["solved"] = static_cast<double>(solved);
  state.counters["p50_s"] = sim::quantile(wall, 0.5);
  state.counters["p90_s"] = sim::quantile(wall, 0.9);
  state.counters["max_s"] = *std::max_element(wall.begin(), wall.end());
  state.counters["cpu_p50_s"] = cpu_p50;
  state.counters["cpu_p90_s"] = cpu_p90;
  state.counters["ref_s"] = sim::quantile(reference_wall, 0.5);
  state.counters["ref_cpu_s"] = ref_cpu;
  state.counters["ref_solved"] = reference_solved ? 1.0 : 0.0;
  state.counters["ref_spread"] = *std::max_element(reference_cpu.begin(), reference_cpu.end()) /
                                 *std::min_element(reference_cpu.begin(), reference_cpu.end());
  state.counters["p50_x_ref"] = cpu_p50 / ref_cpu;
  state.counters["p90_x_ref"] = cpu_p90 / ref_cpu;
}

// The sets named by --instances=DIR (removed from argv) and FLEETBED_PLAN_TIME_SETS.
std::vector<fs::path> sets_from(int* argc, char** argv) {
  std::vector<fs::path> sets;
  const char* flag = "--instances=";
  const char* times = "--times=";
  int kept = 1;
  for (int i = 1; i < *argc; ++i) {
    if (std::strncmp(argv[i], flag, std::strlen(flag)) == 0) {
      sets.emplace_back(argv[i] + std::strlen(flag));
    } else if (std::strncmp(argv[i], times, std::strlen(times)) == 0) {
      times_file = std::fopen(argv[i] + std::strlen(times), "w");
      if (!times_file) {
        std::fprintf(stderr, "plan_time_bench: cannot write %s\n", argv[i] + std::strlen(times));
        std::exit(2);
      }
      std::fprintf(times_file, "set,instance,vehicles,converged,wall_s,cpu_s\n");
    } else {
      argv[kept++] = argv[i];
    }
  }
  *argc = kept;
  if (const char* env = std::getenv("FLEETBED_PLAN_TIME_SETS")) {
    std::string list = env;
    for (std::size_t start = 0; start <= list.size();) {
      const std::size_t end = std::min(list.find(':', start), list.size());
      if (end > start) sets.emplace_back(list.substr(start, end - start));
      start = end + 1;
    }
  }
  return sets;
}

}  // namespace
}  // namespace fleetbed

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  benchmark::Initialize(&argc, argv);
  const std::vector<fs::path> sets = fleetbed::sets_from(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (sets.empty()) {
    std::fprintf(stderr,
                 "plan_time_bench: no instance set given, nothing run.\n"
                 "Make one from the CL-CBS repository (docs/batch.md, \"Imported CL-CBS "
                 "benchmark\"):\n"
                 "  fleetbed import clcbs CL-CBS/benchmark/map100by100/agents25/obstacle "
                 "-o m100-a25\n"
                 "then run: plan_time_bench --instances=m100-a25 "
                 "(or FLEETBED_PLAN_TIME_SETS=m100-a25)\n");
    return 0;
  }
  for (const fs::path& dir : sets) {
    if (!fs::is_directory(dir)) {
      std::fprintf(stderr, "plan_time_bench: %s: not a directory\n", dir.string().c_str());
      return 2;
    }
    const std::string name = "BM_PlanSet/" + fleetbed::set_name(dir);
    benchmark::RegisterBenchmark(name.c_str(), fleetbed::plan_set, dir)
        ->Iterations(1)
        ->Unit(benchmark::kSecond)
        ->UseRealTime();
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (fleetbed::times_file) std::fclose(fleetbed::times_file);
  return 0;
}
