#pragma once
// --step-time and --retime: how `fleetbed run --plan`, `fleetbed check --plan` and `fleetbed
// batch --plans` (and the Python module's plan-file calls) read a plan made elsewhere, a
// fleetbed plan.csv or a CL-CBS solution (docs/interop.md).

#include "fleetbed/record/external_plan.h"
#include "fleetbed/scenario/scenario.h"

#include <CLI/CLI.hpp>

#include <string>

namespace fleetbed::app {

/// The two flags as given.
struct PlanFileFlags {
  double step_time = 0.0;  ///< s per CL-CBS step; 0 = the smallest within max_speed
  bool retime = false;     ///< retime CL-CBS solutions (ExternalPlanOptions::retime)
};

/// The reader's options for `flags`: their step time, and RetimeOptions' defaults when retimed.
ExternalPlanOptions plan_file_options(const PlanFileFlags& flags);

/// Reads the plan file at `path` as `fleetbed check` does: with `flags`, and a vehicle the
/// file has no plan for is left to the checker's verdict rather than refused.
ExternalPlanRead read_plan_file_to_check(const Scenario& scenario, const std::string& path,
                                         const PlanFileFlags& flags);

/// Adds --retime and --step-time S (a number above 0 up to 3600) to `sub`. With `plan`, the
/// option naming the plan file or folder, --step-time needs it ("--step-time requires
/// --plan"); null where that option is required anyway.
void add_plan_file_flags(CLI::App* sub, PlanFileFlags& flags, CLI::Option* plan = nullptr);

}  // namespace fleetbed::app
