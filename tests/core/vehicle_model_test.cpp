// Tests of engine/src/core/vehicle_model.cpp: the one footprint (body_rectangle,
// vehicle_footprint) and the one steering-lock rule (valid_steering_lock).
#include "fleetbed/core/vehicle_model.h"
#include "fleetbed/scenario/scenario_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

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

TEST(ReverseSpeed, NamedModelsReverseAtHalfTheirSpeedButTheClcbsCar) {
  for (const std::string& name : named_vehicle_model_names()) {
    const VehicleModel m = *named_vehicle_model(name);
    EXPECT_EQ(m.max_reverse_speed, name == "clcbs" ? m.max_speed : 0.5 * m.max_speed) << name;
  }
}

TEST(ReverseSpeed, KeyIsReadCheckedAndWrittenBack) {
  const std::string head =
      "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [3, 0, 0], model: {max_reverse_speed: ";
  const ScenarioLoad ok = load_scenario_text(head + "0.4}}\n");
  ASSERT_TRUE(ok.ok()) << ok.error->to_string();
  EXPECT_EQ(ok.scenario->vehicles[0].model.max_reverse_speed, 0.4);
  const ScenarioLoad back = load_scenario_text(scenario_to_yaml(*ok.scenario));
  ASSERT_TRUE(back.ok()) << back.error->to_string();
  EXPECT_EQ(back.scenario->vehicles[0].model.max_reverse_speed, 0.4);
  // 0 is a car that cannot reverse; a negative or non-finite speed is an error at the key.
  EXPECT_TRUE(load_scenario_text(head + "0}}\n").ok());
  for (const char* bad : {"-0.1", ".nan", ".inf"}) {
    const ScenarioLoad r = load_scenario_text(head + bad + "}}\n", "s.yaml");
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error->key, "vehicles[0].model.max_reverse_speed") << bad;
    EXPECT_EQ(r.error->file, "s.yaml");
    EXPECT_EQ(r.error->line, 2) << bad;
  }
}

}  // namespace
}  // namespace fleetbed
