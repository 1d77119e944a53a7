// Initial routes for InitialTrajectory::route: straight where clear, around obstacles
// otherwise, resampled evenly; and the planner's use of them.
#include "plan/chomp_route.h"
#include "planner_test_support.h"

#include <gtest/gtest.h>

namespace fleetbed {
namespace {

const Bounds kArea{Vec2(-10, -10), Vec2(10, 10)};

TEST(ChompRoute, StraightWhenClear) {
  const std::vector<Obstacle> obstacles = {Obstacle::circle({0, 5}, 1.0)};
  const ClearanceGrid grid(obstacles, kArea, 0.25);
  const std::vector<Vec2> r = grid.route({-8, 0}, {8, 0}, 0.5);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r.front(), Vec2(-8, 0));
  EXPECT_EQ(r.back(), Vec2(8, 0));
}

TEST(ChompRoute, GoesAroundALongBoxWithClearance) {
  // The case CHOMP cannot leave from a straight line: crossing a long box on its short side.
  const std::vector<Obstacle> obstacles = {Obstacle::box({0, 0}, {8.0, 2.6}, 0.0)};
  const ClearanceGrid grid(obstacles, kArea, 0.25);
  const std::vector<Vec2> r = grid.route({0.5, -5}, {-0.5, 5}, 0.6);
  ASSERT_GE(r.size(), 3u);
  EXPECT_EQ(r.front(), Vec2(0.5, -5));
  EXPECT_EQ(r.back(), Vec2(-0.5, 5));
  for (size_t i = 1; i < r.size(); ++i)
    EXPECT_TRUE(grid.segment_clear(r[i - 1], r[i], 0.6)) << "segment " << i;
  EXPECT_LT(polyline_length(r), 2.0 * (4.0 + 5.0 + 1.0));  // around one end, not a wander
  EXPECT_EQ(r, grid.route({0.5, -5}, {-0.5, 5}, 0.6));     // deterministic
}

TEST(ChompRoute, EmptyWhenEnclosed) {
  std::vector<Obstacle> ring;
  for (int i = 0; i < 16; ++i) {
    const double a = 2.0 * kPi * i / 16;
    ring.push_back(Obstacle::circle({4.0 * std::cos(a), 4.0 * std::sin(a)}, 1.2));
  }
  const ClearanceGrid grid(ring, kArea, 0.25);
  EXPECT_TRUE(grid.route({0, 0}, {8, 8}, 0.5).empty());
}

TEST(ChompRoute, KeepoutsMakeTheRouteLeaveAndArriveAlongTheHeadings) {
  // A car at the origin facing +y whose goal lies straight along +x, to be reached facing
  // +x. Without keepouts the route is the straight line (a 90 deg turn on the spot).
  const std::vector<Obstacle> none;
  const ClearanceGrid grid(none, kArea, 0.25);
  const double radius = 1.2;
  const std::vector<HeadingKeepout> keepouts = {{Vec2(0, 0), Vec2(0, 1), radius, false},
                                                {Vec2(6, 0), Vec2(1, 0), radius, true}};
  EXPECT_EQ(grid.route({0, 0}, {6, 0}, 0.3).size(), 2u);
  const std::vector<Vec2> r = grid.route({0, 0}, {6, 0}, 0.3, keepouts);
  ASSERT_GE(r.size(), 3u);
  EXPECT_EQ(r.front(), Vec2(0, 0));
  EXPECT_EQ(r.back(), Vec2(6, 0));
  const Vec2 first = (r[1] - r[0]).normalized();
  const Vec2 last = (r[r.size() - 1] - r[r.size() - 2]).normalized();
  EXPECT_GT(first.y(), std::cos(45.0 * kPi / 180.0)) << "leaves within 45 deg of +y";
  EXPECT_GT(last.x(), std::cos(45.0 * kPi / 180.0)) << "arrives within 45 deg of +x";
  for (size_t i = 1; i + 1 < r.size(); ++i)
    EXPECT_FALSE(grid.in_keepout(r[i], keepouts)) << "point " << i;
  // A car facing away from its goal leaves forward, not backwards through its tail.
  const std::vector<HeadingKeepout> facing_away = {{Vec2(0, 0), Vec2(-1, 0), radius, false}};
  const std::vector<Vec2> away = grid.route({0, 0}, {6, 0}, 0.3, facing_away);
  ASSERT_GE(away.size(), 3u);
  EXPECT_LT((away[1] - away[0]).x(), 0.0);
}

TEST(ChompRoute, ResamplesEvenlyByArcLength) {
  const std::vector<Vec2> poly = {{0, 0}, {3, 0}, {3, 4}};
  const std::vector<Vec2> pts = resample_polyline(poly, 8);  // 7 pieces of 1 m
  ASSERT_EQ(pts.size(), 8u);
  EXPECT_EQ(pts.front(), poly.front());
  EXPECT_EQ(pts.back(), poly.back());
  EXPECT_TRUE(pts[3].isApprox(Vec2(3, 0)));
  EXPECT_TRUE(pts[5].isApprox(Vec2(3, 2)));
  EXPECT_DOUBLE_EQ(polyline_length(poly), 7.0);
}

TEST(ChompRoute, PlannerStartsFromTheRouteAndStaysClear) {
  Scenario s;
  s.world.obstacles.push_back(Obstacle::box({0, 0}, {8.0, 2.6}, 0.0));
  s.vehicles.push_back(test::make_vehicle("agv", {0.5, -5}, {-0.5, 5}, test::agv_model()));
  s.planner = *planner_preset("default");
  ASSERT_EQ(s.planner.initial, InitialTrajectory::route);
  const PlanResult routed = plan_chomp(s);
  EXPECT_GT(test::measure_car_plan(s, routed).obstacle_clearance, 0.3);
  s.planner.initial = InitialTrajectory::line;
  const PlanResult straight = plan_chomp(s);
  EXPECT_LT(test::measure_car_plan(s, straight).obstacle_clearance, 0.0)
      << "the line start stays stuck in the box";
  // The horizon grows with the route, so the route is driven at cruise speed.
  EXPECT_GT(routed.trajectories[0].dt, straight.trajectories[0].dt);
}

}  // namespace
}  // namespace fleetbed
