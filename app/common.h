#pragma once
// Helpers shared by the subcommands: loading a scenario with the command-line overrides,
// the built-in default scenario, output folders.

#include "fleetbed/scenario/scenario.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace fleetbed::app {

/// The command-line choices that change a scenario after it is loaded.
struct ScenarioOverrides {
  std::string preset;                 ///< --preset NAME (empty: keep the file's)
  std::string interference;           ///< --interference unit|obstacle (empty: keep)
  int max_iterations = -1;            ///< --max-iterations N (negative: keep)
  std::string vehicle_model;          ///< --vehicle-model NAME (empty: keep)
  double duration = -1.0;             ///< --duration S (negative: keep)
  std::vector<std::string> sets;      ///< --set key=value, applied last, in order
};

/// Adds --preset, --interference, --max-iterations and --set to a subcommand.
void add_planner_override_options(CLI::App* sub, ScenarioOverrides& o);

/// Loads `path` (empty: the built-in default scenario) and applies the overrides. On bad
/// input prints "file:line:column: key: message" to stderr and returns nullopt; the
/// caller then exits with kExitBadInput without writing anything.
std::optional<Scenario> load_scenario_for_command(const std::string& path, const ScenarioOverrides& o);

/// The YAML text of the built-in default scenario (scenarios/port-terminal.yaml, compiled in).
const char* builtin_default_scenario_yaml();

/// Creates `dir` (and parents) if missing, durably (create_folders); nothing for "". Throws
/// std::runtime_error on failure.
void ensure_directory(const std::string& dir);

/// Joins a folder and a file name.
std::string join_path(const std::string& dir, const std::string& file);

}  // namespace fleetbed::app
