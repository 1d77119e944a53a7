#pragma once
/// \file simulation.h
/// One execution, step by step: the Box2D world, the cars, their trackers and the
/// measurements (DESIGN.md, Execution and Measurement). execute_plan() is a loop over
/// step(); benchmarks and tools that want to time or watch single steps use this class.

#include "fleetbed/plan/chomp.h"
#include "fleetbed/scenario/scenario.h"
#include "fleetbed/sim/runner.h"

#include <memory>

namespace fleetbed::sim {

/// A run in progress. Build it only for a scenario and plan that execute_plan() would
/// accept (execution_problem() is nullopt, one finite trajectory per vehicle); the
/// constructor throws std::invalid_argument otherwise. Keeps a reference to `scenario`,
/// which must outlive it; copies the plan.
class Simulation {
 public:
  Simulation(const Scenario& scenario, const PlanResult& plan);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// One physics step of sim.dt, as named phases, each timed into RunResult::profile:
  /// sense, track, record (trace), measure, actuate, step Box2D, contacts, and a
  /// finiteness check. Does nothing once finished().
  void step();

  /// True once the duration is reached, every vehicle rests at its goal (with
  /// sim.stop_when_arrived), or a body state became non-finite.
  bool finished() const;

  /// Simulated time (s).
  double time() const;

  /// Number of steps the run will take at most (duration / dt, rounded up).
  long max_steps() const;

  /// Ends the run: the last trace sample, the metrics. Call once; the Simulation is spent.
  RunResult finish();

 private:
  struct Model;  // what the run reads and never changes (simulation.cpp)
  struct State;  // what changes from step to step
  std::unique_ptr<const Model> model_;
  std::unique_ptr<State> state_;
};

/// Time the run lasts at most (s): sim.duration when positive, otherwise the longest
/// trajectory's duration plus 20 s.
double run_duration(const Scenario& scenario, const PlanResult& plan);

}  // namespace fleetbed::sim
