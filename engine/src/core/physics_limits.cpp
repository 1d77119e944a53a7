#include "fleetbed/core/physics_limits.h"

#include <cmath>
#include <sstream>

namespace fleetbed::physics {
namespace {

std::string metres(double value) {
  std::ostringstream out;
  out.precision(3);
  out << value;
  return out.str();
}

double distance_to_line(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double length = d.norm();
  if (!(length > 0.0)) return (p - a).norm();
  return std::abs(d.x() * (p.y() - a.y()) - d.y() * (p.x() - a.x())) / length;
}

}  // namespace

const char* contact_verb(double distance) { return distance <= 0.0 ? "overlaps" : "touches"; }

std::string contact_detail(double distance, double contact) {
  if (distance <= 0.0) return "";
  return " (" + metres(distance) + " m apart; Box2D counts contact within " + metres(contact) +
         " m)";
}

double car_obstacle_contact_distance(const Obstacle& obstacle) {
  return kPolygonRadius + (obstacle.kind == ShapeKind::circle ? 0.0 : kPolygonRadius);
}

std::optional<std::string> polygon_problem(const std::vector<Vec2>& points) {
  const size_t n = points.size();
  if (n < 3) return "a polygon needs at least 3 points";
  const double area = 0.5 * std::abs(polygon_signed_area2(points));
  if (!(area >= kLinearSlop * kLinearSlop))
    return "the area is " + metres(area) + " m^2; Box2D needs at least " +
           metres(kLinearSlop * kLinearSlop) + " m^2 (its linear slop " + metres(kLinearSlop) +
           " m, squared)";
  for (size_t i = 0; i < n; ++i) {
    const double edge = (points[(i + 1) % n] - points[i]).norm();
    if (!(edge >= kLinearSlop))
      return "edge " + std::to_string(i) + " is " + metres(edge) +
             " m long; Box2D needs at least " + metres(kLinearSlop) + " m (its linear slop)";
  }
  for (size_t i = 0; i < n; ++i) {
    const Vec2& before = points[(i + n - 1) % n];
    const Vec2& after = points[(i + 1) % n];
    const double off = distance_to_line(points[i], before, after);
    if (!(off >= kLinearSlop))
      return "point " + std::to_string(i) + " lies " + metres(off) +
             " m from the line through its neighbours; Box2D needs at least " +
             metres(kLinearSlop) + " m (its linear slop)";
  }
  return std::nullopt;
}

std::optional<std::string> rectangle_problem(double length, double width) {
  if (!(length >= kLinearSlop) || !(width >= kLinearSlop))
    return "the sides are " + metres(length) + " m and " + metres(width) +
           " m; Box2D needs at least " + metres(kLinearSlop) + " m (its linear slop)";
  // A corner lies length * width / diagonal from the line through its neighbours.
  return polygon_problem({{0.0, 0.0}, {length, 0.0}, {length, width}, {0.0, width}});
}

bool within_coordinate_range(double value) { return std::abs(value) <= kMaxCoordinate; }

}  // namespace fleetbed::physics
