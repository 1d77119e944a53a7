#include "fleetbed/scenario/overrides.h"

#include "fleetbed/scenario/scenario_loader.h"

#include <utility>

namespace fleetbed {

std::optional<std::string> apply_scenario_overrides(Scenario& scenario, const ScenarioOverrides& o,
                                                    PlacementCheck placement) {
  auto flag_error = [](const std::string& flag, const std::string& message) {
    return "command line: " + flag + ": " + message;
  };
  Scenario s = scenario;
  if (!o.preset.empty() && !apply_planner_preset(s, o.preset))
    return flag_error("--preset",
                      "unknown preset '" + o.preset + "' (expected default or thesis2015)");
  if (!o.planner.empty()) {
    PlannerChoice planner{};
    if (!parse_enum(o.planner, planner) || planner == PlannerChoice::external)
      return flag_error("--planner", "unknown planner '" + o.planner +
                                         "' (expected search, search-chomp, chomp or straight)");
    s.planner.algorithm = planner;
  }
  if (!o.interference.empty()) {
    InterferenceMethod method{};
    if (!parse_enum(o.interference, method))
      return flag_error("--interference", "unknown method '" + o.interference + "'");
    select_interference_method(s.planner, method);
  }
  if (o.max_iterations >= 0) s.planner.max_iterations = o.max_iterations;
  if (!o.vehicle_model.empty()) {
    auto model = named_vehicle_model(o.vehicle_model);
    if (!model)
      return flag_error("--vehicle-model", "unknown vehicle model '" + o.vehicle_model + "'");
    for (VehicleSpec& v : s.vehicles) v.model = *model;
  }
  if (o.duration >= 0.0) s.sim.duration = o.duration;
  for (const std::string& assignment : o.sets)
    if (auto error = apply_override(s, assignment)) return error->to_string();
  if (auto error = validate_scenario(s, placement)) return error->to_string();
  scenario = std::move(s);
  return std::nullopt;
}

}  // namespace fleetbed
