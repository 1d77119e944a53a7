// One simulation step of N cars, against a bare Box2D world with the same bodies stepped
// in the same process: the ratio is fleetbed's overhead (tracker, bicycle impulses,
// contact recording, measurement, tracing). See bench/README.md, "Simulation".
#include "fleetbed/sim/simulation.h"
#include "fleetbed/sim/world.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>

namespace {

using fleetbed::PlanResult;
using fleetbed::Scenario;
using fleetbed::Trajectory;
using fleetbed::Vec2;
using Clock = std::chrono::steady_clock;

constexpr double kLaneSpacing = 3.0;  // m between lanes
constexpr double kCarSpacing = 5.0;   // m between cars of a lane
constexpr double kSpeed = 1.0;        // m/s, every car
constexpr double kTripLength = 400.0; // m, so that nobody arrives during a measurement

// N cars on a square grid of parallel lanes, all driving along +x at the same speed: they
// never touch, so both worlds do the same broad-phase work.
struct Fleet {
  Scenario scenario;
  PlanResult plan;
};

Fleet make_fleet(int n) {
  Fleet f;
  f.scenario.name = "bench";
  const int per_lane = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  for (int i = 0; i < n; ++i) {
    fleetbed::VehicleSpec v;
    v.name = "car" + std::to_string(i);
    v.start = {kCarSpacing * (i % per_lane), kLaneSpacing * (i / per_lane), 0.0};
    v.goal = {v.start.x + kTripLength, v.start.y, 0.0};
    f.scenario.vehicles.push_back(v);
    Trajectory tr;
    tr.vehicle = v.name;
    tr.dt = 1.0;
    for (int k = 0; k <= static_cast<int>(kTripLength / kSpeed); ++k)
      tr.points.push_back(v.start.position() + Vec2(kSpeed * k, 0.0));
    f.plan.trajectories.push_back(tr);
  }
  f.plan.status = fleetbed::PlannerStatus::converged;
  f.scenario.sim.duration = kTripLength / kSpeed;
  return f;
}

// The same bodies in a world of their own, moving at the cruise speed, nothing else.
std::unique_ptr<b2World> make_bare_world(const Scenario& scenario) {
  auto world = fleetbed::sim::make_world(scenario);
  for (size_t i = 0; i < scenario.vehicles.size(); ++i) {
    b2Body* body = fleetbed::sim::add_car_body(*world, scenario.vehicles[i], static_cast<int>(i));
    body->SetLinearVelocity(b2Vec2(static_cast<float>(kSpeed), 0.0f));
  }
  return world;
}

constexpr int kWarmUpSteps = 300;     // cars up to speed before timing
constexpr int kStepsPerRebuild = 2000;  // bounds the trace's memory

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
  for (auto _ : state) {
    if (steps_left == 0) {
      state.PauseTiming();
      ours = std::make_unique<fleetbed::sim::Simulation>(sc, fleet.plan);
      bare = make_bare_world(sc);
      for (int k = 0; k < kWarmUpSteps; ++k) {
        ours->step();
        bare->Step(static_cast<float>(sc.sim.dt), sc.sim.velocity_iterations, sc.sim.position_iterations);
      }
      steps_left = kStepsPerRebuild;
      state.ResumeTiming();
    }
    const auto t0 = Clock::now();
    ours->step();
    const auto t1 = Clock::now();
    bare->Step(static_cast<float>(sc.sim.dt), sc.sim.velocity_iterations, sc.sim.position_iterations);
    const auto t2 = Clock::now();
    ours_s += std::chrono::duration<double>(t1 - t0).count();
    bare_s += std::chrono::duration<double>(t2 - t1).count();
    ++measured;
    --steps_left;
  }
  const double ours_step = ours_s / static_cast<double>(measured);
  const double bare_step = bare_s / static_cast<double>(measured);
  state.counters["ours_us"] = 1e6 * ours_step;
  state.counters["bare_us"] = 1e6 * bare_step;
  state.counters["overhead"] = ours_step / bare_step;
  state.counters["real_time_x"] = sc.sim.dt / ours_step;
  // Where fleetbed's step spends its time, per step, from the run's own profile.
  const fleetbed::sim::RunResult run = ours->finish();
  const auto& p = run.profile;
  const double steps = static_cast<double>(p.steps);
  state.counters["track_us"] = 1e6 * p.track_s / steps;
  state.counters["actuate_us"] = 1e6 * p.actuate_s / steps;
  state.counters["step_us"] = 1e6 * p.step_s / steps;
  state.counters["measure_us"] = 1e6 * p.measure_s / steps;
  state.counters["trace_us"] = 1e6 * p.trace_s / steps;
}
BENCHMARK(BM_StepOverhead)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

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
  state.counters["real_time_x"] =
      benchmark::Counter(fleet.scenario.sim.dt * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulationStep)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// The bare Box2D step alone.
void BM_BareBox2dStep(benchmark::State& state) {
  const Fleet fleet = make_fleet(static_cast<int>(state.range(0)));
  const auto& p = fleet.scenario.sim;
  auto world = make_bare_world(fleet.scenario);
  for (int k = 0; k < kWarmUpSteps; ++k) world->Step(static_cast<float>(p.dt), p.velocity_iterations, p.position_iterations);
  for (auto _ : state) world->Step(static_cast<float>(p.dt), p.velocity_iterations, p.position_iterations);
}
BENCHMARK(BM_BareBox2dStep)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
