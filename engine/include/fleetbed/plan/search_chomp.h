#pragma once
/// \file search_chomp.h
/// The search-then-CHOMP planner: plan_search() finds a car-feasible, deconflicted plan; a
/// multi-vehicle CHOMP stage then pushes its paths apart and away from obstacles while every
/// iterate stays feasible by design: each sample moves only along its search path's normal,
/// the timing of every sample is kept, the samples near every rest (start, wait, cusp, goal)
/// stay where the search put them, and the step of each stretch between cusps is shortened
/// until its curvature, speed and acceleration stay within bounds. Every accepted iterate is
/// judged by check_plan(); the best one it accepts is returned, at worst the search plan.
/// docs/planner.md, "Search then CHOMP".

#include "fleetbed/plan/plan_result.h"
#include "fleetbed/plan/search_planner.h"
#include "fleetbed/scenario/scenario.h"

#include <vector>

namespace fleetbed {

/// Settings of the CHOMP stage. Lengths in metres. The cost shapes (obstacle and
/// interference cost, ranges, safety_margin) are the scenario's `planner:` ones; these are
/// the stage's own. `fleetbed run --planner search-chomp` uses the defaults.
struct RefineParams {
  int max_iterations = 60;         ///< objective evaluations after the start, at most
  double smoothness_weight = 1.0;  ///< lambda, of the CHOMP smoothness term
  double obstacle_weight = 1.0;    ///< of the obstacle term (walls included)
  /// mu of the interference term, per second of plan: the term is summed per sample, so it
  /// is weighted by mu x dt to weigh as much as the arc-length-weighted obstacle term.
  double interference_weight = 1.0;
  double max_step = 0.02;  ///< m, the largest move of any sample per iteration (trust region)
  double min_step = 1e-3;  ///< m: the trust region shrinking below this stops the iteration
  /// Accepted iterates in a row without a better checker-accepted plan that stop the iteration.
  int patience = 12;
  /// A sample moves only where both its segments are at least this share of the slower of
  /// the vehicle's speed limits (forward, reverse) fast: the ramps out of and into every rest
  /// stay the search's.
  double free_speed_fraction = 0.3;
  /// Curvature bound of every moved stretch: the rear axle on at least this many times R_min
  /// (or the search plan's own curvature there, where that is tighter); the search's, so
  /// that the tracker keeps half its lock in hand here too.
  double turn_radius_factor = 2.0;
  double speed_fraction = 0.95;  ///< segment speeds within this share of the gear's limit
  double accel_fraction = 0.9;   ///< speed changes within this share of max_accel
  int max_halvings = 6;          ///< a stretch's step is halved at most this often, then dropped
};

/// The smallest gaps of a plan (m), over every sample: between two vehicles' footprints at
/// the same sample, and between a footprint and an obstacle or the world's bounds.
/// Infinity where there is nothing to measure. A vehicle whose trajectory has ended stands at
/// its goal.
struct PlanGaps {
  double vehicle = 0.0;
  double obstacle = 0.0;
  /// The smaller of the two: the measure the CHOMP stage maximises among accepted plans.
  double smallest() const { return vehicle < obstacle ? vehicle : obstacle; }
};

/// Measures `plan` (one trajectory per vehicle of `scenario`, in its order; footprints
/// facing waypoint_headings()).
PlanGaps plan_gaps(const Scenario& scenario, const std::vector<Trajectory>& plan);

/// The CHOMP stage alone: refines `start` (a plan of `scenario` that check_plan() accepts,
/// one trajectory per vehicle at one dt, as plan_search() returns) and returns the best
/// plan the checker accepts by PlanGaps::smallest() (ties: the larger sum of both gaps), at
/// worst `start` itself. Status converged when the stop rule fired (trust region below
/// min_step or `patience` accepted iterates without a better plan), max_iterations
/// otherwise; invalid_input when `start` is not a plan of the scenario or not accepted by the
/// checker. `iterations` counts the CHOMP iterations, `history` holds one record per
/// objective evaluation. Deterministic.
PlanResult refine_plan(const Scenario& scenario, const PlanResult& start,
                       const RefineParams& params = {});

/// plan_search(scenario, search) then refine_plan(): a search that fails returns its own
/// result (status and message). The message says how many CHOMP iterations ran, which one
/// was returned and the gaps before and after.
PlanResult plan_search_chomp(const Scenario& scenario, const SearchParams& search = {},
                             const RefineParams& params = {});

}  // namespace fleetbed
