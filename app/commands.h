#pragma once
// The subcommands of the `fleetbed` program. Each add_*_command registers one CLI11
// subcommand; when it is chosen, its callback stores the function that runs it in
// `selected`, which main() calls after parsing and whose result is the exit status.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace fleetbed::app {

/// Runs the chosen subcommand; returns the process exit status.
using CommandFn = std::function<int()>;

void add_plan_command(CLI::App& app, CommandFn& selected);
void add_run_command(CLI::App& app, CommandFn& selected);
void add_render_command(CLI::App& app, CommandFn& selected);
void add_generate_command(CLI::App& app, CommandFn& selected);
void add_batch_command(CLI::App& app, CommandFn& selected);
void add_merge_command(CLI::App& app, CommandFn& selected);
void add_keys_command(CLI::App& app, CommandFn& selected);
void add_import_command(CLI::App& app, CommandFn& selected);
void add_check_command(CLI::App& app, CommandFn& selected);

/// The tables of every scenario key printed by `fleetbed keys`.
std::string scenario_keys_markdown();

/// The tables of every generator key (generator_keys(), the same as `fleetbed generate
/// --help`) printed by `fleetbed keys --generators`.
std::string generator_keys_markdown();

/// Exit statuses shared by every subcommand.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;      ///< an unexpected failure (I/O error, ...)
constexpr int kExitBadInput = 2;     ///< bad scenario, bad option: nothing was written
constexpr int kExitNoVideo = 3;      ///< ffmpeg missing: frames were written as PNG instead
constexpr int kExitInvalidPlan = 4;  ///< `fleetbed check`: the plan violates the scenario

}  // namespace fleetbed::app
