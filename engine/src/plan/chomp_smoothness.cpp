#include "plan/chomp_terms.h"

namespace fleetbed {

// Thesis eq. 3.2-3.9: F_smooth = s/2 sum_{t=0..n} |q_{t+1} - q_t|^2 with s the metric
// scale, so that its gradient is exactly A xi + b with the metric A of the update.
// With endpoint headings (car-like vehicles) F_smooth also holds the second differences
// through the fixed virtual waypoints q_{-1} and q_{n+2}: s/2 |q_{-1} - 2 q_0 + q_1|^2 and
// s/2 |q_n - 2 q_{n+1} + q_{n+2}|^2, i.e. s/2 |q_1 - (2 q_0 - q_{-1})|^2 and likewise at the
// goal. They pull the first and last steps along the start and goal headings and add s to
// the first and last diagonal entries of A (endpoint_metric_extra).
double smoothness_term(const ChompProblem& problem, const Waypoints& xi, Waypoints& gradient) {
  const double s = problem.metric_scale;
  const int n = problem.waypoints;
  gradient.setZero(2, xi.cols());
  double sum = 0.0;
  for (int r = 0; r < problem.vehicles; ++r) {
    for (int k = 0; k <= n; ++k)
      sum += (problem.point(xi, r, k + 1) - problem.point(xi, r, k)).squaredNorm();
    for (int k = 1; k <= n; ++k)
      gradient.col(problem.column(r, k)) =
          s * (2.0 * problem.point(xi, r, k) - problem.point(xi, r, k - 1) -
               problem.point(xi, r, k + 1));
    if (!problem.endpoint_headings[static_cast<size_t>(r)]) continue;
    const size_t i = static_cast<size_t>(r);
    const Vec2 lead_in =
        problem.point(xi, r, 1) - (2.0 * problem.starts[i] - problem.before_start[i]);
    const Vec2 lead_out =
        problem.point(xi, r, n) - (2.0 * problem.goals[i] - problem.after_goal[i]);
    sum += lead_in.squaredNorm() + lead_out.squaredNorm();
    gradient.col(problem.column(r, 1)) += s * lead_in;
    gradient.col(problem.column(r, n)) += s * lead_out;
  }
  return 0.5 * s * sum;
}

double endpoint_metric_extra(const ChompProblem& problem) { return problem.metric_scale; }

}  // namespace fleetbed
