#pragma once
/// \file plan_result.h
/// What a planner returns (DESIGN.md, Planner): its status, the trajectories, the
/// convergence history and the wall-time profile. Its own header so that the rooms that
/// store, measure or draw a plan (record, renders) do not depend on the CHOMP planner.

#include "fleetbed/core/fields.h"
#include "fleetbed/core/trajectory.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace fleetbed {

/// How a planning run ended.
enum class PlannerStatus {
  converged,       ///< ||grad U|| fell below grad_tolerance
  max_iterations,  ///< the iteration limit was reached first
  diverged,        ///< a non-finite value appeared; the last finite trajectory is returned
  invalid_input,   ///< the scenario or the settings cannot be planned (see message)
  external,        ///< not planned here: read from a file (PlanResult::source, external_plan.h)
  failed,          ///< the input is fine, but the planner found no plan (see message)
};

template <>
struct EnumTable<PlannerStatus> {
  static constexpr std::array<std::pair<PlannerStatus, const char*>, 6> entries{
      {{PlannerStatus::converged, "converged"},
       {PlannerStatus::max_iterations, "max_iterations"},
       {PlannerStatus::diverged, "diverged"},
       {PlannerStatus::invalid_input, "invalid_input"},
       {PlannerStatus::external, "external"},
       {PlannerStatus::failed, "failed"}}};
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
  double cost_speed = 0.0;  ///< speed-limit term (weight speed_weight)
};

/// Wall time spent in each phase of the iterations, summed over the run (s).
struct PlannerProfile {
  double smoothness_s = 0.0;
  double obstacle_s = 0.0;
  double interference_s = 0.0;
  double curvature_s = 0.0;
  double solve_s = 0.0;  ///< the covariant step A^-1 grad U (banded solve)
  long long close_pairs =
      0;  ///< vehicle pairs within interference reach, summed over time indices and iterations
};

/// The result of planning: one trajectory per vehicle, in the scenario's order.
struct PlanResult {
  PlannerStatus status = PlannerStatus::invalid_input;
  std::string
      message;         ///< why, for diverged, invalid_input and failed; what was read, for external
  std::string source;  ///< the file an external plan was read from; empty when planned here
  int iterations = 0;
  double final_grad_norm = 0.0;
  double wall_time_s = 0.0;
  std::vector<Trajectory> trajectories;
  std::vector<IterationRecord>
      history;  ///< one record per evaluated trajectory, the last one final
  PlannerProfile profile;
};

}  // namespace fleetbed
