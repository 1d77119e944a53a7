#pragma once
// The pieces of the `fleetbed._core` extension (docs/python.md), one file per concept:
// scenarios and their errors, plans, runs, batches. The objects Python holds are plain C++
// values; every call goes through the same public functions as the command line (app/).

#include "fleetbed/plan/plan_result.h"
#include "fleetbed/record/external_plan.h"
#include "fleetbed/record/run_folder.h"
#include "fleetbed/scenario/overrides.h"
#include "fleetbed/scenario/scenario.h"
#include "fleetbed/scenario/scenario_loader.h"
#include "fleetbed/sim/runner.h"

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

namespace fleetbed::python {

namespace py = pybind11;

/// A plan and the scenario it was made for (headings and curvature need the start and goal
/// poses). `planner` is the planner that made it, or external for a plan read or built
/// from arrays.
struct Plan {
  std::shared_ptr<const Scenario> scenario;
  PlanResult result;
  sim::PlannerChoice planner = sim::PlannerChoice::chomp;
  /// m, the rounding of the file a plan was read from (ExternalPlanRead::
  /// coordinate_resolution): checks and runs of it raise the scenario's
  /// check.coordinate_resolution to it, as the command line does; 0 for any other plan.
  double coordinate_resolution = 0.0;
};

/// A run as a run folder holds it (scenario, plan, trace, execution report; report_json()
/// adds the checker's verdict) and the planner that made its plan.
struct Run {
  RunRecord record;
  sim::PlannerChoice planner = sim::PlannerChoice::chomp;
};

/// Raises fleetbed.ScenarioError from a loader error: message `e.to_string()`, attributes
/// file, line, column, key (None where the error has none) and message.
[[noreturn]] void raise_scenario_error(const ScenarioError& e);

/// Raises fleetbed.ScenarioError for an error that is text only (an override, a generator
/// request): file, line, column and key None.
[[noreturn]] void raise_scenario_error(const std::string& message);

/// Raises fleetbed.ScenarioError from an error of the plan reader (ExternalPlanRead::error,
/// "file:line:column: key: message" or "file: message") about the plan `source`: the
/// attributes file, line, column and key are its parts, None where it has none.
[[noreturn]] void raise_plan_error(const std::string& error, const std::string& source);

/// `scenario` with `overrides` applied (apply_scenario_overrides()); raises ScenarioError.
Scenario with_overrides(const Scenario& scenario, const ScenarioOverrides& overrides);

/// `scenario` with check.coordinate_resolution raised to the rounding of the file `plan` was
/// read from (with_plan_resolution()); unchanged for a plan made otherwise.
Scenario with_resolution(const Scenario& scenario, const Plan& plan);

/// The planner named "chomp", "search", "search-chomp", "straight" (or "external"); raises
/// ValueError.
sim::PlannerChoice planner_from_name(const std::string& name);

/// The planner named `name`, or the scenario's own planner.algorithm when `name` is empty.
sim::PlannerChoice planner_for(const Scenario& scenario, const std::string& name);

void bind_scenario(py::module_& m);
void bind_plan(py::module_& m);
void bind_run(py::module_& m);
void bind_batch(py::module_& m);

}  // namespace fleetbed::python
