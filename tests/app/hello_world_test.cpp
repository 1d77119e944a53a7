// Hello world: the whole pipeline on the smallest interesting scenario, step by step.
// Read this first to see how the parts fit together.
#include "fleetbed/plan/chomp.h"
#include "fleetbed/plan/plan_metrics.h"
#include "fleetbed/scenario/scenario_loader.h"
#include "fleetbed/sim/runner.h"

#include <gtest/gtest.h>

namespace fleetbed {
namespace {

// Two AGVs swap sides of a yard with a container stack between them. On straight lines
// at constant speed they would meet head-on in the middle; the stack is off the centre
// line so that one lane is free.
constexpr const char* kScenario = R"(name: hello-world
world:
  bounds: [-10, -6, 10, 6]
  obstacles:
    - {box: {center: [0, 2.5], size: [4, 2]}}
vehicles:
  - {name: east, start: [-8, 0, 0], goal: [8, 0, 0], model: agv}
  - {name: west, start: [8, 0.3, 180], goal: [-8, 0.3, 180], model: agv}
)";

TEST(HelloWorld, PlanExecuteMeasure) {
  // 1. Load: the YAML text becomes a Scenario with every default filled in.
  const ScenarioLoad load = load_scenario_text(kScenario, "hello.yaml");
  ASSERT_TRUE(load.ok()) << load.error->to_string();
  const Scenario& scenario = *load.scenario;
  ASSERT_EQ(scenario.planner.preset, "default");

  // 2. Plan: multi-vehicle CHOMP moves both vehicles' waypoints at once.
  const PlanResult plan = plan_chomp(scenario);
  ASSERT_NE(plan.status, PlannerStatus::invalid_input) << plan.message;
  ASSERT_NE(plan.status, PlannerStatus::diverged) << plan.message;
  ASSERT_EQ(plan.trajectories.size(), 2u);
  // Start and goal are pinned: the first and last waypoints are exactly the poses.
  EXPECT_EQ(plan.trajectories[0].points.front(), scenario.vehicles[0].start.position());
  EXPECT_EQ(plan.trajectories[0].points.back(), scenario.vehicles[0].goal.position());

  // 3. Measure the plan: the straight lines were 0.3 m apart; the plan keeps the two
  //    footprints apart at every time index and never asks for a turn tighter than R_min.
  const PlanMetrics pm = measure_plan(scenario, plan);
  EXPECT_GT(pm.min_footprint_separation, 0.0);
  EXPECT_GT(pm.min_obstacle_clearance, 0.0);
  EXPECT_EQ(pm.vehicles[0].violations + pm.vehicles[1].violations, 0);

  // 4. Execute: Box2D bodies driven as bicycles, steered by pure pursuit along the plan.
  const sim::RunResult run = sim::execute_plan(scenario, plan);
  ASSERT_EQ(run.status, sim::RunStatus::completed) << run.message;

  // 5. The outcome: both at their goals, no contact of any kind.
  EXPECT_TRUE(run.collisions.empty());
  for (const auto& v : run.vehicles) {
    EXPECT_TRUE(v.reached_goal) << v.name;
    EXPECT_LT(v.cross_track_max, 0.2) << v.name;
  }
  EXPECT_TRUE(run.success);

  // 6. The baseline for contrast: straight lines collide head-on.
  const sim::RunResult straight = sim::run_scenario(scenario, sim::PlannerChoice::straight);
  EXPECT_GE(straight.collision_count(CollisionKind::vehicle_vehicle), 1);
  EXPECT_FALSE(straight.success);
}

}  // namespace
}  // namespace fleetbed
