#include "fleetbed/plan/search_planner.h"

#include "plan/search_priorities.h"
#include "plan/search_problem.h"
#include "plan/search_space.h"
#include "plan/search_vehicle.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numeric>
#include <optional>
#include <queue>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace fleetbed {

namespace {

using search::CarCurves;
using search::CollisionWorld;
using search::GearMotion;
using search::GridDistance;
using search::Motion;
using search::Reservation;
using search::Reserved;
using search::Samples;
using search::VehicleOutcome;
using search::VehicleProblem;

// m between the nodes of the static world's clearance field.
constexpr double kFieldSpacing = 0.1;

}  // namespace

PlanResult plan_search(const Scenario& scenario, const SearchParams& sp) {
  return search::plan_search_traced(scenario, sp, nullptr);
}

PlanResult search::plan_search_traced(const Scenario& scenario, const SearchParams& sp,
                                      search::FleetOutcome* diagnostics) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  if (auto problem = search::settings_problem(scenario, sp)) {
    result.status = PlannerStatus::invalid_input;
    result.message = *problem;
    return result;
  }
  if (sp.max_total_expansions < 1) {
    result.status = PlannerStatus::invalid_input;
    result.message = "search planner settings out of range: max_total_expansions < 1";
    return result;
  }
  const std::size_t count = scenario.vehicles.size();
  const double dt = search::fleet_dt(scenario, sp);
  const Bounds area = search::search_area(scenario);
  const auto hold_samples = static_cast<std::size_t>(std::max(1.0, std::ceil(sp.start_hold / dt)));
  std::vector<VehicleProblem> problems;
  for (const VehicleSpec& v : scenario.vehicles)
    problems.push_back(search::vehicle_problem(scenario, v, sp, dt, area));
  // Longest trips first (their shortest car curve), ties in the scenario's order.
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<double> trip(count);
  for (std::size_t i = 0; i < count; ++i)
    trip[i] = CarCurves(problems[i].radius, problems[i].can_reverse())
                  .distance(scenario.vehicles[i].start, scenario.vehicles[i].goal);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return trip[a] > trip[b]; });

  // The static world of every vehicle, and its grid heuristic, built once for all orders.
  double reach = 0.0;
  for (const VehicleSpec& v : scenario.vehicles)
    reach = std::max(reach, v.model.bounding_radius() + sp.obstacle_clearance);
  const search::ClearanceField field(scenario.world, area, reach + 0.5, kFieldSpacing);
  std::vector<std::unique_ptr<CollisionWorld>> worlds(count);
  std::vector<std::unique_ptr<GridDistance>> grids(count);
  std::vector<bool> tight(count, false);
  for (std::size_t i = 0; i < count; ++i) {
    const VehicleSpec& v = scenario.vehicles[i];
    worlds[i] = std::make_unique<CollisionWorld>(scenario.world, area, v.model, &field,
                                                 sp.obstacle_clearance, sp.vehicle_clearance);
    tight[i] = !worlds[i]->static_free_exact(v.start) || !worlds[i]->static_free_exact(v.goal);
    grids[i] =
        std::make_unique<GridDistance>(*worlds[i], v.model, v.goal.position(), problems[i].cell);
  }

  // One vehicle against the others: a greedier search with the rest of the budget when the
  // first one runs out, the blockers of both charged.
  const search::VehicleSearchFn search = [&](std::size_t i, const Reserved& others, int budget) {
    const search::VehicleWorld vehicle{&problems[i], worlds[i].get(), tight[i], grids[i].get()};
    const int first = std::min(sp.first_expansions, budget);
    VehicleOutcome outcome = search::search_vehicle(vehicle, others, sp.heuristic_weight, first);
    if (outcome.exhausted && sp.retry_weight > 0.0 && outcome.expansions <= budget) {
      VehicleOutcome retry =
          search::search_vehicle(vehicle, others, sp.retry_weight, budget - outcome.expansions);
      retry.expansions += outcome.expansions;
      for (std::size_t e = 0; e < retry.blocked.size(); ++e) {
        retry.blocked[e] += outcome.blocked[e];
        retry.parked[e] += outcome.parked[e];
      }
      if (!retry.samples) retry.reason = "no path within " + std::to_string(budget) + " expansions";
      outcome = std::move(retry);
    }
    return outcome;
  };
  search::FleetOutcome fleet = search::plan_in_priority(scenario, sp, order, hold_samples, search);
  result.iterations = static_cast<int>(std::min<long>(fleet.expansions, INT_MAX));
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!fleet.failures.empty()) {
    result.status = PlannerStatus::failed;
    result.message = "search planner found no plan";
    if (fleet.total_exhausted)
      result.message += " within max_total_expansions (" + std::to_string(sp.max_total_expansions) +
                        ") over " + std::to_string(fleet.orders.size()) + " priority orders";
    result.message += " for";
    for (std::size_t f = 0; f < fleet.failures.size(); ++f)
      result.message += (f ? "; " : " ") + scenario.vehicles[fleet.failures[f].vehicle].name +
                        " (" + fleet.failures[f].reason + ")";
    if (diagnostics) *diagnostics = std::move(fleet);
    return result;
  }
  const std::vector<std::optional<Samples>>& planned = fleet.planned;
  for (std::size_t i = 0; i < count; ++i) {
    Trajectory tr;
    tr.vehicle = scenario.vehicles[i].name;
    tr.dt = dt;
    const Samples& s = *planned[i];
    for (const Pose& pose : s.poses) tr.points.push_back(pose.position());
    tr.gears.assign(s.gears.begin() + 1, s.gears.end());
    if (tr.points.size() < 2) {  // already at the goal: one segment standing still
      tr.points.push_back(tr.points.back());
      tr.gears.push_back(Gear::forward);
    }
    if (!tr.has_reverse()) tr.gears.clear();
    tr.end_headings =
        EndHeadings{scenario.vehicles[i].start.heading, scenario.vehicles[i].goal.heading};
    result.trajectories.push_back(std::move(tr));
  }
  result.status = PlannerStatus::converged;
  result.message = "search planner: " + std::to_string(fleet.expansions) + " expansions";
  if (diagnostics) *diagnostics = std::move(fleet);
  return result;
}

}  // namespace fleetbed
