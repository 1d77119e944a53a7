#include "plan/chomp_terms.h"

namespace fleetbed {

WorkspaceCost obstacle_workspace_cost(const ChompProblem& problem, const Vec2& x, double radius) {
  WorkspaceCost total;
  const bool surface = problem.params.distance == DistanceMode::surface;
  const double offset = surface ? radius + problem.params.safety_margin : 0.0;
  const double reach = problem.obstacle_cost.reach();
  for (size_t i = 0; i < problem.obstacles.size(); ++i) {
    const Obstacle& o = problem.obstacles[i];
    // Cheap reject: even the obstacle's farthest point is beyond the cost's reach.
    const double to_center = (x - o.center).norm();
    if (to_center - (surface ? problem.obstacle_reach[i] : 0.0) - offset >= reach) continue;
    const Distance d = surface ? signed_distance(o, x) : center_distance(o, x);
    const CostValue c = distance_cost(problem.obstacle_cost, d.value - offset);
    total.value += c.value;
    total.gradient += c.slope * d.gradient;
  }
  return total;
}

WorkspaceCost footprint_obstacle_cost(const ChompProblem& problem, int r, const Vec2& position,
                                      const Vec2& direction) {
  const Footprint& f = problem.footprints[static_cast<size_t>(r)];
  WorkspaceCost total;
  for (size_t i = 0; i < f.offsets.size(); ++i) {
    const WorkspaceCost c = obstacle_workspace_cost(
        problem, disc_center(f, i, position, direction.x(), direction.y()), f.radius);
    total.value += c.value;
    total.gradient += c.gradient;  // the disc moves rigidly with the reference point (J = I)
  }
  return total;
}

// Thesis eq. 3.10-3.11: per free waypoint, gradient |v| (P grad c - c kappa) of the
// arc-length-weighted cost; the cost recorded is sum c |v| dt.
double obstacle_term(const ChompProblem& problem, const Waypoints& xi, const Waypoints& directions,
                     Waypoints& gradient) {
  gradient.setZero(2, xi.cols());
  if (problem.obstacles.empty()) return 0.0;
  double cost = 0.0;
  for (int r = 0; r < problem.vehicles; ++r) {
    for (int k = 1; k <= problem.waypoints; ++k) {
      const int col = problem.column(r, k);
      const WaypointMotion motion =
          waypoint_motion(problem.point(xi, r, k - 1), xi.col(col), problem.point(xi, r, k + 1),
                          problem.dt, problem.params.velocity);
      const double speed = motion.velocity.norm();
      if (!(speed >= problem.params.min_speed) || speed == 0.0)
        continue;  // no direction to project on
      const WorkspaceCost c = footprint_obstacle_cost(problem, r, xi.col(col), directions.col(col));
      if (c.value == 0.0 && c.gradient.isZero(0.0)) continue;
      gradient.col(col) += arc_length_functional_gradient(motion, c.value, c.gradient);
      cost += c.value * speed * problem.dt;
    }
  }
  return cost;
}

}  // namespace fleetbed
