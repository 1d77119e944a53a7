// The `default` preset on typical car scenarios: it must end collision-free (footprint
// rectangles at equal time index apart, clear of every obstacle) with few
// turning-radius violations.
#include "fleetbed/scenario/scenario_loader.h"
#include "planner_test_support.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

namespace fleetbed {
namespace {

// Exploration aid: SET="key=value,key=value" overrides numeric planner keys.
struct SetNumber {
  std::string key;
  double value;
  void operator()(const char* name, double& field, const char*) const {
    if (key == name) field = value;
  }
  void operator()(const char* name, int& field, const char*) const {
    if (key == name) field = static_cast<int>(value);
  }
  template <class T>
  void operator()(const char*, T&&, const char*) const {}
};

void apply_settings(PlannerParams& p, const std::string& text) {
  size_t at = 0;
  while (at < text.size()) {
    size_t end = text.find(',', at);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(at, end - at);
    const size_t eq = item.find('=');
    if (eq != std::string::npos)
      visit_fields(p, SetNumber{item.substr(0, eq), std::atof(item.c_str() + eq + 1)});
    at = end + 1;
  }
}

// Plans with s.planner and prints what the plan achieves.
test::CarPlanMeasure plan_and_measure(Scenario s) {
  if (const char* e = std::getenv("SET")) apply_settings(s.planner, e);
  const PlanResult plan = plan_chomp(s);
  const test::CarPlanMeasure m = test::measure_car_plan(s, plan);
  std::printf(
      "%-18s %-14s it %4d |grad| %8.4f  %6.3f s  footprint sep %6.3f  clearance %6.3f  violations "
      "%3d  worst kR %5.2f  start %2d kR %5.2f  goal %2d kR %5.2f  max step %5.2f\n",
      s.name.c_str(), enum_name(plan.status), plan.iterations, plan.final_grad_norm,
      plan.wall_time_s, m.footprint_separation, m.obstacle_clearance, m.curvature_violations,
      m.worst_curvature_ratio, m.start_violations, m.worst_start_ratio, m.goal_violations,
      m.worst_goal_ratio, m.worst_goal_gap);
  if (std::getenv("DUMP"))
    for (const auto& tr : plan.trajectories) {
      std::printf("  %s:", tr.vehicle.c_str());
      for (const Vec2& q : tr.points) std::printf(" (%.2f,%.2f)", q.x(), q.y());
      std::printf("\n");
    }
  return m;
}

// Collision-free at every waypoint with margin, no speeding, few turning-radius violations.
void expect_good_car_plan(const Scenario& s, const test::CarPlanMeasure& m,
                          const PlanResult& plan) {
  SCOPED_TRACE(s.name);
  EXPECT_TRUE(plan.status == PlannerStatus::converged ||
              plan.status == PlannerStatus::max_iterations)
      << plan.message;
  EXPECT_GT(m.footprint_separation, 0.5);
  EXPECT_GT(m.obstacle_clearance, 0.5);
  EXPECT_LE(m.curvature_violations, 1);
  for (size_t r = 0; r < plan.trajectories.size(); ++r)
    EXPECT_LE(m.worst_goal_gap, 1.01 * s.vehicles[r].model.max_speed * plan.trajectories[r].dt)
        << "faster than max_speed";
}

class ChompDefault : public ::testing::TestWithParam<Scenario> {};

TEST_P(ChompDefault, EndsCollisionFreeWithFewViolations) {
  Scenario s = GetParam();
  s.planner = *planner_preset("default");
  const PlanResult plan = plan_chomp(s);
  expect_good_car_plan(s, plan_and_measure(s), plan);
}

std::string port_terminal_file() {
  return std::string(FLEETBED_SOURCE_DIR) + "/scenarios/port-terminal.yaml";
}

TEST(ChompDefaultFiles, PortTerminalLoads) {
  const ScenarioLoad load = load_scenario_file(port_terminal_file());
  ASSERT_TRUE(load.ok()) << load.error->to_string();
  EXPECT_EQ(load.scenario->planner.preset, "default");
}

}  // namespace

// Prints a scenario parameter by its name (gtest would dump its bytes).
void PrintTo(const Scenario& scenario, std::ostream* os) { *os << scenario.name; }

namespace {

std::vector<Scenario> car_scenarios() {
  std::vector<Scenario> out = {test::two_agvs_crossing(), test::port_yard(),
                               test::antipodal_swap(4, 8.0, test::agv_model()),
                               test::antipodal_swap(6, 8.0, test::agv_model()),
                               test::antipodal_swap(8, 8.0, test::agv_model())};
  const ScenarioLoad load = load_scenario_file(port_terminal_file());
  if (load.ok()) out.push_back(*load.scenario);  // ChompDefaultFiles checks that it loads
  for (Scenario& s : out)
    for (char& c : s.name)
      if (c == '-') c = '_';
  return out;
}

INSTANTIATE_TEST_SUITE_P(Cars, ChompDefault, ::testing::ValuesIn(car_scenarios()),
                         [](const ::testing::TestParamInfo<Scenario>& info) {
                           return info.param.name;
                         });

// Without the keep-right bias the 8-vehicle swap turns too tightly; the curvature term
// removes those violations.
TEST(ChompDefaultCurvature, TurningRadiusTermRemovesViolations) {
  Scenario s = test::antipodal_swap(8, 8.0, test::agv_model());
  s.planner = *planner_preset("default");
  s.planner.interference_side_bias = 0.0;
  // With the `obstacle` method and no side bias this swap kinks (8 violations without the
  // turning-radius term), which is what the term has to remove; `unit` does not kink here.
  s.planner.interference = InterferenceMethod::obstacle;
  s.planner.curvature_weight = 0.0;
  const test::CarPlanMeasure without = plan_and_measure(s);
  s.planner.curvature_weight = planner_preset("default")->curvature_weight;
  const test::CarPlanMeasure with = plan_and_measure(s);
  EXPECT_GT(without.curvature_violations, 2);
  // Measured 1 violation, kR 1.15, against 11 and 62.8 without the term (0 and 0.90 until
  // the start arc joined the term: it adds a stiff hinge at each start and the run ends in
  // an oscillation, ||grad U|| about 3000).
  EXPECT_LE(with.curvature_violations, 1);
  EXPECT_LT(with.worst_curvature_ratio, 1.2);
}

}  // namespace
}  // namespace fleetbed
