// Table 4.2 of the thesis with the `thesis2015` preset: two point vehicles, one circular
// obstacle of radius 1.5 at the given centre, both interference methods.
//
// Protocol: the thesis examines "the first 1000 iterations" of each case (its section
// 4.3.2) and itself notes that the 0.1 threshold stops case 4 too early; so the behaviour
// tests run 1000 iterations with grad_tolerance 0. One test also runs the preset as is.
//
// Measures: min separation = smallest distance between the two vehicles' waypoints of
// the same time index; obstacle distance = smallest distance from a waypoint to the
// obstacle's centre (the thesis' point robot; the obstacle's radius is 1.5); goal gap =
// length of the last step into the goal (a trajectory "stuck" behind the other vehicle
// ends far from its goal and jumps there).
#include "fleetbed/scenario/scenario_loader.h"
#include "planner_test_support.h"

#include <gtest/gtest.h>

#include <ostream>

#include <cstdio>

namespace fleetbed {
namespace {

struct Case {
  int number;
  Vec2 start1, goal1, start2, goal2, obstacle;
};

void PrintTo(const Case& c, std::ostream* os) { *os << "thesis case " << c.number; }

const Case kCases[] = {
    {1, {-4, -7}, {3, 8}, {3, -3}, {-5, 2}, {1, 1}},
    {2, {-5, -5}, {7, 7}, {5, -5}, {-7, 7}, {1, 3}},
    {3, {-5, -5}, {7, 7}, {-5, -8}, {7, 4}, {3, -1}},
    {4, {0, -5}, {0, 5}, {-5, 0}, {5, 0}, {1, 1}},
    {5, {5, 0}, {-5, 0}, {-5, 0}, {5, 0}, {0, 0}},
    {6, {5, 0}, {-5, 0}, {-5, 0}, {5, 0}, {0, -0.5}},
};

constexpr double kObstacleRadius = 1.5;

// The thesis pairs `unit` with the chomp cost (eps = 3) and `obstacle` with the cubic one.
void use_method(PlannerParams& p, InterferenceMethod method) {
  p.interference = method;
  p.interference_cost =
      method == InterferenceMethod::unit ? CostFunction::chomp : CostFunction::cubic;
}

Scenario built_scenario(const Case& c) {
  Scenario s;
  s.name = "thesis-case-" + std::to_string(c.number);
  s.world.obstacles.push_back(Obstacle::circle(c.obstacle, kObstacleRadius));
  s.vehicles.push_back(test::make_vehicle("r1", c.start1, c.goal1, test::point_model()));
  s.vehicles.push_back(test::make_vehicle("r2", c.start2, c.goal2, test::point_model()));
  s.planner = *planner_preset("thesis2015");
  return s;
}

struct Outcome {
  PlanResult plan;
  double separation = 0.0;
  double obstacle_distance = 0.0;
  double goal_gap = 0.0;  // largest last step into the goal over both vehicles
};

Outcome run(Scenario s, InterferenceMethod method, bool thesis_protocol) {
  use_method(s.planner, method);
  if (thesis_protocol) s.planner.grad_tolerance = 0.0;  // the first 1000 iterations
  Outcome o;
  o.plan = plan_chomp(s);
  o.separation = test::min_separation(o.plan);
  o.obstacle_distance = test::min_center_distance(o.plan, s.world);
  for (const auto& tr : o.plan.trajectories)
    o.goal_gap = std::max(o.goal_gap, (tr.points.back() - tr.points[tr.points.size() - 2]).norm());
  std::printf("case %s %-8s %-14s it %4d |grad| %.4f sep %.3f obstacle %.3f goal gap %.3f\n",
              s.name.c_str(), enum_name(method), enum_name(o.plan.status), o.plan.iterations,
              o.plan.final_grad_norm, o.separation, o.obstacle_distance, o.goal_gap);
  return o;
}

// The Table 4.2 expectations for one case (built in code or loaded from the shipped file).
void expect_table42(const Scenario& s, int number) {
  SCOPED_TRACE(s.name);
  const Outcome unit = run(s, InterferenceMethod::unit, true);
  const Outcome obstacle = run(s, InterferenceMethod::obstacle, true);
  ASSERT_EQ(unit.plan.status, PlannerStatus::max_iterations);
  ASSERT_EQ(obstacle.plan.status, PlannerStatus::max_iterations);
  switch (number) {
    case 1:
    case 2:
    case 3:
      // Both methods keep the vehicles apart and clear the obstacle.
      for (const Outcome* o : {&unit, &obstacle}) {
        EXPECT_GT(o->separation, 2.0);
        EXPECT_GT(o->obstacle_distance, kObstacleRadius + 1.0);
        EXPECT_LT(o->goal_gap, 1.5);
      }
      break;
    case 4:
    case 6:
      // `unit` stays stuck close to the other vehicle, far from its goal; `obstacle`
      // separates them and arrives.
      EXPECT_LT(unit.separation, number == 4 ? 1.2 : 2.0);
      EXPECT_GT(unit.goal_gap, 3.0);
      EXPECT_GT(obstacle.separation, number == 4 ? 3.0 : 2.2);
      EXPECT_LT(obstacle.goal_gap, 1.0);
      EXPECT_GT(obstacle.obstacle_distance, kObstacleRadius + 1.0);
      break;
    case 5:
      // Both methods go through the obstacle (the straight line is an equilibrium).
      EXPECT_LT(unit.obstacle_distance, kObstacleRadius);
      EXPECT_LT(obstacle.obstacle_distance, kObstacleRadius);
      break;
    default:
      FAIL() << "no such case";
  }
}

class ThesisTable42 : public ::testing::TestWithParam<Case> {};

TEST_P(ThesisTable42, BuiltInCode) {
  expect_table42(built_scenario(GetParam()), GetParam().number);
}

TEST_P(ThesisTable42, ShippedScenarioFile) {
  const Case& c = GetParam();
  const std::string path = std::string(FLEETBED_SOURCE_DIR) + "/scenarios/thesis-case-" +
                           std::to_string(c.number) + ".yaml";
  const ScenarioLoad load = load_scenario_file(path);
  ASSERT_TRUE(load.ok()) << load.error->to_string();
  const Scenario& s = *load.scenario;
  // The file must be the table's case with the thesis preset.
  ASSERT_EQ(s.vehicles.size(), 2u);
  ASSERT_EQ(s.world.obstacles.size(), 1u);
  EXPECT_EQ(s.planner.preset, "thesis2015");
  EXPECT_TRUE(s.vehicles[0].start.position().isApprox(c.start1, 1e-12));
  EXPECT_TRUE(s.vehicles[0].goal.position().isApprox(c.goal1, 1e-12));
  EXPECT_TRUE(s.vehicles[1].start.position().isApprox(c.start2, 1e-12));
  EXPECT_TRUE(s.vehicles[1].goal.position().isApprox(c.goal2, 1e-12));
  EXPECT_TRUE((s.world.obstacles[0].center - c.obstacle).norm() < 1e-12);
  EXPECT_DOUBLE_EQ(s.world.obstacles[0].radius, kObstacleRadius);
  expect_table42(s, c.number);
}

INSTANTIATE_TEST_SUITE_P(Cases, ThesisTable42, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return "case" + std::to_string(info.param.number);
                         });

// DESIGN.md: the demo's asymmetric frame is what separates the symmetric cases; the
// symmetric version (each vehicle in its own frame) fails there. Measured: it reaches the
// goals but does not separate the vehicles (sep 0.61 m in case 4, 0.015 m in case 6).
TEST(ThesisTable42Frame, OwnFrameDoesNotSeparateTheSymmetricCases) {
  for (int number : {4, 6}) {
    Scenario s = built_scenario(kCases[number - 1]);
    s.planner.interference_frame = InterferenceFrame::own;
    const Outcome own = run(s, InterferenceMethod::obstacle, true);
    SCOPED_TRACE(s.name);
    EXPECT_LT(own.separation, 1.0);
  }
}

// With the preset exactly as it is (threshold 0.1), the easy cases converge apart and clear.
TEST(ThesisTable42Preset, EasyCasesConvergeAtTheThesisThreshold) {
  for (int i = 0; i < 3; ++i)
    for (InterferenceMethod m : {InterferenceMethod::unit, InterferenceMethod::obstacle}) {
      const Outcome o = run(built_scenario(kCases[i]), m, false);
      EXPECT_EQ(o.plan.status, PlannerStatus::converged);
      EXPECT_GT(o.separation, 2.0);
      EXPECT_GT(o.obstacle_distance, kObstacleRadius + 1.0);
    }
}

}  // namespace
}  // namespace fleetbed
