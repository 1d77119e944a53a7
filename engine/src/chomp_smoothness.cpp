#include "chomp_terms.h"

namespace fleetbed {

// Thesis eq. 3.2-3.9: F_smooth = s/2 sum_{t=0..n} |q_{t+1} - q_t|^2 with s the metric
// scale, so that its gradient is exactly A xi + b with the metric A of the update.
double smoothness_term(const ChompProblem& problem, const Waypoints& xi, Waypoints& gradient) {
  const double s = problem.metric_scale;
  const int n = problem.waypoints;
  gradient.setZero(2, xi.cols());
  double sum = 0.0;
  for (int r = 0; r < problem.vehicles; ++r) {
    for (int k = 0; k <= n; ++k) sum += (problem.point(xi, r, k + 1) - problem.point(xi, r, k)).squaredNorm();
    for (int k = 1; k <= n; ++k)
      gradient.col(problem.column(r, k)) =
          s * (2.0 * problem.point(xi, r, k) - problem.point(xi, r, k - 1) - problem.point(xi, r, k + 1));
  }
  return 0.5 * s * sum;
}

}  // namespace fleetbed
