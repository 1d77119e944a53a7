// Geometry against hand-computed cases.
#include "fleetbed/core/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fleetbed {
namespace {

TEST(Geometry, WrapAngle) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.5), 0.5);
  EXPECT_NEAR(wrap_angle(3.0 * kPi / 2.0), -kPi / 2.0, 1e-15);
  EXPECT_NEAR(wrap_angle(-3.0 * kPi / 2.0), kPi / 2.0, 1e-15);
  EXPECT_NEAR(wrap_angle(kPi), -kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(7.0 * kPi), -kPi, 1e-12);
  const double in_range = 1.5707963267948966;
  EXPECT_EQ(wrap_angle(in_range), in_range);  // bit-exact for in-range input
}

TEST(Geometry, CircleSignedDistance) {
  const Obstacle c = Obstacle::circle({1.0, 1.0}, 1.5);
  const Distance outside = signed_distance(c, {4.0, 5.0});  // 5 from the centre
  EXPECT_DOUBLE_EQ(outside.value, 3.5);
  EXPECT_NEAR(outside.gradient.x(), 0.6, 1e-15);
  EXPECT_NEAR(outside.gradient.y(), 0.8, 1e-15);
  EXPECT_DOUBLE_EQ(signed_distance(c, {1.0, 2.0}).value, -0.5);
  EXPECT_DOUBLE_EQ(center_distance(c, {4.0, 5.0}).value, 5.0);
}

TEST(Geometry, BoxSignedDistance) {
  // A 4 x 2 box at the origin rotated by 90 degrees: it spans x in [-1, 1], y in [-2, 2].
  const Obstacle b = Obstacle::box({0.0, 0.0}, {4.0, 2.0}, kPi / 2.0);
  EXPECT_NEAR(signed_distance(b, {3.0, 0.0}).value, 2.0, 1e-12);
  EXPECT_NEAR(signed_distance(b, {0.0, 5.0}).value, 3.0, 1e-12);
  EXPECT_NEAR(signed_distance(b, {4.0, 6.0}).value, 5.0, 1e-12);  // corner (1, 2): 3-4-5
  const Distance inside = signed_distance(b, {0.5, 0.0});
  EXPECT_NEAR(inside.value, -0.5, 1e-12);
  EXPECT_NEAR(inside.gradient.x(), 1.0, 1e-12);
}

TEST(Geometry, PolygonGradientMatchesFiniteDifference) {
  const Obstacle p = Obstacle::polygon({{3, 3}, {5, 3}, {4, 5}});
  for (const Vec2& q : {Vec2(2.0, 2.0), Vec2(4.0, 3.5), Vec2(6.0, 4.0), Vec2(4.0, 7.0)}) {
    const Distance d = signed_distance(p, q);
    const double h = 1e-6;
    const double gx =
        (signed_distance(p, q + Vec2(h, 0)).value - signed_distance(p, q - Vec2(h, 0)).value) /
        (2 * h);
    const double gy =
        (signed_distance(p, q + Vec2(0, h)).value - signed_distance(p, q - Vec2(0, h)).value) /
        (2 * h);
    EXPECT_NEAR(d.gradient.x(), gx, 1e-6);
    EXPECT_NEAR(d.gradient.y(), gy, 1e-6);
  }
}

TEST(Geometry, Convexity) {
  EXPECT_TRUE(is_convex_polygon({{0, 0}, {1, 0}, {0, 1}}));
  EXPECT_TRUE(is_convex_polygon({{0, 0}, {0, 1}, {1, 0}}));  // clockwise is still convex
  EXPECT_FALSE(is_convex_polygon({{0, 0}, {4, 0}, {1, 1}, {0, 4}}));
  EXPECT_FALSE(is_convex_polygon({{0, 0}, {1, 0}, {2, 0}}));  // collinear
  EXPECT_FALSE(is_convex_polygon({{0, 0}, {1, 0}}));
  // A pentagram winds twice: every turn has the same sign, but it is not convex.
  std::vector<Vec2> star;
  for (int i = 0; i < 5; ++i)
    star.emplace_back(std::cos(i * 4 * kPi / 5), std::sin(i * 4 * kPi / 5));
  EXPECT_FALSE(is_convex_polygon(star));
}

