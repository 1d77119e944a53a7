#pragma once
/// \file chomp_problem.h
/// Private: the constant data of one multi-vehicle CHOMP run (built once from the
/// scenario) and the stacked trajectory xi it optimises.

#include "fleetbed/scenario/scenario.h"
#include "plan/chomp_costs.h"
#include "plan/chomp_footprint.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace fleetbed {

/// All vehicles' free waypoints stacked: column r * n + (k - 1) holds waypoint k of
/// vehicle r (k = 1 ... n), metres.
using Waypoints = Eigen::Matrix2Xd;

/// Everything a run needs that does not change while it runs (STYLE.md item 4).
struct ChompProblem {
  int vehicles = 0;
  int waypoints = 0;          ///< n, free waypoints per vehicle
  double dt = 1.0;            ///< s between waypoints
  double metric_scale = 1.0;  ///< s of the metric: 1 / (dt^2 (count + 1))
  PlannerParams params;
  std::vector<Vec2> starts;
  std::vector<Vec2> goals;
  std::vector<double> start_headings;  ///< rad
  std::vector<double> goal_headings;   ///< rad
  /// Per vehicle: the start and goal headings are planned for (params.endpoint_headings and
  /// a car-like model with a finite turning radius).
  std::vector<bool> endpoint_headings;
  /// Per vehicle: fixed virtual waypoints q_{-1} = start - d h_start and q_{n+2} = goal +
  /// d h_goal, d the nominal step (route length / (n + 1)); used where endpoint_headings.
  std::vector<Vec2> before_start;
  std::vector<Vec2> after_goal;
  std::vector<Footprint> footprints;
  std::vector<double> curvature_limits;  ///< 1/m tolerated by the curvature term; inf = none
  std::vector<double> speed_limits;      ///< m/s tolerated by the speed-limit term
  std::vector<Obstacle> obstacles;
  std::vector<double> obstacle_reach;  ///< m, radius around each obstacle's centre holding it
  CostShape obstacle_cost;
  CostShape interference_cost;
  double pair_cutoff = 0.0;  ///< m between reference points beyond which a pair costs nothing
  double grid_cell = 0.0;    ///< m, pair-search cell
  std::vector<std::vector<Vec2>> routes;  ///< initial polylines for InitialTrajectory::route

  /// Column of waypoint k (1 ... n) of vehicle r in Waypoints.
  int column(int r, int k) const { return r * waypoints + k - 1; }
  /// Waypoint k (0 ... n + 1) of vehicle r: the start, a free waypoint or the goal.
  Vec2 point(const Waypoints& xi, int r, int k) const {
    if (k <= 0) return starts[static_cast<size_t>(r)];
    if (k > waypoints) return goals[static_cast<size_t>(r)];
    return xi.col(column(r, k));
  }
};

/// Builds the problem from a scenario, or returns why it cannot be planned (bad counts,
/// non-finite numbers, non-positive eta, no vehicles, ...).
std::optional<std::string> build_problem(const Scenario& scenario, ChompProblem& problem);

/// The initial trajectory chosen by params.initial (thesis: every waypoint at the start).
Waypoints initial_waypoints(const ChompProblem& problem);

/// Unit heading direction at every free waypoint (chord through its neighbours; the
/// previous heading where the chord is too short), one column per waypoint like xi.
/// The footprint discs are placed along it; the terms treat it as fixed (J = I).
void waypoint_directions(const ChompProblem& problem, const Waypoints& xi, Waypoints& directions);

}  // namespace fleetbed
