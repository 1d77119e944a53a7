#pragma once
/// \file chomp_terms.h
/// Private: the terms of the objective U = F_obs + lambda F_smooth + mu F_int + rho F_curv
/// (DESIGN.md, Planner), each returning its cost and writing its gradient with respect to
/// the free waypoints. Footprint headings come in as `directions` and are held fixed.

#include "fleetbed/core/uniform_grid.h"
#include "plan/chomp_problem.h"

#include <vector>

namespace fleetbed {

/// A workspace cost and its gradient with respect to the point that moves.
struct WorkspaceCost {
  double value = 0.0;
  Vec2 gradient = Vec2::Zero();
};

/// Cost of every obstacle at a disc of `radius` centred at `x` (surface mode: signed
/// distance to the surface minus radius and margin; center mode: distance to the centre).
WorkspaceCost obstacle_workspace_cost(const ChompProblem& problem, const Vec2& x, double radius);

/// Obstacle cost of vehicle r's footprint at `position` along unit `direction`, summed over
/// its discs; gradient with respect to `position` (direction held).
WorkspaceCost footprint_obstacle_cost(const ChompProblem& problem, int r, const Vec2& position,
                                      const Vec2& direction);

/// Interference cost of vehicles r and s at the given positions and unit directions,
/// summed over all pairs of their discs; gradient with respect to r's position (the
/// gradient with respect to s's position is its negative).
WorkspaceCost pair_interference_cost(const ChompProblem& problem, int r, const Vec2& position_r,
                                     const Vec2& direction_r, int s, const Vec2& position_s,
                                     const Vec2& direction_s);

/// F_smooth = s/2 sum_{t=0..n} |q_{t+1} - q_t|^2 (thesis eq. 3.2-3.9), plus, for vehicles
/// with endpoint headings, the second differences through the virtual waypoints before the
/// start and after the goal; exact gradient A xi + b.
double smoothness_term(const ChompProblem& problem, const Waypoints& xi, Waypoints& gradient);

/// What the endpoint second differences add to the first and last diagonal entries of a
/// vehicle's metric block (per axis) when its endpoint headings are planned.
double endpoint_metric_extra(const ChompProblem& problem);

/// F_obs = sum_t c(q_t) |v_t| dt with the CHOMP functional gradient |v| (P grad c - c kappa)
/// (thesis eq. 3.10, 3.11). Waypoints slower than params.min_speed are skipped.
double obstacle_term(const ChompProblem& problem, const Waypoints& xi, const Waypoints& directions,
                     Waypoints& gradient);

/// Reusable buffers of the interference term.
struct InterferenceScratch {
  ClosePairFinder grid;
  std::vector<Vec2> positions;
  std::vector<IndexPair> pairs;
  long long pair_count = 0;  ///< close pairs seen in the last call
};

/// F_int between vehicles at the same time index (thesis 3.3.1), method `unit` (exact
/// gradient of sum c(d), eq. 3.16-3.18) or `obstacle` (functional gradient, eq. 3.19, in
/// the frame params.interference_frame says), plus the deliberate side bias of
/// params.interference_side_bias (not a gradient of any cost; see docs/planner.md).
double interference_term(const ChompProblem& problem, const Waypoints& xi,
                         const Waypoints& directions, InterferenceScratch& scratch,
                         Waypoints& gradient);

/// Menger curvature of (a, b, c) (1/m, signed) and its gradient with respect to each point.
struct MengerGradient {
  double curvature = 0.0;
  Vec2 d_a = Vec2::Zero();
  Vec2 d_b = Vec2::Zero();
  Vec2 d_c = Vec2::Zero();
  bool defined = false;  ///< false when two points (nearly) coincide; gradients are then zero
};
MengerGradient menger_curvature_gradient(const Vec2& a, const Vec2& b, const Vec2& c);

/// |kappa| of the arc that leaves `from` along the unit `heading` and passes through `to`
/// (the plan measure's tangent_arc_curvature, 2 |sin alpha| / d, while `to` lies ahead; behind
/// it 2 (1 - cos alpha) / d, which is at least the measure's 2 / d and grows towards straight
/// behind), 1/m, and its gradient with respect to `to`.
struct TangentArcGradient {
  double curvature = 0.0;
  Vec2 d_to = Vec2::Zero();
  bool defined = false;  ///< false when `to` (nearly) coincides with `from`; gradient then zero
};
TangentArcGradient tangent_arc_gradient(const Vec2& from, const Vec2& heading, const Vec2& to);

/// F_curv = sum over free waypoints of 1/2 max(0, |kappa_t| - kappa_limit)^2 with kappa_t
/// the Menger curvature of (q_{t-1}, q_t, q_{t+1}); exact gradient. With endpoint headings
/// the sum also holds the start and the goal: the arc tangent to the start heading through
/// the first waypoint that moved away from the start, and the arc tangent to the goal
/// heading through the last waypoint that differs from the goal (tangent_arc_gradient):
/// the curvatures the plan measure gives waypoints 0 and n + 1 (docs/planner.md).
double curvature_term(const ChompProblem& problem, const Waypoints& xi, Waypoints& gradient);

/// F_speed = sum over every step of 1/2 max(0, |q_{t+1} - q_t| / dt - v_max)^2 (m^2/s^2),
/// v_max the vehicle model's max_speed; exact gradient.
double speed_term(const ChompProblem& problem, const Waypoints& xi, Waypoints& gradient);

}  // namespace fleetbed
