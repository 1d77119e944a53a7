#pragma once
/// \file physics_limits.h
/// What Box2D 2.4.1 can hold, written once. The engine knows nothing of Box2D, yet the
/// loader must reject every shape that would trip one of Box2D's assertions when the
/// simulation builds its world: these are Box2D's constants (checked against its headers
/// by a static_assert in sim/src/world.cpp) and the rules its polygon code applies.

#include "fleetbed/core/geometry.h"

#include <optional>
#include <string>
#include <vector>

namespace fleetbed::physics {

/// b2_linearSlop (b2_common.h, with b2_lengthUnitsPerMeter = 1), m. b2PolygonShape::Set
/// welds vertices closer than half of it; Box2D's collision tolerance.
inline constexpr double kLinearSlop = 0.005;

/// b2_polygonRadius (b2_common.h, 2 b2_linearSlop), m: the skin around every Box2D polygon
/// (car bodies, box and polygon obstacles, the walls); circles have none. Box2D reports two
/// shapes in contact, and the simulation counts a collision, as soon as their outlines come
/// within the sum of their skins, before they overlap.
inline constexpr double kPolygonRadius = 2.0 * kLinearSlop;

/// m, how close a car's footprint may come to `obstacle` before the simulation counts them
/// touching: the car's skin plus the obstacle's (kPolygonRadius, or 0 for a circle).
double car_obstacle_contact_distance(const Obstacle& obstacle);

/// m, the same between two cars, or between a car and a wall: two skins.
inline constexpr double kCarCarContactDistance = 2.0 * kPolygonRadius;
inline constexpr double kCarWallContactDistance = 2.0 * kPolygonRadius;

/// How a car standing `distance` m from a shape, within their contact distance, is described:
/// "overlaps" (distance <= 0) or "touches".
const char* contact_verb(double distance);

/// "" for an overlap, else " (0.006 m apart; Box2D counts contact within 0.01 m)".
std::string contact_detail(double distance, double contact);

/// b2_maxPolygonVertices (b2_settings.h): the most vertices one Box2D polygon holds; the
/// simulation splits larger convex polygons into a fan of pieces.
inline constexpr int kMaxPolygonVertices = 8;

/// b2_epsilon (FLT_EPSILON, 2^-23): b2PolygonShape's centroid and mass computations assert
/// an area above it (m^2), and its normals an edge longer than it (m).
inline constexpr double kEpsilon = 1.1920928955078125e-7;

/// Largest coordinate (m) of any position in a scenario. Box2D works in float: at 10 km its
/// resolution is 1 mm, a fifth of its linear slop; beyond, shapes that pass the rules below
/// in double lose them in float (and above 3e38 m a position becomes infinite).
inline constexpr double kMaxCoordinate = 1e4;

/// Why Box2D cannot hold the convex polygon `points` (either orientation), or nullopt.
/// Rules, stricter than Box2D's own so that they hold after rounding to float, for every
/// polygon and every fan of pieces the simulation cuts it into:
/// - its area is at least kLinearSlop^2 (Box2D asserts an area above kEpsilon);
/// - every edge is at least kLinearSlop long (Box2D welds vertices closer than half of it,
///   and asserts when fewer than 3 remain);
/// - every vertex lies at least kLinearSlop from the line through its two neighbours (so
///   that no corner flattens in float: each piece keeps 3 or more hull points, and each
///   piece, holding at least one whole corner triangle, has an area above kEpsilon).
/// The polygon must already be convex (is_convex_polygon()).
std::optional<std::string> polygon_problem(const std::vector<Vec2>& points);

/// Why Box2D cannot hold a `length` x `width` rectangle (a box obstacle or a car body), or
/// nullopt: both sides at least kLinearSlop, and the corners as in polygon_problem().
std::optional<std::string> rectangle_problem(double length, double width);

/// True if |value| <= kMaxCoordinate (false for NaN).
bool within_coordinate_range(double value);

}  // namespace fleetbed::physics
