// Distance costs (thesis eq. 3.12, 3.13), waypoint motion, and the functional-gradient
// composition |v| (P g - c kappa) on hand-made cases.
#include "plan/chomp_costs.h"
#include "finite_difference.h"

#include <gtest/gtest.h>

namespace fleetbed {
namespace {

TEST(ChompCosts, CubicMatchesEquation312) {
  const double k = 10.0, D = 4.0;
  EXPECT_DOUBLE_EQ(cubic_cost(4.0, k, D).value, 0.0);
  EXPECT_DOUBLE_EQ(cubic_cost(5.0, k, D).value, 0.0);
  EXPECT_DOUBLE_EQ(cubic_cost(2.0, k, D).value, k * D / 3.0 * 0.125);
  EXPECT_DOUBLE_EQ(cubic_cost(2.0, k, D).slope, -k * 0.25);
  // Inside a body it continues linearly with slope -k.
  EXPECT_DOUBLE_EQ(cubic_cost(-1.0, k, D).value, k * D / 3.0 + k);
  EXPECT_DOUBLE_EQ(cubic_cost(-1.0, k, D).slope, -k);
}

TEST(ChompCosts, ChompMatchesEquation313) {
  const double eps = 3.0;
  EXPECT_DOUBLE_EQ(chomp_cost(-2.0, eps).value, 2.0 + 1.5);
  EXPECT_DOUBLE_EQ(chomp_cost(-2.0, eps).slope, -1.0);
  EXPECT_DOUBLE_EQ(chomp_cost(1.0, eps).value, 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(chomp_cost(1.0, eps).slope, -2.0 / 3.0);
  EXPECT_DOUBLE_EQ(chomp_cost(3.5, eps).value, 0.0);
}

TEST(ChompCosts, SlopesMatchFiniteDifferencesAndAreContinuous) {
  for (const CostShape& shape : {CostShape{CostFunction::cubic, 10.0, 4.0, 1.0},
                                 CostShape{CostFunction::chomp, 1.0, 1.0, 3.0}}) {
    for (double d = -2.0; d < 5.0; d += 0.173) {
      Eigen::Matrix<double, 1, 1> x;
      x << d;
      Eigen::Matrix<double, 1, 1> slope;
      slope << distance_cost(shape, d).slope;
      test::check_gradient(
          x, [&](const Eigen::Matrix<double, 1, 1>& y) { return distance_cost(shape, y(0)).value; },
          slope, std::string("cost slope of ") + enum_name(shape.function));
    }
    // C^1 at the joins 0 and reach().
    for (double join : {0.0, shape.reach()}) {
      EXPECT_NEAR(distance_cost(shape, join - 1e-9).value, distance_cost(shape, join + 1e-9).value,
                  1e-7);
      EXPECT_NEAR(distance_cost(shape, join - 1e-9).slope, distance_cost(shape, join + 1e-9).slope,
                  1e-6);
    }
  }
}

TEST(ChompCosts, MotionBySchemes) {
  const Vec2 a(0, 0), b(1, 0), c(3, 1);
  const WaypointMotion f = waypoint_motion(a, b, c, 0.5, VelocityScheme::forward);
  const WaypointMotion m = waypoint_motion(a, b, c, 0.5, VelocityScheme::central);
  EXPECT_TRUE(f.velocity.isApprox(Vec2(4, 2)));
  EXPECT_TRUE(m.velocity.isApprox(Vec2(3, 1)));
  EXPECT_TRUE(f.acceleration.isApprox(Vec2(4, 4)));  // (c - 2b + a) / dt^2
}

TEST(ChompCosts, StraightMotionProjectsOutTheAlongTrackPart) {
  // Constant velocity: kappa = 0, and only the part of grad c across the motion remains.
  WaypointMotion m;
  m.velocity = Vec2(2.0, 0.0);
  m.acceleration = Vec2(0.5, 0.0);  // speeding up along the track bends nothing
  EXPECT_TRUE(curvature_vector(m).isZero(1e-15));
  const Vec2 g = arc_length_functional_gradient(m, 7.0, Vec2(3.0, -1.0));
  EXPECT_TRUE(g.isApprox(Vec2(0.0, -2.0)));  // |v| * (0, -1)
}

TEST(ChompCosts, CircularMotionHasCurvatureOneOverRadius) {
  // On a circle of radius R at speed w R: a = -w^2 R toward the centre, kappa = 1/R inward.
  const double R = 2.5, w = 0.7;
  WaypointMotion m;
  m.velocity = Vec2(0.0, w * R);
  m.acceleration = Vec2(-w * w * R, 0.0);
  EXPECT_TRUE(curvature_vector(m).isApprox(Vec2(-1.0 / R, 0.0)));
  // With a zero workspace gradient the functional gradient is -c |v| kappa: descent along
  // -gradient moves the waypoint inward, which shortens the costly arc.
  const Vec2 g = arc_length_functional_gradient(m, 2.0, Vec2::Zero());
  EXPECT_TRUE(g.isApprox(Vec2(2.0 * w * R / R, 0.0)));
}

}  // namespace
}  // namespace fleetbed
