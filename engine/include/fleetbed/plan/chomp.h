#pragma once
/// \file chomp.h
/// Multi-vehicle CHOMP (DESIGN.md, Planner): all vehicles' waypoints optimised together
/// under smoothness, obstacle, interference and turning-radius objectives with the
/// covariant update xi -= (1/eta) A^-1 grad U.

#include "fleetbed/scenario/scenario.h"
#include "fleetbed/core/trajectory.h"

#include <string>
#include <vector>

namespace fleetbed {

/// How a planning run ended.
enum class PlannerStatus {
  converged,       ///< ||grad U|| fell below grad_tolerance
  max_iterations,  ///< the iteration limit was reached first
  diverged,        ///< a non-finite value appeared; the last finite trajectory is returned
  invalid_input,   ///< the scenario or the settings cannot be planned (see message)
};

template <>
struct EnumTable<PlannerStatus> {
  static constexpr std::array<std::pair<PlannerStatus, const char*>, 4> entries{
      {{PlannerStatus::converged, "converged"},
       {PlannerStatus::max_iterations, "max_iterations"},
       {PlannerStatus::diverged, "diverged"},
       {PlannerStatus::invalid_input, "invalid_input"}}};
};

/// The objective's terms and gradient norm at one iteration (before its update).
struct IterationRecord {
  int iteration = 0;
  double grad_norm = 0.0;
  double cost_total = 0.0;
  double cost_smooth = 0.0;
  double cost_obstacle = 0.0;
  double cost_interference = 0.0;
  double cost_curvature = 0.0;
  double cost_speed = 0.0;       ///< speed-limit term (weight speed_weight)
};

/// Wall time spent in each phase of the iterations, summed over the run (s).
struct PlannerProfile {
  double smoothness_s = 0.0;
  double obstacle_s = 0.0;
  double interference_s = 0.0;
  double curvature_s = 0.0;
  double solve_s = 0.0;          ///< the covariant step A^-1 grad U (banded solve)
  long long close_pairs = 0;     ///< vehicle pairs within interference reach, summed over time indices and iterations
};

/// The result of planning: one trajectory per vehicle, in the scenario's order.
struct PlanResult {
  PlannerStatus status = PlannerStatus::invalid_input;
  std::string message;           ///< why, for diverged and invalid_input
  int iterations = 0;
  double final_grad_norm = 0.0;
  double wall_time_s = 0.0;
  std::vector<Trajectory> trajectories;
  std::vector<IterationRecord> history;  ///< one record per evaluated trajectory, the last one final
  PlannerProfile profile;
};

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
