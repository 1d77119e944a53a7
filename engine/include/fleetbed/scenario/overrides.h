#pragma once
/// \file overrides.h
/// The command line's changes to a scenario after it is loaded or generated: the planner
/// preset, the interference method, the iteration limit, the vehicle model, the duration
/// and `--set key=value` (any key of the field tables, through apply_override() and
/// visit_fields). One applier for every command (`plan`, `run`, `batch`).

#include "fleetbed/scenario/scenario.h"
#include "fleetbed/scenario/scenario_loader.h"

#include <optional>
#include <string>
#include <vector>

namespace fleetbed {

/// The overrides of one command line; each default keeps the scenario's value.
struct ScenarioOverrides {
  std::string preset;             ///< --preset NAME (empty: keep the file's)
  std::string planner;            ///< --planner NAME: planner.algorithm (empty: keep)
  std::string interference;       ///< --interference unit|obstacle (empty: keep)
  int max_iterations = -1;        ///< --max-iterations N (negative: keep)
  std::string vehicle_model;      ///< --vehicle-model NAME: every vehicle's (empty: keep)
  double duration = -1.0;         ///< --duration S, simulated seconds (negative: keep)
  std::vector<std::string> sets;  ///< --set key=value, applied last, in order
};

/// Applies `overrides` to `scenario` in the order of the struct (the preset first: it
/// replaces every planner setting; --set last), then validates the whole scenario (a bigger
/// vehicle model may now overlap). Returns nullopt, or the message for the user:
/// "command line: --preset: unknown preset 'x' (...)" for a flag,
/// "--set KEY=VALUE:1:COLUMN: KEY: message" for an assignment, "file:line:column: key:
/// message" when the result is invalid. On error `scenario` is left unchanged. `placement`
/// as for the loader (scenario_loader.h).
std::optional<std::string> apply_scenario_overrides(Scenario& scenario,
                                                    const ScenarioOverrides& overrides,
                                                    PlacementCheck placement = PlacementCheck::on);

}  // namespace fleetbed
