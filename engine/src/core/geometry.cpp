#include "fleetbed/core/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleetbed {

double detail::wrap_angle_out_of_range(double radians) {
  double a = std::fmod(radians + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a - kPi;
}

double polygon_signed_area2(const std::vector<Vec2>& points) {
  double area2 = 0.0;
  const size_t n = points.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = points[i];
    const Vec2& b = points[(i + 1) % n];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  return area2;
}

static double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

bool is_convex_polygon(const std::vector<Vec2>& points) {
  const size_t n = points.size();
  if (n < 3) return false;
  const double area2 = polygon_signed_area2(points);
  if (!(std::abs(area2) > 1e-12)) return false;
  const double sign = area2 > 0.0 ? 1.0 : -1.0;
  // Every turn must go the same way as the overall orientation, and the outline must
  // wind exactly once (turning angles sum to 2 pi), which rules out star shapes.
  double total_turn = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 e0 = points[(i + 1) % n] - points[i];
    const Vec2 e1 = points[(i + 2) % n] - points[(i + 1) % n];
    if (e0.norm() < 1e-12 || e1.norm() < 1e-12) return false;
    const double turn = cross(e0, e1);
    if (sign * turn <= 1e-12 * e0.norm() * e1.norm()) return false;
    total_turn += std::atan2(turn, e0.dot(e1));
  }
  return std::abs(std::abs(total_turn) - 2.0 * kPi) < 1e-6;
}

std::vector<Vec2> rectangle_corners(const Vec2& center, double heading, double length,
                                    double width) {
  const Vec2 u(std::cos(heading), std::sin(heading));
  const Vec2 w(-u.y(), u.x());
  const Vec2 hl = 0.5 * length * u;
  const Vec2 hw = 0.5 * width * w;
  return {center - hl - hw, center + hl - hw, center + hl + hw, center - hl + hw};
}

Obstacle Obstacle::circle(const Vec2& center, double radius) {
  Obstacle o;
  o.kind = ShapeKind::circle;
  o.center = center;
  o.radius = radius;
  return o;
}

Obstacle Obstacle::box(const Vec2& center, const Vec2& size, double angle) {
  Obstacle o;
  o.kind = ShapeKind::box;
  o.center = center;
  o.size = size;
  o.angle = angle;
  o.vertices = rectangle_corners(center, angle, size.x(), size.y());
  return o;
}

Obstacle Obstacle::polygon(std::vector<Vec2> points) {
  Obstacle o;
  o.kind = ShapeKind::polygon;
  if (polygon_signed_area2(points) < 0.0) std::reverse(points.begin(), points.end());
  Vec2 centroid = Vec2::Zero();
  for (const Vec2& p : points) centroid += p;
  if (!points.empty()) centroid /= static_cast<double>(points.size());
  o.center = centroid;
  o.vertices = std::move(points);
  return o;
}

Distance polygon_signed_distance(const std::vector<Vec2>& v, const Vec2& p) {
  // Outside: distance to the nearest edge point. Inside: minus the distance to the
  // nearest edge line (exact for convex polygons).
  const size_t n = v.size();
  bool inside = true;
  double best_outside = std::numeric_limits<double>::infinity();
  Vec2 best_outside_grad = Vec2::Zero();
  double best_inside = std::numeric_limits<double>::infinity();
  Vec2 best_inside_grad = Vec2::Zero();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    const Vec2 e = b - a;
    const double len = e.norm();
    const Vec2 outward(e.y() / len, -e.x() / len);
    const double side = (p - a).dot(outward);
    if (side > 0.0) inside = false;
    if (-side < best_inside) {
      best_inside = -side;
      best_inside_grad = outward;
    }
    const double t = std::clamp((p - a).dot(e) / (len * len), 0.0, 1.0);
    const Vec2 diff = p - (a + t * e);
    const double d = diff.norm();
    if (d < best_outside) {
      best_outside = d;
      best_outside_grad = d > 1e-12 ? Vec2(diff / d) : outward;
    }
  }
  if (inside) return {-best_inside, best_inside_grad};
  return {best_outside, best_outside_grad};
}

Distance center_distance(const Obstacle& obstacle, const Vec2& p) {
  const Vec2 diff = p - obstacle.center;
  const double d = diff.norm();
  return {d, d > 1e-12 ? Vec2(diff / d) : Vec2(1.0, 0.0)};
}

Distance signed_distance(const Obstacle& obstacle, const Vec2& p) {
  if (obstacle.kind == ShapeKind::circle) {
    Distance c = center_distance(obstacle, p);
    c.value -= obstacle.radius;
    return c;
  }
  return polygon_signed_distance(obstacle.vertices, p);
}

static void project(const std::vector<Vec2>& poly, const Vec2& axis, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (const Vec2& p : poly) {
    const double s = p.dot(axis);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
}

double convex_polygon_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  // Separating-axis test over both polygons' edge normals.
  double smallest_overlap = std::numeric_limits<double>::infinity();
  bool separated = false;
  for (const auto* poly : {&a, &b}) {
    const size_t n = poly->size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2 e = (*poly)[(i + 1) % n] - (*poly)[i];
      const Vec2 axis = Vec2(e.y(), -e.x()).normalized();
      double alo, ahi, blo, bhi;
      project(a, axis, alo, ahi);
      project(b, axis, blo, bhi);
      const double overlap = std::min(ahi, bhi) - std::max(alo, blo);
      if (overlap < 0.0) separated = true;
      smallest_overlap = std::min(smallest_overlap, overlap);
    }
  }
  if (!separated) return -smallest_overlap;
  // Apart: the closest pair is a vertex of one against an edge of the other.
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& p : a) best = std::min(best, polygon_signed_distance(b, p).value);
  for (const Vec2& p : b) best = std::min(best, polygon_signed_distance(a, p).value);
  return best;
}

double polygon_obstacle_distance(const std::vector<Vec2>& poly, const Obstacle& obstacle) {
  if (obstacle.kind != ShapeKind::circle) return convex_polygon_distance(poly, obstacle.vertices);
  // Circle: signed distance from its centre to the polygon, minus the radius.
  return polygon_signed_distance(poly, obstacle.center).value - obstacle.radius;
}

double margin_inside(const Bounds& bounds, const std::vector<Vec2>& points) {
  double margin = std::numeric_limits<double>::infinity();
  for (const Vec2& p : points)
    margin = std::min({margin, p.x() - bounds.min.x(), bounds.max.x() - p.x(),
                       p.y() - bounds.min.y(), bounds.max.y() - p.y()});
  return margin;
}

double menger_curvature(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double ab = (b - a).norm();
  const double bc = (c - b).norm();
  const double ca = (a - c).norm();
  const double denom = ab * bc * ca;
  if (denom < 1e-15) return 0.0;
  // 4 * area = 2 * cross product of the two edges.
  return 2.0 * cross(b - a, c - b) / denom;
}

// Circle through `to` tangent to the heading at `from`: the chord d subtends twice the
// tangent-chord angle alpha, so d = 2 R sin(alpha).
double tangent_arc_curvature(const Vec2& from, double heading, const Vec2& to) {
  const Vec2 chord = to - from;
  const double d = chord.norm();
  if (d < 1e-12) return 0.0;
  const Vec2 h(std::cos(heading), std::sin(heading));
  double sin_alpha = (h.x() * chord.y() - h.y() * chord.x()) / d;
  if (h.dot(chord) < 0.0)
    sin_alpha = sin_alpha < 0.0 ? -1.0 : 1.0;  // behind: hold the 90 deg bound
  return 2.0 * sin_alpha / d;
}

}  // namespace fleetbed
