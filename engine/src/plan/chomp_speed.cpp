#include "plan/chomp_terms.h"

namespace fleetbed {

// The speed limit: zero while a step stays within max_speed * dt, quadratic in the excess
// speed. d|q_{t+1} - q_t| / dq_{t+1} = u (the step's unit vector), / dq_t = -u.
double speed_term(const ChompProblem& problem, const Waypoints& xi, Waypoints& gradient) {
  gradient.setZero(2, xi.cols());
  const int n = problem.waypoints;
  double cost = 0.0;
  for (int r = 0; r < problem.vehicles; ++r) {
    const double limit = problem.speed_limits[static_cast<size_t>(r)];
    for (int k = 0; k <= n; ++k) {
      const Vec2 step = problem.point(xi, r, k + 1) - problem.point(xi, r, k);
      const double length = step.norm();
      const double excess = length / problem.dt - limit;
      if (excess <= 0.0 || length == 0.0) continue;
      cost += 0.5 * excess * excess;
      const Vec2 g = excess / problem.dt * (step / length);
      if (k + 1 <= n) gradient.col(problem.column(r, k + 1)) += g;
      if (k >= 1) gradient.col(problem.column(r, k)) -= g;
    }
  }
  return cost;
}

}  // namespace fleetbed
