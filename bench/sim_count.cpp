// Instruction counts of one simulation step, for callgrind (bench/README.md, "Simulation"):
// the fleet of sim_bench, warmed up, then `steps` fleetbed steps and `steps` steps of the
// bare Box2D world, each between a zeroing and a dump of callgrind's counters. Unlike
// wall time, the counts do not depend on what else the machine is doing:
//
//   valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file=cg.out
//            build/bench/sim_count 1000 200      (one command)
//   callgrind_annotate cg.out.1   # fleetbed's steps;   cg.out.2: the bare world's
//
// Outside valgrind the client requests do nothing and the program just runs.
#include "sim_fleet.h"

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define FLEETBED_COUNT_BEGIN()       \
  do {                               \
    CALLGRIND_ZERO_STATS;            \
    CALLGRIND_START_INSTRUMENTATION; \
  } while (0)
#define FLEETBED_COUNT_END(label)   \
  do {                              \
    CALLGRIND_STOP_INSTRUMENTATION; \
    CALLGRIND_DUMP_STATS_AT(label); \
  } while (0)
#else
#define FLEETBED_COUNT_BEGIN() \
  do {                         \
  } while (0)
#define FLEETBED_COUNT_END(label) \
  do {                            \
  } while (0)
#endif

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  const int cars = argc > 1 ? std::atoi(argv[1]) : 1000;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 200;
  if (cars < 1 || steps < 1) {
    std::fprintf(stderr, "usage: sim_count [CARS] [STEPS]\n");
    return 2;
  }
  const fleetbed::bench::Fleet fleet = fleetbed::bench::make_fleet(cars);
  const fleetbed::Scenario& sc = fleet.scenario;
  fleetbed::sim::Simulation ours(sc, fleet.plan);
  auto bare = fleetbed::bench::make_bare_world(sc);
  for (int k = 0; k < fleetbed::bench::kWarmUpSteps; ++k) {
    ours.step();
    fleetbed::bench::step_bare(*bare, sc.sim);
  }
  FLEETBED_COUNT_BEGIN();
  for (int k = 0; k < steps; ++k) ours.step();
  FLEETBED_COUNT_END("fleetbed");
  FLEETBED_COUNT_BEGIN();
  for (int k = 0; k < steps; ++k) fleetbed::bench::step_bare(*bare, sc.sim);
  FLEETBED_COUNT_END("bare");
  std::printf("%d cars, %d steps of each world after %d warm-up steps\n", cars, steps,
              fleetbed::bench::kWarmUpSteps);
  return 0;
}
