// The one steering-lock rule, valid_steering_lock() (above 0, below 90 deg: tan and the
// turning limit stay finite), on every path that checks a model: the loader, the checks
// of a scenario built in code, the planner and the runner agree on both sides of 90 deg.
// (The loader used to stop at 89 deg and the runner at 90.)
#include "fleetbed/core/vehicle_model.h"
#include "fleetbed/plan/chomp.h"
#include "fleetbed/scenario/scenario_loader.h"
#include "fleetbed/sim/runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace fleetbed {
namespace {

std::string with_lock(const std::string& lock_deg) {
  return "name: lock\n"
         "vehicles:\n"
         "  - {name: a, start: [0, 0, 0], goal: [5, 0, 0], model: {max_steer_deg: " +
         lock_deg +
         "}}\n"
         "planner: {max_iterations: 5}\n";
}

Scenario scenario_with_lock(double max_steer) {
  const ScenarioLoad load = load_scenario_text(with_lock("35"));
  EXPECT_TRUE(load.ok()) << load.error->to_string();
  Scenario s = *load.scenario;
  s.vehicles[0].model.max_steer = max_steer;
  return s;
}

TEST(SteeringLock, TheLoaderAcceptsLocksUpTo90DegreesExclusive) {
  for (const char* lock : {"35", "89.5", "89.9999999"}) {
    const ScenarioLoad load = load_scenario_text(with_lock(lock));
    EXPECT_TRUE(load.ok()) << lock << ": " << load.error->to_string();
  }
  for (const char* lock : {"90", "90.5", "0", "-10"}) {
    const ScenarioLoad load = load_scenario_text(with_lock(lock));
    ASSERT_FALSE(load.ok()) << lock;
    EXPECT_EQ(load.error->key, "vehicles[0].model.max_steer_deg") << lock;
  }
  const ScenarioLoad at_90 = load_scenario_text(with_lock("90"));
  EXPECT_NE(at_90.error->message.find("below 90 degrees"), std::string::npos)
      << at_90.error->message;
}

TEST(SteeringLock, LoaderChecksPlannerAndRunnerAgreeAtTheBoundary) {
  const double quarter_turn = 0.5 * kPi;
  for (double lock : {deg_to_rad(89.5), std::nextafter(quarter_turn, 0.0), quarter_turn,
                      std::nextafter(quarter_turn, 4.0), 0.0}) {
    const Scenario s = scenario_with_lock(lock);
    const bool valid = valid_steering_lock(lock);
    const std::string what = "lock " + std::to_string(lock) + " rad";
    EXPECT_EQ(!validate_scenario(s).has_value(), valid) << what;
    const PlanResult plan = plan_chomp(s);
    EXPECT_EQ(plan.status != PlannerStatus::invalid_input, valid) << what << ": " << plan.message;
    EXPECT_EQ(!sim::execution_problem(s).has_value(), valid) << what;
  }
}

}  // namespace
}  // namespace fleetbed
