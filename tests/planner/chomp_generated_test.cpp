// The `default` preset over seeded generated scenarios (fleetbed/generators.h), the
// population a batch runs: 15 seeds per generator, default vehicle count. Asserts what
// the planner achieves today and prints the rates (docs/planner.md has the table).
#include "fleetbed/generators.h"
#include "planner_test_support.h"

#include <gtest/gtest.h>

#include <string>

#include <cstdio>

namespace fleetbed {
namespace {

struct Rates {
  int plans = 0, overlapping = 0, hitting = 0, with_violations = 0, speeding = 0, diverged = 0;
  int with_end_violations = 0;  // plans whose start or goal turn is tighter than R_min (reported only)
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
    if (plan.status == PlannerStatus::diverged || plan.status == PlannerStatus::invalid_input) ++rates.diverged;
    if (m.footprint_separation < 0.0) ++rates.overlapping;
    if (m.obstacle_clearance < 0.0) ++rates.hitting;
    if (m.curvature_violations > 0) ++rates.with_violations;
    if (m.end_violations > 0) ++rates.with_end_violations;
    double fastest = 0.0;
    for (const VehicleSpec& v : s.vehicles) fastest = std::max(fastest, v.model.max_speed);
    if (m.worst_goal_gap > 1.01 * fastest * plan.trajectories.front().dt) ++rates.speeding;
  }
  std::printf("%-12s %2d plans: footprints overlapping %d, obstacle hit %d, with curvature violations %d (at the start or goal %d), faster than max_speed %d, diverged %d\n",
              kind.c_str(), rates.plans, rates.overlapping, rates.hitting, rates.with_violations, rates.with_end_violations,
              rates.speeding, rates.diverged);
  return rates;
}

TEST(ChompGenerated, AntipodalRandomAndIntersectionPlansDoNotCollide) {
  for (const char* kind : {"antipodal", "random", "intersection"}) {
    const Rates r = plan_seeds(kind, 15);
    SCOPED_TRACE(kind);
    EXPECT_EQ(r.plans, 15);
    EXPECT_EQ(r.diverged, 0);
    EXPECT_EQ(r.overlapping, 0);
    EXPECT_EQ(r.hitting, 0);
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
}

}  // namespace
}  // namespace fleetbed
