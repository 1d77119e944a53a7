// One simulation step of N cars, against a bare Box2D world with the same bodies stepped
// in the same process: the ratio is fleetbed's overhead (tracker, bicycle impulses,
// contact recording, measurement, tracing). See bench/README.md, "Simulation".
#include "sim_fleet.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

namespace {

using fleetbed::Scenario;
using fleetbed::bench::Fleet;
using fleetbed::bench::kWarmUpSteps;
using fleetbed::bench::make_bare_world;
using fleetbed::bench::make_fleet;
using fleetbed::bench::step_bare;
using Clock = std::chrono::steady_clock;

constexpr int kStepsPerRebuild = 2000;  // bounds the trace's memory
// Steps per block for the least-disturbed estimate: the mean step of each world over a
// block of consecutive steps (20 trace samples, about two rebuilds of the separation list
// at 1 m/s), and the smallest such mean over the run.
constexpr int kStepsPerBlock = 100;

// Both worlds stepped alternately in one loop, so that load from other processes hits both.
void BM_StepOverhead(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Fleet fleet = make_fleet(n);
  const Scenario& sc = fleet.scenario;
  std::unique_ptr<fleetbed::sim::Simulation> ours;
  std::unique_ptr<b2World> bare;
  int steps_left = 0;
  double ours_s = 0.0, bare_s = 0.0;
  long measured = 0;
  double block_ours = 0.0, block_bare = 0.0;  // s, the current block's sums
  int block_steps = 0;
  double ours_min = INFINITY, bare_min = INFINITY;  // s, smallest block means
  for (auto _ : state) {
    if (steps_left == 0) {
      block_ours = block_bare = 0.0;  // a block never spans a rebuild
      block_steps = 0;
      state.PauseTiming();
      ours = std::make_unique<fleetbed::sim::Simulation>(sc, fleet.plan);
      bare = make_bare_world(sc);
      for (int k = 0; k < kWarmUpSteps; ++k) {
        ours->step();
        step_bare(*bare, sc.sim);
      }
      steps_left = kStepsPerRebuild;
      state.ResumeTiming();
    }
    const auto t0 = Clock::now();
    ours->step();
    const auto t1 = Clock::now();
    step_bare(*bare, sc.sim);
    const auto t2 = Clock::now();
    const double ours_step = std::chrono::duration<double>(t1 - t0).count();
    const double bare_step = std::chrono::duration<double>(t2 - t1).count();
    ours_s += ours_step;
    bare_s += bare_step;
    block_ours += ours_step;
    block_bare += bare_step;
    if (++block_steps == kStepsPerBlock) {
      ours_min = std::min(ours_min, block_ours / kStepsPerBlock);
      bare_min = std::min(bare_min, block_bare / kStepsPerBlock);
      block_ours = block_bare = 0.0;
      block_steps = 0;
    }
    ++measured;
    --steps_left;
  }
  const double ours_step = ours_s / static_cast<double>(measured);
  const double bare_step = bare_s / static_cast<double>(measured);
  state.counters["ours_us"] = 1e6 * ours_step;
  state.counters["bare_us"] = 1e6 * bare_step;
  state.counters["overhead"] = ours_step / bare_step;
  // The least-disturbed blocks of each world: on a shared machine the sums above take every
  // interruption, these only the steadiest stretch (bench/README.md).
  state.counters["overhead_min"] = ours_min / bare_min;
  state.counters["real_time_x"] = sc.sim.dt / ours_step;
  // Where fleetbed's step spends its time, per step, from the run's own profile.
  const fleetbed::sim::RunResult run = ours->finish();
  const auto& p = run.profile;
  const double steps = static_cast<double>(p.steps);
  state.counters["sense_us"] = 1e6 * p.sense_s / steps;
  state.counters["track_us"] = 1e6 * p.track_s / steps;
  state.counters["record_us"] = 1e6 * p.record_s / steps;
  state.counters["measure_us"] = 1e6 * p.measure_s / steps;
  state.counters["actuate_us"] = 1e6 * p.actuate_s / steps;
  state.counters["step_us"] = 1e6 * p.step_s / steps;
  state.counters["contacts_us"] = 1e6 * p.contacts_s / steps;
}
BENCHMARK(BM_StepOverhead)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0);

// A whole fleetbed step alone (Google Benchmark's own timing).
void BM_SimulationStep(benchmark::State& state) {
  const Fleet fleet = make_fleet(static_cast<int>(state.range(0)));
  std::unique_ptr<fleetbed::sim::Simulation> sim;
  int steps_left = 0;
  for (auto _ : state) {
    if (steps_left == 0) {
      state.PauseTiming();
      sim = std::make_unique<fleetbed::sim::Simulation>(fleet.scenario, fleet.plan);
      for (int k = 0; k < kWarmUpSteps; ++k) sim->step();
      steps_left = kStepsPerRebuild;
      state.ResumeTiming();
    }
    sim->step();
    --steps_left;
  }
  state.counters["real_time_x"] = benchmark::Counter(
      fleet.scenario.sim.dt * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulationStep)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// The bare Box2D step alone.
void BM_BareBox2dStep(benchmark::State& state) {
  const Fleet fleet = make_fleet(static_cast<int>(state.range(0)));
  const auto& p = fleet.scenario.sim;
  auto world = make_bare_world(fleet.scenario);
  for (int k = 0; k < kWarmUpSteps; ++k) step_bare(*world, p);
  for (auto _ : state) step_bare(*world, p);
}
BENCHMARK(BM_BareBox2dStep)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
