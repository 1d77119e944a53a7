#pragma once
/// \file chomp_costs.h
/// Private: the cost of a distance (thesis eq. 3.12, 3.13) and the CHOMP functional
/// gradient of an arc-length-weighted workspace cost (thesis eq. 3.10, 3.11, 3.19).

#include "fleetbed/core/geometry.h"
#include "fleetbed/scenario/planner_params.h"

namespace fleetbed {

/// A cost c(d) and its slope c'(d).
struct CostValue {
  double value = 0.0;
  double slope = 0.0;
};

/// Shape of a distance cost: which function and its constants.
struct CostShape {
  CostFunction function = CostFunction::cubic;
  double gain = 1.0;     ///< k of the cubic cost
  double range = 1.0;    ///< D of the cubic cost, m
  double epsilon = 1.0;  ///< epsilon of the chomp cost, m

  /// Distance (m) from which on the cost is zero.
  double reach() const { return function == CostFunction::cubic ? range : epsilon; }
};

/// Cubic cost (thesis eq. 3.12): k D/3 (1 - d/D)^3 for 0 < d < D, 0 for d >= D. Below 0
/// (inside a body, possible only for surface distances) it continues linearly with the
/// slope -k it has at 0, so that penetration is still pushed out.
CostValue cubic_cost(double d, double gain, double range);

/// CHOMP cost (thesis eq. 3.13): -d + eps/2 for d < 0, (d - eps)^2 / (2 eps) for
/// 0 <= d <= eps, 0 beyond.
CostValue chomp_cost(double d, double epsilon);

/// The cost of `shape` at distance d.
CostValue distance_cost(const CostShape& shape, double d);

/// Finite-difference motion of one waypoint: velocity and acceleration (m/s, m/s^2).
struct WaypointMotion {
  Vec2 velocity = Vec2::Zero();
  Vec2 acceleration = Vec2::Zero();
};

/// Velocity by `scheme` and acceleration (q_next - 2 q + q_prev) / dt^2.
WaypointMotion waypoint_motion(const Vec2& previous, const Vec2& current, const Vec2& next,
                               double dt, VelocityScheme scheme);

/// Curvature vector kappa = P a / |v|^2 with P = I - v^ v^T (thesis eq. 2.8, 3.11), 1/m.
/// The caller ensures |v| > 0.
Vec2 curvature_vector(const WaypointMotion& motion);

/// CHOMP functional gradient of the arc-length-weighted cost integral
/// int c(x(t)) |x'(t)| dt at one waypoint (thesis eq. 3.10 with J = I):
/// |v| (P grad_c - c kappa). The caller ensures |v| > 0.
Vec2 arc_length_functional_gradient(const WaypointMotion& motion, double cost,
                                    const Vec2& workspace_gradient);

}  // namespace fleetbed
