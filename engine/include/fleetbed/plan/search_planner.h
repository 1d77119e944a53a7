#pragma once
/// \file search_planner.h
/// The search planner: a space-time hybrid A* per vehicle over the car's motion (arcs of
/// turn_radius_factor x R_min left and right and straight, forward and reverse, each from
/// rest or cruise, accelerating and braking at accel_fraction of max_accel, and waiting),
/// prioritised across the fleet, the order learnt from failures (a vehicle that fails is
/// planned before the vehicles that blocked it next time). Each vehicle is planned against the
/// static world and against the vehicles planned before it at the same time; a vehicle that has
/// arrived stays at its goal, and vehicles not yet planned stand at their starts for
/// SearchParams::start_hold. Every path returned has its curvature ramped where it changes
/// (SearchParams::curvature_ramp), so that its bodies turn where a car's turn.
/// docs/planner.md, "The search planner".

#include "fleetbed/plan/plan_result.h"
#include "fleetbed/scenario/scenario.h"

namespace fleetbed {

/// Settings of the search planner. Lengths in metres, times in seconds. The defaults are
/// the planner's; `fleetbed run --planner search` uses them as they are.
struct SearchParams {
  double cruise_speed_fraction = 0.8;  ///< of max_speed forward, max_reverse_speed in reverse
  /// Share of max_accel the plan's speed changes at, at most: every stretch between rests
  /// (start, wait, cusp, goal) starts and ends at rest.
  double accel_fraction = 0.5;
  /// Arcs are planned with the rear axle on this many times R_min (>= 1), so that the
  /// tracker keeps steering in hand (at 2, half the lock) to correct its errors; the body
  /// centre's radius follows. Measured on CL-CBS instances and the generators
  /// (docs/planner.md): at 1.15 most vehicles timed out beside their goals.
  double turn_radius_factor = 2.0;
  /// Where a plan's curvature changes it ramps over this many times the path a car cruising
  /// at the plan's speed needs to turn its steering, at max_steer_rate, from one of the
  /// plan's arcs to the opposite one (curvature ramps, docs/planner.md; 0: none). At 3 a car
  /// of the clcbs or agv model in Box2D keeps its footprint within 0.10 m of the plan's on
  /// turns where it strays 0.25-0.35 m without ramps; longer ramps gain nothing more.
  double curvature_ramp = 3.0;
  /// A vehicle whose path comes too near an obstacle or wall once its curvature is ramped
  /// keeps it, at the longest ramp that is clear (or none), and searches on this many
  /// expansions for a path that is clear with the whole ramp.
  int ramp_expansions = 1000;
  /// Every plan ends in a straight this many times the scenario's tracker.lookahead (l_min)
  /// long: pure pursuit, its lookahead on that straight as the car brakes, stops on the line
  /// instead of cutting the last arc beside the goal. 0: the shot ends as it may.
  double goal_straight_lookaheads = 0.0;
  double sample_motion = 0.05;       ///< m, largest motion of any footprint point per sample
  double vehicle_clearance = 0.3;    ///< m, smallest footprint gap to another vehicle
  double obstacle_clearance = 0.1;   ///< m, smallest footprint gap to an obstacle or wall
  double reverse_cost_factor = 1.5;  ///< cost per metre reversed, against 1 forward
  double cusp_cost = 3.0;            ///< m of cost added at every change of gear
  double cusp_dwell = 1.0;           ///< s standing still at a cusp to change gear
  double wait_duration = 0.5;        ///< s, the wait primitive
  /// s a vehicle not planned yet is taken to stand at its start: those planned before it
  /// keep off its start until then, and its own search must leave before they come.
  double start_hold = 5.0;
  /// Each vehicle's A* orders its open states by g + heuristic_weight x h (>= 1): above 1 it
  /// expands far fewer states, and a plan it returns costs at most this many times the
  /// cheapest in the search's own terms.
  double heuristic_weight = 1.5;
  /// A vehicle that finds no plan within first_expansions at heuristic_weight searches
  /// again at retry_weight (>= heuristic_weight; 0: never) with the rest of max_expansions.
  double retry_weight = 3.0;
  int first_expansions = 2000;  ///< of max_expansions, the first search's share
  int heading_bins = 48;        ///< heading cells of the closed set per turn
  /// per vehicle and attempt: the search budget, both weights together
  int max_expansions = 20000;
  int max_order_attempts = 4;  ///< priority orders tried before giving up
  /// Expansions over every vehicle and every priority order together: the planner fails
  /// (naming this setting) rather than search longer, so that no plan takes without bound.
  long max_total_expansions = 200000;
  /// A vehicle that ran out of max_expansions with no other vehicle in its way (so that no
  /// priority order helps it) searches once more with this budget (<= max_expansions: never).
  int boost_expansions = 80000;
  int shot_interval = 5;      ///< try the analytic Reeds-Shepp shot every this many expansions
  bool allow_reverse = true;  ///< false: forward motion only, Dubins heuristic and shot
};

/// Plans every car-like vehicle of the scenario (see the file comment). Status converged
/// with one trajectory per vehicle at one uniform dt (speeds within cruise_speed_fraction
/// of max_speed forward and of max_reverse_speed in reverse, curvature within kappa_max between
/// cusps, speed changing at most accel_fraction x max_accel from rest to rest, ending exactly
/// at the goal pose, `gears` and `end_headings` set); failed with a message that names the
/// vehicles and why (budget exhausted, start or goal blocked) when no plan is found;
/// invalid_input for point models or bad settings. Deterministic: the same input gives the
/// same plan.
PlanResult plan_search(const Scenario& scenario, const SearchParams& params = {});

}  // namespace fleetbed
