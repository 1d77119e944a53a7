#include "common.h"

#include "cli_checks.h"

#include "fleetbed/record/output.h"
#include "fleetbed/scenario/scenario_loader.h"

#include "default_scenario.h"  // generated from scenarios/port-terminal.yaml

#include <iostream>
#include <stdexcept>

namespace fleetbed::app {

const char* builtin_default_scenario_yaml() { return kDefaultScenarioYaml; }

void add_planner_override_options(CLI::App* sub, ScenarioOverrides& o) {
  sub->add_option("--preset", o.preset, "planner preset: default or thesis2015 (replaces every planner setting)");
  sub->add_option("--interference", o.interference, "interference method: unit or obstacle")
      ->check(CLI::IsMember({"unit", "obstacle"}));
  sub->add_option("--max-iterations", o.max_iterations, "planner iteration limit")
      ->check(whole_number_between(0, limits::kMaxPlannerIterations));
  sub->add_option("--set", o.sets, "override a setting, e.g. planner.eta=50 or sim.dt=0.005 (repeatable)");
}

std::optional<Scenario> load_scenario_for_command(const std::string& path, const ScenarioOverrides& o) {
  ScenarioLoad load = path.empty() ? load_scenario_text(builtin_default_scenario_yaml(), "<built-in port-terminal>")
                                   : load_scenario_file(path);
  if (!load.ok()) {
    std::cerr << load.error->to_string() << '\n';
    return std::nullopt;
  }
  Scenario s = std::move(*load.scenario);
  auto fail = [](const std::string& key, const std::string& message) {
    std::cerr << "command line: " << key << ": " << message << '\n';
    return std::nullopt;
  };
  if (!o.preset.empty() && !apply_planner_preset(s, o.preset))
    return fail("--preset", "unknown preset '" + o.preset + "' (expected default or thesis2015)");
  if (!o.interference.empty()) {
    InterferenceMethod method{};
    if (!parse_enum(o.interference, method)) return fail("--interference", "unknown method '" + o.interference + "'");
    select_interference_method(s.planner, method);
  }
  if (o.max_iterations >= 0) s.planner.max_iterations = o.max_iterations;
  if (!o.vehicle_model.empty()) {
    auto model = named_vehicle_model(o.vehicle_model);
    if (!model) return fail("--vehicle-model", "unknown vehicle model '" + o.vehicle_model + "'");
    for (VehicleSpec& v : s.vehicles) v.model = *model;
  }
  if (o.duration >= 0.0) s.sim.duration = o.duration;
  for (const std::string& assignment : o.sets) {
    if (auto error = apply_override(s, assignment)) {
      std::cerr << error->to_string() << '\n';
      return std::nullopt;
    }
  }
  // Overrides can make a valid file invalid (a bigger vehicle model that now overlaps).
  if (auto error = validate_scenario(s)) {
    std::cerr << error->to_string() << '\n';
    return std::nullopt;
  }
  return s;
}

void ensure_directory(const std::string& dir) {
  if (dir.empty()) return;
  create_folders(dir);
}

std::string join_path(const std::string& dir, const std::string& file) {
  if (dir.empty()) return file;
  return dir.back() == '/' ? dir + file : dir + "/" + file;
}

}  // namespace fleetbed::app
