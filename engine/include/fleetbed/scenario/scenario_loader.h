#pragma once
/// \file scenario_loader.h
/// Reads and validates scenario files (YAML, format in scenarios/README.md), applies
/// `--set key=value` overrides, and writes a scenario back as fully resolved YAML.

#include "fleetbed/scenario/scenario.h"

#include <cstddef>
#include <optional>
#include <string>

namespace fleetbed {

/// Size limits of a scenario, far above any sensible scenario (scenarios/README.md, Limits,
/// says why each); the loader rejects a file beyond one of them with a message.
namespace limits {
/// Bytes of a scenario file: a 1000-vehicle, 10,000-obstacle file is under 2 MB.
inline constexpr std::size_t kMaxFileBytes = 16u << 20;
/// Vehicles of a scenario (as `fleetbed generate --vehicles`).
inline constexpr std::size_t kMaxVehicles = 1000;
/// Obstacles of a scenario.
inline constexpr std::size_t kMaxObstacles = 10000;
/// Points of one polygon obstacle: a convex outline finer than this is a circle.
inline constexpr std::size_t kMaxPolygonPoints = 1000;
/// m, the longest side of a vehicle model (a straddle carrier is 10 m long).
inline constexpr double kMaxVehicleSize = 100.0;
}  // namespace limits

/// Whether loading and validation check the vehicles' placement: starts and goals clear of
/// the obstacles, no two starts overlapping (the conflicts footprint_conflicts() of
/// import_clcbs.h lists, goals overlapping aside). `off` is for a batch over imported
/// benchmark instances, which reports a conflicting instance as invalid instead of refusing
/// the whole batch; every other check still applies.
enum class PlacementCheck { on, off };

/// A problem in a scenario file. `line` and `column` are 1-based (0 when unknown).
struct ScenarioError {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key;  ///< dotted path of the offending key, e.g. "vehicles[1].start"
  std::string message;

  /// "file:line:column: key: message", the form printed by the command line.
  std::string to_string() const;
};

/// The outcome of loading: a scenario or an error, never both.
struct ScenarioLoad {
  std::optional<Scenario> scenario;
  std::optional<ScenarioError> error;
  bool ok() const { return scenario.has_value(); }
};

/// Loads and validates the scenario file at `path`.
ScenarioLoad load_scenario_file(const std::string& path,
                                PlacementCheck placement = PlacementCheck::on);

/// Loads and validates a scenario from YAML text; `file` names it in errors.
ScenarioLoad load_scenario_text(const std::string& text, const std::string& file = "<string>");

/// Applies one override "section.key=value" (e.g. "planner.eta=50", "sim.duration=30",
/// "vehicles.agv1.model.max_speed=1.0" is not supported: sections planner, tracker, sim,
/// render and name only). The value is parsed as YAML. Validation of the whole scenario is
/// repeated afterwards. On error the scenario is left unchanged.
std::optional<ScenarioError> apply_override(Scenario& scenario, const std::string& assignment);

/// Replaces the planner settings by a preset, keeping nothing of the old ones.
/// Returns false for an unknown preset name.
bool apply_planner_preset(Scenario& scenario, const std::string& preset);

/// Checks the geometric sanity of a scenario built in code (the loader does the same
/// checks with line numbers): finite values, positive sizes, starts and goals inside the
/// bounds and outside obstacles, no two vehicles overlapping at the start.
std::optional<ScenarioError> validate_scenario(const Scenario& scenario,
                                               PlacementCheck placement = PlacementCheck::on);

/// The scenario as YAML with every default filled in; loading it gives the same scenario.
std::string scenario_to_yaml(const Scenario& scenario);

}  // namespace fleetbed
