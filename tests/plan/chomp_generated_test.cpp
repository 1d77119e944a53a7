// The `default` preset over seeded generated scenarios (fleetbed/generators.h), the
// population a batch runs: 15 seeds per generator, default vehicle count. Asserts what
// the planner achieves today and prints the rates (docs/planner.md has the table).
#include "fleetbed/scenario/generators.h"
#include "planner_test_support.h"

#include <gtest/gtest.h>

#include <string>

#include <cstdio>

namespace fleetbed {
namespace {

struct Rates {
  int plans = 0, overlapping = 0, hitting = 0, with_violations = 0, speeding = 0, diverged = 0;
  int with_start_violations = 0;  // plans whose turn out of a start heading is tighter than R_min
  int with_goal_violations = 0;   // plans whose turn into a goal heading is (reported only)
};

Rates plan_seeds(const std::string& kind, int seeds) {
  Rates rates;
  for (int seed = 0; seed < seeds; ++seed) {
    GeneratorRequest request;
    request.kind = kind;
    request.seed = static_cast<std::uint64_t>(seed);
    const GeneratorResult generated = generate_scenario(request);
    EXPECT_TRUE(generated.ok()) << kind << " seed " << seed << ": " << generated.error;
    if (!generated.ok()) continue;
    const Scenario& s = *generated.scenario;
    const PlanResult plan = plan_chomp(s);
    const test::CarPlanMeasure m = test::measure_car_plan(s, plan);
    ++rates.plans;
    if (plan.status == PlannerStatus::diverged || plan.status == PlannerStatus::invalid_input)
      ++rates.diverged;
    if (m.footprint_separation < 0.0) ++rates.overlapping;
    if (m.obstacle_clearance < 0.0) {
      ++rates.hitting;
      std::printf("  %s seed %d: a footprint %.3f m into an obstacle\n", kind.c_str(), seed,
                  -m.obstacle_clearance);
    }
    if (m.curvature_violations > 0) ++rates.with_violations;
    if (m.start_violations > 0) ++rates.with_start_violations;
    if (m.goal_violations > 0) ++rates.with_goal_violations;
    double fastest = 0.0;
    for (const VehicleSpec& v : s.vehicles) fastest = std::max(fastest, v.model.max_speed);
    if (m.worst_goal_gap > 1.01 * fastest * plan.trajectories.front().dt) ++rates.speeding;
  }
  std::printf(
      "%-12s %2d plans: footprints overlapping %d, obstacle hit %d, with curvature violations %d "
      "(at a start %d, at a goal %d), faster than max_speed %d, diverged %d\n",
      kind.c_str(), rates.plans, rates.overlapping, rates.hitting, rates.with_violations,
      rates.with_start_violations, rates.with_goal_violations, rates.speeding, rates.diverged);
  return rates;
}

TEST(ChompGenerated, AntipodalRandomAndIntersectionPlansDoNotCollide) {
  for (const char* kind : {"antipodal", "random", "intersection"}) {
    const Rates r = plan_seeds(kind, 15);
    SCOPED_TRACE(kind);
    EXPECT_EQ(r.plans, 15);
    EXPECT_EQ(r.diverged, 0);
    EXPECT_EQ(r.overlapping, 0);
    // Random yards place starts 0.5 m from obstacles with uniform headings: a car facing an
    // obstacle that close cannot leave forward on an arc of R_min without touching it. Seeds
    // 1 and 13 do (0.11 m and 0.28 m into it); their Box2D runs hit the same obstacles in the
    // first 2 s, as they did when the plan hid it behind a first turn of 3.8 and 4.4 R_min.
    EXPECT_LE(r.hitting, std::string(kind) == "random" ? 2 : 0);
    // The turn out of the start heading is held to R_min (measured: random 1 of 15).
    EXPECT_LE(r.with_start_violations, std::string(kind) == "random" ? 2 : 0);
    // Random yards draw headings uniformly: with endpoint headings most plans turn round
    // at the start or the goal, and some keep a waypoint slightly tighter than R_min
    // (measured 6 of 15; 8 without walls; without endpoint headings 3 of 15, but those
    // plans left the car to turn on the spot, which this measure does not see).
    EXPECT_LE(r.with_violations, std::string(kind) == "random" ? 10 : 0);
    EXPECT_EQ(r.speeding, 0);
  }
}

// Container-yard routes start from a grid route (InitialTrajectory::route); from a
// straight line 11 of 15 plans stayed inside a stack.
TEST(ChompGenerated, TerminalPlansMostlyClearTheStacks) {
  const Rates r = plan_seeds("terminal", 15);
  EXPECT_EQ(r.plans, 15);
  EXPECT_EQ(r.diverged, 0);
  EXPECT_EQ(r.overlapping, 0);
  EXPECT_LE(r.hitting, 2);
  EXPECT_LE(r.speeding, 1);
  EXPECT_LE(r.with_violations, 2);  // measured 0 of 15 with endpoint headings (4 without)
  EXPECT_EQ(r.with_start_violations, 0);
}

}  // namespace
}  // namespace fleetbed
