#pragma once
// Checks of a scenario's values and geometry, shared by the loader (which turns the key
// path of a problem into a line and column) and validate_scenario().

#include "fleetbed/scenario/scenario.h"

#include <optional>
#include <string>

namespace fleetbed::detail {

/// A problem found in a scenario: the dotted key path it belongs to and what is wrong.
struct ScenarioIssue {
  std::string key;
  std::string message;
};

/// Range checks of every setting (finite, positive where a size or rate, ...).
std::optional<ScenarioIssue> check_settings(const Scenario& scenario);

/// Range checks of one vehicle model; `key` is the path of the model in the file.
std::optional<ScenarioIssue> check_vehicle_model(const VehicleModel& model, const std::string& key);

/// Range checks of one obstacle; `key` is its path in the file.
std::optional<ScenarioIssue> check_obstacle(const Obstacle& obstacle, const std::string& key);

/// Geometry: starts and goals inside the bounds and clear of obstacles, no two vehicles
/// overlapping at the start, unique names.
std::optional<ScenarioIssue> check_geometry(const Scenario& scenario);

}  // namespace fleetbed::detail
