#pragma once
/// \file planners.h
/// The one place that turns a PlannerChoice into a plan: every front end (fleetbed run,
/// plan and batch, the Python module) plans through plan_scenario().

#include "fleetbed/plan/plan_result.h"
#include "fleetbed/scenario/scenario.h"

namespace fleetbed {

/// Plans `scenario` with `planner`: plan_chomp(), plan_search(), plan_search_chomp() or
/// plan_straight(), each with its default settings and the scenario's planner section.
/// PlannerChoice::external has no planner to call: status invalid_input, no trajectories.
PlanResult plan_scenario(const Scenario& scenario, PlannerChoice planner);

/// plan_scenario() with the scenario's own `planner.algorithm`.
inline PlanResult plan_scenario(const Scenario& scenario) {
  return plan_scenario(scenario, scenario.planner.algorithm);
}

}  // namespace fleetbed
