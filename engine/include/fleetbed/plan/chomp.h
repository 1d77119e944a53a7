#pragma once
/// \file chomp.h
/// Multi-vehicle CHOMP (DESIGN.md, Planner): all vehicles' waypoints optimised together
/// under smoothness, obstacle, interference and turning-radius objectives with the
/// covariant update xi -= (1/eta) A^-1 grad U.

#include "fleetbed/plan/plan_result.h"
#include "fleetbed/scenario/scenario.h"

namespace fleetbed {

/// The time step between waypoints: scenario.planner.dt when positive, otherwise chosen
/// so that the vehicle with the longest straight-line trip at cruise_speed_fraction of its
/// max_speed arrives at waypoint n + 1 (s). Shared by plan_chomp() and plan_straight();
/// with `initial: route` and dt 0, plan_chomp() lengthens it so that the longest initial
/// route (not the straight line) is driven at that speed.
double planning_time_step(const Scenario& scenario);

/// Plans every vehicle of the scenario with scenario.planner. Never throws for bad
/// numbers: those come back as a status.
PlanResult plan_chomp(const Scenario& scenario);

/// The baseline: straight lines from start to goal at constant speed, no optimisation,
/// with the same time step as plan_chomp() would choose.
PlanResult plan_straight(const Scenario& scenario);

}  // namespace fleetbed
