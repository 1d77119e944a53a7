#pragma once
// report.json of `fleetbed run`: the planner part (report.h) and the measured execution
// (fleetbed/sim/run_report.h) in one document.

#include "fleetbed/scenario/scenario.h"
#include "fleetbed/sim/runner.h"

#include <nlohmann/json.hpp>

namespace fleetbed::app {

/// {"scenario", "planner_choice", "planner": {...}, "plan": {...}, then the execution keys
/// at top level ("status", "success", "collision_count", "collisions", ...), "vehicles":
/// one object per vehicle with the plan entries and the execution metrics merged, and
/// "timing": the wall-clock profile. Everything but "timing" and "planner.wall_time_s" is
/// the same for two runs of the same scenario.
nlohmann::json run_report(const Scenario& scenario, const sim::RunResult& run);

}  // namespace fleetbed::app
