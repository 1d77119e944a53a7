#include "plan/chomp_terms.h"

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

// The tangent arc (tangent_arc_curvature in geometry.h, the plan measure at a plan's ends):
// with c = to - from, d = |c|, h the unit heading and n = (-h_y, h_x) its left normal, the
// circle tangent to h at `from` through `to` has kappa = 2 (h x c) / d^2 = 2 sin(alpha) / d, so
// d kappa / d c = 2 n / d^2 - 2 kappa c / d^2. Behind (h . c < 0) the measure holds its 90 deg
// bound 2 / d; here |kappa| = 2 (1 - cos alpha) / d = 2 / d - 2 (h . c) / d^2 instead, equal at
// 90 deg and growing to 4 / d straight behind, so that a waypoint behind the car is pulled
// round to the front, not only pushed farther back. Never below the measure's |kappa|.
TangentArcGradient tangent_arc_gradient(const Vec2& from, const Vec2& heading, const Vec2& to) {
  TangentArcGradient arc;
  const Vec2 c = to - from;
  const double d2 = c.squaredNorm();
  if (d2 < 1e-24) return arc;
  const double along = heading.dot(c);
  if (along >= 0.0) {
    const Vec2 normal(-heading.y(), heading.x());
    const double kappa = 2.0 * normal.dot(c) / d2;
    const Vec2 d_kappa = (2.0 * normal - 2.0 * kappa * c) / d2;
    arc.curvature = std::abs(kappa);
    arc.d_to = kappa < 0.0 ? Vec2(-d_kappa) : d_kappa;
  } else {
    const double d = std::sqrt(d2);
    arc.curvature = 2.0 / d - 2.0 * along / d2;
    arc.d_to = -2.0 * c / (d2 * d) - 2.0 * heading / d2 + 4.0 * along * c / (d2 * d2);
  }
  arc.defined = true;
  return arc;
}

// A waypoint closer than this to an end (m) is the vehicle still standing there; the plan
// measure (trajectory.cpp, end_curvatures) uses the same distance.
constexpr double kStandingStill = 1e-9;

// The turning-radius term: zero while |kappa| <= kappa_limit, quadratic in the excess.
double curvature_term(const ChompProblem& problem, const Waypoints& xi, Waypoints& gradient) {
  gradient.setZero(2, xi.cols());
  const int n = problem.waypoints;
  double cost = 0.0;
  for (int r = 0; r < problem.vehicles; ++r) {
    const double limit = problem.curvature_limits[static_cast<size_t>(r)];
    if (!std::isfinite(limit)) continue;
    for (int k = 1; k <= n; ++k) {
      const MengerGradient m = menger_curvature_gradient(
          problem.point(xi, r, k - 1), problem.point(xi, r, k), problem.point(xi, r, k + 1));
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
    // The start: the arc tangent to the start heading through the first waypoint that moved
    // away (the plan measure's choice, end_curvatures). The goal: with goal_heading_arc the
    // same arc driven backwards from the goal through the last waypoint that differs from it;
    // otherwise the Menger curvature of (q_n, q_{n+1}, q_{n+2}), about half of that arc.
    // Only a free waypoint has a gradient.
    const size_t i = static_cast<size_t>(r);
    const auto add_arc = [&](const Vec2& end, double heading, int k) {
      const TangentArcGradient arc = tangent_arc_gradient(
          end, Vec2(std::cos(heading), std::sin(heading)), problem.point(xi, r, k));
      const double excess = arc.curvature - limit;
      if (!arc.defined || excess <= 0.0) return;
      cost += 0.5 * excess * excess;
      if (k >= 1 && k <= n) gradient.col(problem.column(r, k)) += excess * arc.d_to;
    };
    for (int k = 1; k <= n + 1; ++k)
      if ((problem.point(xi, r, k) - problem.starts[i]).norm() > kStandingStill) {
        add_arc(problem.starts[i], problem.start_headings[i], k);
        break;
      }
    if (problem.params.goal_heading_arc) {
      for (int k = n; k >= 0; --k)
        if ((problem.point(xi, r, k) - problem.goals[i]).norm() > kStandingStill) {
          add_arc(problem.goals[i], problem.goal_headings[i] + kPi, k);
          break;
        }
      continue;
    }
    const MengerGradient at_goal =
        menger_curvature_gradient(problem.point(xi, r, n), problem.goals[i], problem.after_goal[i]);
    const double excess = std::abs(at_goal.curvature) - limit;
    if (at_goal.defined && excess > 0.0) {
      cost += 0.5 * excess * excess;
      gradient.col(problem.column(r, n)) +=
          (at_goal.curvature > 0.0 ? excess : -excess) * at_goal.d_a;
    }
  }
  return cost;
}

}  // namespace fleetbed
