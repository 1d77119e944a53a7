#pragma once
/// \file geometry.h
/// Planar geometry: poses, obstacle shapes, signed distances, discrete curvature.
/// Right-handed plane, x right, y up; headings in radians from +x, counter-clockwise.

#include <Eigen/Core>

#include <vector>

namespace fleetbed {

/// A point or a vector in the plane, metres.
using Vec2 = Eigen::Vector2d;

/// A planar pose: position (m) and heading (rad, counter-clockwise from +x).
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;

  Vec2 position() const { return {x, y}; }
};

/// Degrees to radians and back.
constexpr double kPi = 3.14159265358979323846;
constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

namespace detail {
double wrap_angle_out_of_range(double radians);
}  // namespace detail

/// Wraps an angle into [-pi, pi). In-range angles come back bit-exact (and inline: the
/// simulation wraps every body's angle at every step).
inline double wrap_angle(double radians) {
  if (radians >= -kPi && radians < kPi) return radians;
  return detail::wrap_angle_out_of_range(radians);
}

/// Axis-aligned rectangle [min, max], metres.
struct Bounds {
  Vec2 min = Vec2::Zero();
  Vec2 max = Vec2::Zero();

  bool contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
  double width() const { return max.x() - min.x(); }
  double height() const { return max.y() - min.y(); }
};

/// The kind of an obstacle's shape.
enum class ShapeKind { circle, box, polygon };

/// A static convex obstacle. For every kind, `center` is a reference point inside the shape
/// (the circle's or box's centre, the polygon's vertex centroid): the thesis measures
/// distances to it. `vertices` holds the outline counter-clockwise for boxes and polygons
/// and is empty for circles.
struct Obstacle {
  ShapeKind kind = ShapeKind::circle;
  Vec2 center = Vec2::Zero();
  double radius = 0.0;         ///< circle radius, m
  Vec2 size = Vec2::Zero();    ///< box length along its angle and width across, m
  double angle = 0.0;          ///< box rotation, rad
  std::vector<Vec2> vertices;  ///< box corners or polygon points, counter-clockwise

  /// Makes a circle of the given centre and radius (m).
  static Obstacle circle(const Vec2& center, double radius);
  /// Makes a box of the given centre, size (m) and rotation (rad).
  static Obstacle box(const Vec2& center, const Vec2& size, double angle);
  /// Makes a convex polygon; the points are reordered counter-clockwise if given clockwise.
  /// The caller must have checked convexity with is_convex_polygon().
  static Obstacle polygon(std::vector<Vec2> points);
};

/// A signed distance and its gradient with respect to the query point.
struct Distance {
  double value = 0.0;            ///< m, negative inside the shape
  Vec2 gradient = Vec2::Zero();  ///< d value / d point, unit length where defined
};

/// Signed distance from `p` to the surface of `obstacle` (negative inside), with gradient.
Distance signed_distance(const Obstacle& obstacle, const Vec2& p);

/// Distance from `p` to the obstacle's reference centre (the thesis' measure), with gradient.
Distance center_distance(const Obstacle& obstacle, const Vec2& p);

/// Signed distance from `p` to a convex counter-clockwise polygon, with gradient.
Distance polygon_signed_distance(const std::vector<Vec2>& ccw_vertices, const Vec2& p);

/// True if the points form a strictly convex polygon (either orientation, >= 3 points,
/// no three consecutive points collinear, non-zero area).
bool is_convex_polygon(const std::vector<Vec2>& points);

/// Twice the signed area of a polygon (positive when counter-clockwise).
double polygon_signed_area2(const std::vector<Vec2>& points);

/// The four corners of a rectangle centred at `center`, `length` along `heading`,
/// counter-clockwise.
std::vector<Vec2> rectangle_corners(const Vec2& center, double heading, double length,
                                    double width);

/// Distance between two convex counter-clockwise polygons: positive gap when apart,
/// zero or negative (minus the smallest separating-axis overlap) when they intersect.
double convex_polygon_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

/// Signed distance between a convex polygon and an obstacle (negative when overlapping).
double polygon_obstacle_distance(const std::vector<Vec2>& ccw_vertices, const Obstacle& obstacle);

/// How far the points `points` (a footprint's corners) keep inside `bounds` (m): the
/// smallest distance from a point to a side of the box, so for a polygon inside the box the
/// gap between its outline and the box's (the nearest point of a polygon to a line is a
/// corner). Zero when a corner lies on a side; negative when one lies outside, minus the
/// farthest any point reaches beyond one side; +infinity for no points. The one measure
/// behind the loader's and importer's placement checks, the plan checker's walls and the
/// search's.
double margin_inside(const Bounds& bounds, const std::vector<Vec2>& points);

/// Menger curvature of three points: 4 * area(a, b, c) / (|ab| |bc| |ca|), 1/m, signed
/// (positive for a left turn). Zero when two points coincide.
double menger_curvature(const Vec2& a, const Vec2& b, const Vec2& c);

/// Curvature of the circular arc that leaves `from` along `heading` (rad) and passes through
/// `to`: 2 sin(alpha) / d, alpha the angle from the heading to the chord, d the chord length
/// (1/m, signed, positive for a left turn). The arc of a car that starts exactly at that
/// heading and reaches `to` on one steering angle. Beyond |alpha| = 90 deg that arc would be
/// a loop longer than half a turn, so the value stays at its 90 deg bound 2/d (a point
/// behind never counts as easier than one beside). Zero when the two points coincide.
double tangent_arc_curvature(const Vec2& from, double heading, const Vec2& to);

}  // namespace fleetbed
