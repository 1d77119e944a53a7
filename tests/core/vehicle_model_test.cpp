// Tests of engine/src/core/vehicle_model.cpp: the one footprint (body_rectangle,
// vehicle_footprint) and the one steering-lock rule (valid_steering_lock).
#include "fleetbed/core/vehicle_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fleetbed {
namespace {

TEST(SteeringLock, OpenIntervalFromZeroTo90Degrees) {
  const double quarter_turn = 0.5 * kPi;
  EXPECT_EQ(quarter_turn, deg_to_rad(90.0)) << "the bound is 90 deg written either way";
  EXPECT_TRUE(valid_steering_lock(deg_to_rad(35.0)));
  EXPECT_TRUE(valid_steering_lock(deg_to_rad(89.5))) << "89 deg was the loader's old bound";
  EXPECT_TRUE(valid_steering_lock(std::nextafter(quarter_turn, 0.0)));
  EXPECT_FALSE(valid_steering_lock(quarter_turn));
  EXPECT_FALSE(valid_steering_lock(std::nextafter(quarter_turn, 4.0)));
  EXPECT_TRUE(valid_steering_lock(std::numeric_limits<double>::denorm_min()));
  EXPECT_FALSE(valid_steering_lock(0.0));
  EXPECT_FALSE(valid_steering_lock(-0.3));
  EXPECT_FALSE(valid_steering_lock(std::nan("")));
  EXPECT_FALSE(valid_steering_lock(std::numeric_limits<double>::infinity()));
}

TEST(SteeringLock, EveryValidLockHasAFinitePositiveTurningLimit) {
  VehicleModel m;
  for (double lock : {1e-9, deg_to_rad(35.0), deg_to_rad(89.999), std::nextafter(0.5 * kPi, 0.0)}) {
    ASSERT_TRUE(valid_steering_lock(lock));
    m.max_steer = lock;
    EXPECT_TRUE(std::isfinite(m.max_curvature())) << lock;
    EXPECT_GT(m.max_curvature(), 0.0) << lock;
    EXPECT_GT(m.min_turning_radius(), 0.0) << lock;
  }
}

TEST(VehicleFootprint, IsTheBodyRectangleAlongTheHeading) {
  VehicleModel m;  // agv, 1.2 x 0.7
  const Pose pose{2.0, -1.0, 0.5 * kPi};
  const auto f = vehicle_footprint(m, pose);
  ASSERT_EQ(f.size(), 4u);
  // Counter-clockwise from the rear right: heading +y, so the rear is at y = -1.6 and the
  // right side at x = 2.35.
  EXPECT_NEAR(f[0].x(), 2.35, 1e-12);
  EXPECT_NEAR(f[0].y(), -1.6, 1e-12);
  EXPECT_NEAR(f[1].x(), 2.35, 1e-12);
  EXPECT_NEAR(f[1].y(), -0.4, 1e-12);
  EXPECT_NEAR(f[2].x(), 1.65, 1e-12);
  EXPECT_NEAR(f[2].y(), -0.4, 1e-12);
  EXPECT_GT(polygon_signed_area2(f), 0.0) << "counter-clockwise";
  EXPECT_NEAR(0.5 * polygon_signed_area2(f), m.length * m.width, 1e-12);
  // The same bits as the body and as the rectangle it is made of.
  EXPECT_EQ(f, body_rectangle(m, pose));
  EXPECT_EQ(f, rectangle_corners(pose.position(), pose.heading, m.length, m.width));
}

TEST(VehicleFootprint, PointModelIsATinySquareButKeepsItsDrawnBody) {
  const VehicleModel point = *named_vehicle_model("point");
  const Pose pose{1.0, 1.0, 0.3};
  const auto f = vehicle_footprint(point, pose);
  EXPECT_NEAR(0.5 * polygon_signed_area2(f), kPointFootprintSide * kPointFootprintSide, 1e-15);
  for (const Vec2& c : f) EXPECT_LT((c - pose.position()).norm(), kPointFootprintSide);
  EXPECT_NEAR(0.5 * polygon_signed_area2(body_rectangle(point, pose)), point.length * point.width,
              1e-12);
}

TEST(VehicleFootprint, BodyGrowsByTheMarginOnEverySide) {
  VehicleModel m;
  const Pose pose{0.0, 0.0, 0.7};
  const auto grown = body_rectangle(m, pose, 0.25);
  const auto body = body_rectangle(m, pose);
  for (const Vec2& corner : body)
    EXPECT_NEAR(polygon_signed_distance(grown, corner).value, -0.25, 1e-12)
        << "each corner of the body lies the margin inside the grown rectangle";
  EXPECT_NEAR(0.5 * polygon_signed_area2(grown), (m.length + 0.5) * (m.width + 0.5), 1e-12);
  // A second body just beyond the margin does not touch the grown one.
  const Vec2 across(-std::sin(0.7), std::cos(0.7));
  const Pose beside{(m.width + 0.25 + 1e-6) * across.x(), (m.width + 0.25 + 1e-6) * across.y(),
                    0.7};
  EXPECT_GT(convex_polygon_distance(grown, body_rectangle(m, beside)), 0.0);
}

}  // namespace
}  // namespace fleetbed
