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
  /// Null, or the same world at the smaller clearance a vehicle may keep within its own
  /// length of a start or goal that lies closer than obstacle_clearance to an obstacle: then
  /// every sample is tested, each against one of the two.
  const CollisionWorld* tight = nullptr;
  const GridDistance* grid = nullptr;
};

/// The clearance (m) a tight vehicle keeps near its start or goal, tested at every sample:
/// half the checker's sample_spacing (its footprints are grown by that) plus half of
/// sample_motion (how far the nearest sample may be) and a millimetre for rounding.
double tight_clearance(const Scenario& scenario, const SearchParams& sp);

/// Searches `vehicle` against `others` at heuristic weight `weight` (>= 1) within `budget`
/// expansions. Deterministic.
VehicleOutcome search_vehicle(const VehicleWorld& vehicle, const Reserved& others, double weight,
                              int budget);

}  // namespace fleetbed::search
