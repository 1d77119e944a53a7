#pragma once
// The search planner's priorities (private): the fleet planned one vehicle at a time in a
// priority order, the order learnt from the failures (a vehicle that fails goes before the
// planned vehicles that blocked its search, Ma et al. 2019's priority-based search taken
// greedily), within a total expansion budget. docs/planner.md, "The fleet".

#include "fleetbed/plan/search_planner.h"
#include "plan/search_space.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fleetbed::search {

/// The outcome of one vehicle's search against the others.
struct VehicleOutcome {
  std::optional<Samples> samples;  ///< the plan; nullopt when none was found
  std::string reason;              ///< why not, when no samples
  int expansions = 0;
  bool exhausted = false;  ///< the budget ran out
  /// Per entry of the Reserved searched against: the motions and shots that entry rejected
  /// (the first entry that rejects a motion is charged with it).
  std::vector<long> blocked;
  std::vector<long> parked;  ///< of those, against the pose it holds after its plan's end
};

/// Searches vehicle `vehicle` against `others` (one entry per other vehicle, in the
/// scenario's order without `vehicle`) within `budget` expansions.
using VehicleSearchFn =
    std::function<VehicleOutcome(std::size_t vehicle, const Reserved& others, int budget)>;

/// A vehicle without a plan and why.
struct VehicleFailure {
  std::size_t vehicle = 0;
  std::string reason;
  bool exhausted = false;  ///< its search ran out of budget
};

/// One priority order tried and how it ended.
struct OrderRecord {
  std::vector<std::size_t> order;  ///< vehicles, first planned first
  std::size_t reused = 0;          ///< leading vehicles whose plans the previous order gave
  std::vector<VehicleFailure> failures;
  /// For the first failure: rejections per other vehicle (by scenario index), and whether
  /// that vehicle was planned (else it stood at its start).
  std::vector<long> blocked;
  std::vector<long> parked;
  std::vector<bool> blocker_planned;
};

/// The fleet's plans, or the failures of the last order tried.
struct FleetOutcome {
  std::vector<std::optional<Samples>> planned;  ///< by vehicle
  std::vector<VehicleFailure> failures;         ///< empty when every vehicle has a plan
  long expansions = 0;                          ///< over every order
  bool total_exhausted = false;                 ///< SearchParams::max_total_expansions ran out
  std::vector<OrderRecord> orders;              ///< every order tried, in turn
};

/// Plans the fleet one vehicle at a time with `search`, starting from `order` (a permutation
/// of the vehicles): a vehicle not planned yet stands at its start for `hold_samples`
/// samples, a planned one holds its last pose for ever. When a vehicle fails, the next order
/// puts it before the planned vehicles that blocked it, keeping what earlier failures taught
/// (a partial order, tie-broken by the previous order); vehicles ahead of every change keep
/// their plans. Up to `sp.max_order_attempts` orders, all within sp.max_total_expansions.
FleetOutcome plan_in_priority(const Scenario& scenario, const SearchParams& sp,
                              std::vector<std::size_t> order, std::size_t hold_samples,
                              const VehicleSearchFn& search);

/// plan_search(), and in `diagnostics` (when not null) the fleet's outcome: every order
/// tried and what blocked its first failure.
PlanResult plan_search_traced(const Scenario& scenario, const SearchParams& sp,
                              FleetOutcome* diagnostics);

}  // namespace fleetbed::search
