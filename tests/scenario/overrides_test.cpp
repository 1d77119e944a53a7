// apply_scenario_overrides() (engine/src/scenario/overrides.cpp): the command line's changes
// in their order, the messages of bad ones, and a scenario left alone on any error.
#include "fleetbed/scenario/overrides.h"
#include "fleetbed/scenario/scenario_loader.h"

#include <gtest/gtest.h>

namespace fleetbed {
namespace {

constexpr const char* kTwoVehicles = R"(name: two
world: {bounds: [-12, -12, 12, 12]}
vehicles:
  - {name: a, start: [0, -5, 90], goal: [0, 5, 90], model: agv}
  - {name: b, start: [-5, 0, 0], goal: [5, 0, 0], model: agv}
)";

Scenario two_vehicles() {
  ScenarioLoad load = load_scenario_text(kTwoVehicles, "two.yaml");
  EXPECT_TRUE(load.ok()) << load.error->to_string();
  return *load.scenario;
}

TEST(ScenarioOverrides, NoneKeepTheScenario) {
  Scenario s = two_vehicles();
  EXPECT_FALSE(apply_scenario_overrides(s, ScenarioOverrides{}).has_value());
  EXPECT_EQ(scenario_to_yaml(s), scenario_to_yaml(two_vehicles()));
}

TEST(ScenarioOverrides, PresetFirstThenFlagsThenSetsInOrder) {
  Scenario s = two_vehicles();
  ScenarioOverrides o;
  o.preset = "thesis2015";
  o.interference = "obstacle";
  o.max_iterations = 7;
  o.duration = 12.5;
  o.sets = {"planner.eta=50", "planner.eta=60", "planner.max_iterations=9"};
  ASSERT_FALSE(apply_scenario_overrides(s, o).has_value());
  EXPECT_EQ(s.planner.preset, "thesis2015");
  EXPECT_EQ(s.planner.interference, InterferenceMethod::obstacle);
  EXPECT_EQ(s.planner.max_iterations, 9);  // --set comes after --max-iterations
  EXPECT_DOUBLE_EQ(s.planner.eta, 60.0);
  EXPECT_DOUBLE_EQ(s.sim.duration, 12.5);
}

TEST(ScenarioOverrides, PlannerFlagChoosesTheAlgorithmAfterThePreset) {
  Scenario s = two_vehicles();
  EXPECT_EQ(s.planner.algorithm, PlannerChoice::search);
  ScenarioOverrides o;
  o.preset = "thesis2015";  // brings chomp ...
  ASSERT_FALSE(apply_scenario_overrides(s, o).has_value());
  EXPECT_EQ(s.planner.algorithm, PlannerChoice::chomp);
  o.planner = "search-chomp";  // ... which --planner then replaces
  ASSERT_FALSE(apply_scenario_overrides(s, o).has_value());
  EXPECT_EQ(s.planner.algorithm, PlannerChoice::search_chomp);
  EXPECT_EQ(s.planner.waypoints, 20);  // the rest is still the preset's
}

TEST(ScenarioOverrides, BadOnesNameTheirSourceAndChangeNothing) {
  const std::string before = scenario_to_yaml(two_vehicles());
  auto expect_error = [&](const ScenarioOverrides& o, const std::string& text) {
    Scenario s = two_vehicles();
    const auto error = apply_scenario_overrides(s, o);
    ASSERT_TRUE(error.has_value()) << text;
    EXPECT_NE(error->find(text), std::string::npos) << *error;
    EXPECT_EQ(scenario_to_yaml(s), before) << text;
  };
  ScenarioOverrides preset;
  preset.preset = "fastest";
  expect_error(preset, "command line: --preset: unknown preset 'fastest'");
  ScenarioOverrides planner;
  planner.planner = "external";  // a plan file is run with --plan, not planned
  expect_error(planner, "command line: --planner: unknown planner 'external'");
  ScenarioOverrides model;
  model.vehicle_model = "tank";
  expect_error(model, "command line: --vehicle-model: unknown vehicle model 'tank'");
  ScenarioOverrides set;
  set.max_iterations = 3;  // applied before the bad --set, and undone with it
  set.sets = {"planner.etta=1"};
  expect_error(set, "--set planner.etta=1:1:14: planner.etta: unknown key");
}

}  // namespace
}  // namespace fleetbed