TEST(Geometry, PolygonDistances) {
  const auto a = rectangle_corners({0, 0}, 0.0, 2.0, 1.0);
  const auto b = rectangle_corners({5, 0}, 0.0, 2.0, 1.0);
  EXPECT_NEAR(convex_polygon_distance(a, b), 3.0, 1e-12);
  const auto c = rectangle_corners({1.5, 0}, 0.0, 2.0, 1.0);  // overlaps a by 0.5 along x
  EXPECT_NEAR(convex_polygon_distance(a, c), -0.5, 1e-12);
  const auto d = rectangle_corners({4, 4}, kPi / 4, 2.0, 2.0);  // a diamond
  // The nearest feature is the diamond edge x + y = 8 - sqrt 2, seen from the corner (1, 0.5).
  EXPECT_NEAR(convex_polygon_distance(a, d), (8.0 - std::sqrt(2.0) - 1.5) / std::sqrt(2.0), 1e-9);
  const Obstacle circle = Obstacle::circle({0, 3}, 1.0);
  EXPECT_NEAR(polygon_obstacle_distance(a, circle), 1.5, 1e-12);
}

TEST(Geometry, MengerCurvature) {
  // Three points on a circle of radius 2 give curvature 1/2, positive for a left turn.
  const double r = 2.0;
  const Vec2 p0(r, 0), p1(r * std::cos(0.3), r * std::sin(0.3)),
      p2(r * std::cos(0.7), r * std::sin(0.7));
  EXPECT_NEAR(menger_curvature(p0, p1, p2), 0.5, 1e-12);
  EXPECT_NEAR(menger_curvature(p2, p1, p0), -0.5, 1e-12);
  EXPECT_DOUBLE_EQ(menger_curvature({0, 0}, {1, 0}, {2, 0}), 0.0);
  EXPECT_DOUBLE_EQ(menger_curvature({0, 0}, {0, 0}, {2, 0}), 0.0);
}

