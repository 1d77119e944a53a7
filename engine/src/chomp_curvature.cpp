#include "chomp_terms.h"

#include <cmath>

namespace fleetbed {

// Menger curvature kappa = 2 S / (|ab| |bc| |ca|) with S = (b - a) x (c - a) twice the
// signed area. dS/da = J(b - c), dS/db = J(c - a), dS/dc = J(a - b) with J(v) = (v_y, -v_x);
// d log(denominator)/da = (a - b)/|ab|^2 + (a - c)/|ca|^2, and so on.
MengerGradient menger_curvature_gradient(const Vec2& a, const Vec2& b, const Vec2& c) {
  MengerGradient m;
  const Vec2 ab = b - a;
  const Vec2 bc = c - b;
  const Vec2 ca = a - c;
  const double lab2 = ab.squaredNorm();
  const double lbc2 = bc.squaredNorm();
  const double lca2 = ca.squaredNorm();
  const double tiny = 1e-18;
  if (lab2 < tiny || lbc2 < tiny || lca2 < tiny) return m;
  const double denominator = std::sqrt(lab2 * lbc2 * lca2);
  const double area2 = ab.x() * (c - a).y() - ab.y() * (c - a).x();
  m.curvature = 2.0 * area2 / denominator;
  const auto perp = [](const Vec2& v) { return Vec2(v.y(), -v.x()); };
  const double k = m.curvature;
  m.d_a = 2.0 * perp(b - c) / denominator - k * ((a - b) / lab2 + (a - c) / lca2);
  m.d_b = 2.0 * perp(c - a) / denominator - k * ((b - a) / lab2 + (b - c) / lbc2);
  m.d_c = 2.0 * perp(a - b) / denominator - k * ((c - a) / lca2 + (c - b) / lbc2);
  m.defined = true;
  return m;
}

// The turning-radius term: zero while |kappa| <= kappa_limit, quadratic in the excess.
double curvature_term(const ChompProblem& problem, const Waypoints& xi, Waypoints& gradient) {
  gradient.setZero(2, xi.cols());
  const int n = problem.waypoints;
  double cost = 0.0;
  for (int r = 0; r < problem.vehicles; ++r) {
    const double limit = problem.curvature_limits[static_cast<size_t>(r)];
    if (!std::isfinite(limit)) continue;
    for (int k = 1; k <= n; ++k) {
      const MengerGradient m =
          menger_curvature_gradient(problem.point(xi, r, k - 1), problem.point(xi, r, k), problem.point(xi, r, k + 1));
      if (!m.defined) continue;
      const double excess = std::abs(m.curvature) - limit;
      if (excess <= 0.0) continue;
      cost += 0.5 * excess * excess;
      const double factor = m.curvature > 0.0 ? excess : -excess;
      if (k - 1 >= 1) gradient.col(problem.column(r, k - 1)) += factor * m.d_a;
      gradient.col(problem.column(r, k)) += factor * m.d_b;
      if (k + 1 <= n) gradient.col(problem.column(r, k + 1)) += factor * m.d_c;
    }
    if (!problem.endpoint_headings[static_cast<size_t>(r)]) continue;
    // The start (q_{-1}, q_0, q_1) and the goal (q_n, q_{n+1}, q_{n+2}): only q_1 and q_n move.
    const size_t i = static_cast<size_t>(r);
    const MengerGradient at_start = menger_curvature_gradient(problem.before_start[i], problem.starts[i], problem.point(xi, r, 1));
    const MengerGradient at_goal = menger_curvature_gradient(problem.point(xi, r, n), problem.goals[i], problem.after_goal[i]);
    if (at_start.defined) {
      const double excess = std::abs(at_start.curvature) - limit;
      if (excess > 0.0) {
        cost += 0.5 * excess * excess;
        gradient.col(problem.column(r, 1)) += (at_start.curvature > 0.0 ? excess : -excess) * at_start.d_c;
      }
    }
    if (at_goal.defined) {
      const double excess = std::abs(at_goal.curvature) - limit;
      if (excess > 0.0) {
        cost += 0.5 * excess * excess;
        gradient.col(problem.column(r, n)) += (at_goal.curvature > 0.0 ? excess : -excess) * at_goal.d_a;
      }
    }
  }
  return cost;
}

}  // namespace fleetbed
