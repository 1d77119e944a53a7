#include "common.h"

#include "cli_checks.h"

#include "fleetbed/scenario/scenario_loader.h"

#include "default_scenario.h"  // generated from scenarios/port-terminal.yaml

#include <iostream>

namespace fleetbed::app {

const char* builtin_default_scenario_yaml() { return kDefaultScenarioYaml; }

void add_planner_override_options(CLI::App* sub, ScenarioOverrides& o) {
  sub->add_option("--preset", o.preset,
                  "planner preset: default or thesis2015 (replaces every planner setting)");
  sub->add_option("--interference", o.interference, "interference method: unit or obstacle")
      ->check(CLI::IsMember({"unit", "obstacle"}));
  sub->add_option("--max-iterations", o.max_iterations, "planner iteration limit")
      ->check(whole_number_between(0, limits::kMaxPlannerIterations));
  sub->add_option("--set", o.sets,
                  "override a setting, e.g. planner.eta=50 or sim.dt=0.005 (repeatable)");
}

CLI::Option* add_planner_choice_option(CLI::App* sub, ScenarioOverrides& o) {
  return sub
      ->add_option("--planner", o.planner,
                   "search (hybrid A*), search-chomp (hybrid A*, then CHOMP), chomp, or "
                   "straight: the baseline without optimisation (default: the scenario's "
                   "planner.algorithm; preset default: search, thesis2015: chomp)")
      ->check(CLI::IsMember({"search", "search-chomp", "chomp", "straight"}));
}

std::optional<Scenario> load_scenario_for_command(const std::string& path,
                                                  const ScenarioOverrides& o,
                                                  PlacementCheck placement) {
  ScenarioLoad load =
      path.empty() ? load_scenario_text(builtin_default_scenario_yaml(), "<built-in port-terminal>")
                   : load_scenario_file(path, placement);
  if (!load.ok()) {
    std::cerr << load.error->to_string() << '\n';
    return std::nullopt;
  }
  Scenario s = std::move(*load.scenario);
  if (auto error = apply_scenario_overrides(s, o, placement)) {
    std::cerr << *error << '\n';
    return std::nullopt;
  }
  return s;
}

}  // namespace fleetbed::app
