#pragma once
// Checks of a scenario's values and geometry, shared by the loader (which turns the key
// path of a problem into a line and column) and validate_scenario(); the placement rule
// also by the CL-CBS importer (footprint_conflicts()).

#include "fleetbed/core/vehicle_model.h"
#include "fleetbed/scenario/scenario.h"
#include "fleetbed/scenario/scenario_loader.h"

#include <optional>
#include <string>
#include <vector>

namespace fleetbed::detail {

/// A problem found in a scenario: the dotted key path it belongs to and what is wrong.
struct ScenarioIssue {
  std::string key;
  std::string message;
};

/// Range checks of every setting (finite, positive where a size or rate, within its limit).
std::optional<ScenarioIssue> check_settings(const Scenario& scenario);

/// How long a run would last: the plan's duration (at least), the simulated time, its
/// physics steps and trace samples, each within its limit (run_params.h, limits). Call it
/// after check_geometry(): it divides by the vehicles' speeds.
std::optional<ScenarioIssue> check_run_length(const Scenario& scenario);

/// A limit as written in messages: "%g" (1e+07, 0.0001), never 300 digits.
std::string format_limit(double value);

/// The messages of the coordinate, polygon size, obstacle and vehicle count limits.
std::string coordinate_message();
std::string polygon_size_message();
std::string obstacle_count_message();
std::string vehicle_count_message();

/// Range checks of one vehicle model; `key` is the path of the model in the file.
std::optional<ScenarioIssue> check_vehicle_model(const VehicleModel& model, const std::string& key);

/// Range checks of one obstacle; `key` is its path in the file.
std::optional<ScenarioIssue> check_obstacle(const Obstacle& obstacle, const std::string& key);

/// A vehicle standing at its start or goal, as the placement rule sees it.
struct StandingVehicle {
  /// The vehicle of `model` standing at `pose`.
  StandingVehicle(const VehicleModel& model, const Pose& pose);
  bool car = true;              ///< false for the point model, which is never simulated
  std::vector<Vec2> footprint;  ///< vehicle_footprint() at the pose
};

/// How near a standing vehicle comes to what it must not touch: the gap between their
/// outlines (m; zero or negative when they overlap) and the distance within which the
/// simulation counts them touching (m; Box2D's contact distance, physics_limits.h).
struct StandingContact {
  double gap = 0.0;
  double contact = 0.0;
};

/// The placement rule: a car standing at a start or goal must stay farther than Box2D's
/// contact distance from every obstacle, from the walls and from every other standing car,
/// or its run collides standing still. A point vehicle, never simulated, and any car beside
/// it must only not overlap (gap <= 0); it has no contact with the walls (the loader's
/// outside-the-bounds test still applies). Each returns the contact that breaks the rule,
/// or nullopt when the vehicle may stand there. The loader and the CL-CBS importer both
/// judge placements by these.
std::optional<StandingContact> standing_contact(const StandingVehicle& vehicle,
                                                const Obstacle& obstacle);
std::optional<StandingContact> standing_contact(const StandingVehicle& vehicle,
                                                const Bounds& walls);
std::optional<StandingContact> standing_contact(const StandingVehicle& a, const StandingVehicle& b);

/// Geometry: starts and goals inside the bounds and, with `placement` on, clear of obstacles
/// and no two vehicles overlapping at the start; unique names.
std::optional<ScenarioIssue> check_geometry(const Scenario& scenario,
                                            PlacementCheck placement = PlacementCheck::on);

}  // namespace fleetbed::detail