TEST(Geometry, TangentArcCurvatureByHand) {
  // Heading +x, through (1, 1): alpha 45 deg, d sqrt 2, kappa = 2 sin 45 / sqrt 2 = 1 (the
  // circle of radius 1 about (0, 1)); mirrored it is a right turn.
  EXPECT_NEAR(tangent_arc_curvature({0, 0}, 0.0, {1, 1}), 1.0, 1e-12);
  EXPECT_NEAR(tangent_arc_curvature({0, 0}, 0.0, {1, -1}), -1.0, 1e-12);
  // Straight ahead: no turn. Square beside the heading: half a circle of diameter 2.
  EXPECT_NEAR(tangent_arc_curvature({0, 0}, 0.0, {3, 0}), 0.0, 1e-12);
  EXPECT_NEAR(tangent_arc_curvature({0, 0}, 0.0, {0, 2}), 1.0, 1e-12);
  // The same 45 deg case turned and moved: heading +y from (2, 3) to (1, 4) is a left turn.
  EXPECT_NEAR(tangent_arc_curvature({2, 3}, 0.5 * kPi, {1, 4}), 1.0, 1e-12);
  // Behind: 2 sin(135 deg) / sqrt 2 would be 1, the bound at 90 deg is 2 / sqrt 2.
  EXPECT_NEAR(tangent_arc_curvature({0, 0}, 0.0, {-1, 1}), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(tangent_arc_curvature({0, 0}, 0.0, {-1, -1}), -std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(std::abs(tangent_arc_curvature({0, 0}, 0.0, {-2, 0})), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(tangent_arc_curvature({1, 1}, 0.3, {1, 1}), 0.0);
}

TEST(Geometry, TangentArcIsTheCircleTangentToTheHeading) {
  // For points ahead, the circle of radius 1/|kappa| whose centre lies on the left (kappa > 0)
  // or right normal of the heading at `from` passes through `to`.
  const Vec2 from(0.5, -1.0);
  const double heading = 0.7;
  const Vec2 left(-std::sin(heading), std::cos(heading));
  for (double chord_angle : {-1.4, -0.8, -0.2, 0.1, 0.6, 1.3}) {
    for (double d : {0.3, 1.0, 4.0}) {
      const Vec2 to =
          from + d * Vec2(std::cos(heading + chord_angle), std::sin(heading + chord_angle));
      const double kappa = tangent_arc_curvature(from, heading, to);
      const Vec2 centre = from + left / kappa;
      EXPECT_NEAR((to - centre).norm(), 1.0 / std::abs(kappa), 1e-9) << chord_angle << ' ' << d;
      EXPECT_NEAR(
          menger_curvature(from + 1e-5 * Vec2(-std::cos(heading), -std::sin(heading)), from, to),
          kappa, 1e-4 * std::abs(kappa))
          << "a third point just behind along the heading gives the same circle";
    }
  }
}

TEST(Geometry, RectangleCorners) {
  const auto c = rectangle_corners({1, 1}, kPi / 2, 4.0, 2.0);
  EXPECT_NEAR(c[0].x(), 2.0, 1e-12);  // rear-right corner
  EXPECT_NEAR(c[0].y(), -1.0, 1e-12);
  EXPECT_GT(polygon_signed_area2(c), 0.0);
  EXPECT_NEAR(polygon_signed_area2(c), 16.0, 1e-12);
}

TEST(Geometry, MarginInsideBoundsByHand) {
  // A 2 m x 1 m box car (the footprint body_rectangle() gives) in the box [0, 10] x [0, 6].
  const Bounds box{Vec2(0.0, 0.0), Vec2(10.0, 6.0)};
  const auto car = [](double x, double y, double heading_deg) {
    return rectangle_corners({x, y}, deg_to_rad(heading_deg), 2.0, 1.0);
  };
  // Heading 0: the corners span x +-1 and y +-0.5 around the centre.
  EXPECT_DOUBLE_EQ(margin_inside(box, car(5.0, 3.0, 0.0)), 2.5);   // 3 - 0.5 to top and bottom
  EXPECT_DOUBLE_EQ(margin_inside(box, car(8.5, 3.0, 0.0)), 0.5);   // 10 - 9.5 to the right
  EXPECT_DOUBLE_EQ(margin_inside(box, car(1.0, 3.0, 0.0)), 0.0);   // the rear on x = 0
  EXPECT_DOUBLE_EQ(margin_inside(box, car(0.5, 3.0, 0.0)), -0.5);  // 0.5 m beyond x = 0
  // Beyond two sides (x by 0.5, y by 0.25): the farther one counts.
  EXPECT_DOUBLE_EQ(margin_inside(box, car(0.5, 0.25, 0.0)), -0.5);
  // Heading 45 deg: each corner (+-1, +-0.5) turned lies (1 + 0.5) / sqrt(2) from the centre
  // along x and y at most.
  const double reach = 1.5 / std::sqrt(2.0);                                 // 1.0607 m
  EXPECT_NEAR(margin_inside(box, car(5.0, 3.0, 45.0)), 3.0 - reach, 1e-12);  // 1.9393 m
  EXPECT_NEAR(margin_inside(box, car(reach, 3.0, 45.0)), 0.0, 1e-12);        // on x = 0
  EXPECT_NEAR(margin_inside(box, car(5.0, 5.5, 45.0)), 0.5 - reach, 1e-12);  // 0.56 m above
  // Turned 45 deg the car reaches farther sideways than at 0 deg: 2 m from the right side
  // it keeps 2 - 1 = 1 m at heading 0, 2 - 1.0607 m at 45 deg.
  EXPECT_DOUBLE_EQ(margin_inside(box, car(8.0, 3.0, 0.0)), 1.0);
  EXPECT_NEAR(margin_inside(box, car(8.0, 3.0, 45.0)), 2.0 - reach, 1e-12);
  EXPECT_EQ(margin_inside(box, {}), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace fleetbed
