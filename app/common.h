#pragma once
// Helpers shared by the subcommands: loading a scenario with the command-line overrides,
// the built-in default scenario.

#include "fleetbed/scenario/overrides.h"
#include "fleetbed/scenario/scenario.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace fleetbed::app {

/// Adds --preset, --interference, --max-iterations and --set to a subcommand.
void add_planner_override_options(CLI::App* sub, ScenarioOverrides& o);

/// Adds --planner NAME (ScenarioOverrides::planner, the scenario's planner.algorithm) and
/// returns it, for the options it excludes (--plan, --plans).
CLI::Option* add_planner_choice_option(CLI::App* sub, ScenarioOverrides& o);

/// Loads `path` (empty: the built-in default scenario) and applies the overrides. On bad
/// input prints "file:line:column: key: message" to stderr and returns nullopt; the
/// caller then exits with kExitBadInput without writing anything.
/// `placement` as for the loader (a batch of imported instances passes off).
std::optional<Scenario> load_scenario_for_command(const std::string& path,
                                                  const ScenarioOverrides& o,
                                                  PlacementCheck placement = PlacementCheck::on);

/// The YAML text of the built-in default scenario (scenarios/port-terminal.yaml, compiled in).
const char* builtin_default_scenario_yaml();

}  // namespace fleetbed::app
