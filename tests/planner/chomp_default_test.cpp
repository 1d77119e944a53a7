// The `default` preset on typical car scenarios: it must end collision-free (footprint
// rectangles at equal time index apart, clear of every obstacle) with few
// turning-radius violations.
#include "fleetbed/scenario_loader.h"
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
    if (eq != std::string::npos) visit_fields(p, SetNumber{item.substr(0, eq), std::atof(item.c_str() + eq + 1)});
    at = end + 1;
  }
}

test::CarPlanMeasure plan_and_measure(Scenario s) {
  s.planner = *planner_preset("default");
  if (const char* e = std::getenv("SET")) apply_settings(s.planner, e);
  const PlanResult plan = plan_chomp(s);
  const test::CarPlanMeasure m = test::measure_car_plan(s, plan);
  std::printf("%-18s %-14s it %4d |grad| %8.4f  %6.3f s  footprint sep %6.3f  clearance %6.3f  violations %3d  worst kR %5.2f  max step %5.2f\n",
              s.name.c_str(), enum_name(plan.status), plan.iterations, plan.final_grad_norm, plan.wall_time_s,
              m.footprint_separation, m.obstacle_clearance, m.curvature_violations, m.worst_curvature_ratio,
              m.worst_goal_gap);
  if (std::getenv("DUMP"))
    for (const auto& tr : plan.trajectories) {
      std::printf("  %s:", tr.vehicle.c_str());
      for (const Vec2& q : tr.points) std::printf(" (%.2f,%.2f)", q.x(), q.y());
      std::printf("\n");
    }
  return m;
}

TEST(ChompDefault, Explore) {
  plan_and_measure(test::two_agvs_crossing());
  plan_and_measure(test::port_yard());
  plan_and_measure(test::antipodal_swap(4, 8.0, test::agv_model()));
  plan_and_measure(test::antipodal_swap(6, 8.0, test::agv_model()));
  plan_and_measure(test::antipodal_swap(8, 8.0, test::agv_model()));
  const ScenarioLoad load = load_scenario_file(std::string(FLEETBED_SOURCE_DIR) + "/scenarios/port-terminal.yaml");
  if (load.ok()) plan_and_measure(*load.scenario);
}

}  // namespace
}  // namespace fleetbed
