#pragma once
// The search planner's single-vehicle search (private): a weighted space-time hybrid A*
// over the car's motion primitives with an analytic Reeds-Shepp (or Dubins) shot, against
// the static world and against reservations of the other vehicles.

#include "plan/search_priorities.h"
#include "plan/search_problem.h"
#include "plan/search_space.h"

namespace fleetbed::search {

/// What one vehicle's search reads besides the reservations; nothing owned.
struct VehicleWorld {
  const VehicleProblem* problem = nullptr;
  const CollisionWorld* world = nullptr;  ///< at the obstacle_clearance
  /// True for a vehicle whose start or goal lies closer than obstacle_clearance to an obstacle
  /// or wall: within its own length of them every sample is tested, and one short of the
  /// clearance passes when the car stays clear of Box2D's contact distance from the sample
  /// before to it (CollisionWorld::static_excess(), by more than kEndMargin).
  bool tight_ends = false;
  const GridDistance* grid = nullptr;
};

/// m, how far a tight vehicle near its start or goal stays outside the contact distance at
/// every moment: twice the plan checker's resolution (plan_check.h).
inline constexpr double kEndMargin = 2e-3;

/// Searches `vehicle` against `others` at heuristic weight `weight` (>= 1) within `budget`
/// expansions. Deterministic.
VehicleOutcome search_vehicle(const VehicleWorld& vehicle, const Reserved& others, double weight,
                              int budget);

}  // namespace fleetbed::search
