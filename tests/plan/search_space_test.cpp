// The search planner's collision tests (plan/search_space.h) against the exact geometry:
// the clearance field never exceeds the distance to the nearest obstacle and is within a
// cell diagonal of it; the field-first static test and the disc-first vehicle test give the
// answers of the exact polygon tests on random poses; a motion placed from a pose is the
// motion driven from it.
#include "plan/search_space.h"

#include "fleetbed/scenario/generators.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fleetbed::search {
namespace {

World cluttered_world() {
  World w;
  w.bounds = Bounds{{0.0, 0.0}, {20.0, 12.0}};
  w.obstacles.push_back(Obstacle::circle({5.0, 5.0}, 0.8));
  w.obstacles.push_back(Obstacle::circle({12.0, 3.0}, 1.5));
  w.obstacles.push_back(Obstacle::box({9.0, 8.0}, {3.0, 1.0}, 0.4));
  w.obstacles.push_back(Obstacle::polygon({{15.0, 7.0}, {18.0, 8.0}, {16.0, 10.0}}));
  return w;
}

double nearest_obstacle(const World& w, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : w.obstacles) best = std::min(best, signed_distance(o, p).value);
  return best;
}

TEST(SearchSpace, ClearanceFieldIsALowerBoundWithinACellDiagonal) {
  const World w = cluttered_world();
  const double reach = 2.0, spacing = 0.1;
  const ClearanceField field(w, *w.bounds, reach, spacing);
  SeededRandom rng(11);
  for (int i = 0; i < 20000; ++i) {
    const Vec2 p(rng.uniform(0.0, 20.0), rng.uniform(0.0, 12.0));
    const double exact = nearest_obstacle(w, p);
    const double bound = field.lower_bound(p);
    ASSERT_LE(bound, exact) << p.transpose();
    // The cell centre is at most a half diagonal away: the bound loses at most a diagonal.
    ASSERT_GE(bound, std::min(exact, reach) - std::sqrt(2.0) * spacing - 1e-6) << p.transpose();
  }
  EXPECT_LT(field.lower_bound({-0.5, 3.0}), 0.0);  // outside the grid: nothing known
}

TEST(SearchSpace, FieldFirstStaticTestGivesTheExactAnswers) {
  const World w = cluttered_world();
  const VehicleModel agv = *named_vehicle_model("agv");
  const ClearanceField field(w, *w.bounds, agv.bounding_radius() + 0.6, 0.1);
  const CollisionWorld fast(w, *w.bounds, agv, &field, 0.1, 0.15);
  SeededRandom rng(12);
  int free = 0, blocked = 0;
  for (int i = 0; i < 20000; ++i) {
    const Pose pose{rng.uniform(0.0, 20.0), rng.uniform(0.0, 12.0), rng.uniform(-kPi, kPi)};
    const bool exact = fast.static_free_exact(pose);
    ASSERT_EQ(fast.static_free(pose), exact) << pose.x << " " << pose.y << " " << pose.heading;
    (exact ? free : blocked) += 1;
  }
  EXPECT_GT(free, 2000);
  EXPECT_GT(blocked, 2000);
}

TEST(SearchSpace, DiscFirstVehicleTestGivesThePolygonAnswers) {
  const VehicleModel agv = *named_vehicle_model("agv");
  const World empty;
  const Bounds area{{-10.0, -10.0}, {10.0, 10.0}};
  const CollisionWorld world(empty, area, agv, nullptr, 0.1, 0.15);
  SeededRandom rng(13);
  int free = 0, touching = 0;
  for (int i = 0; i < 4000; ++i) {
    // Another agv at 2 random poses in a 3 m square, against 2 of ours at the same samples.
    Reservation other;
    other.model = agv;
    std::vector<Pose> mine;
    for (int k = 0; k < 2; ++k) {
      other.poses.push_back({rng.uniform(0.0, 3.0), rng.uniform(0.0, 3.0), rng.uniform(-kPi, kPi)});
      mine.push_back({rng.uniform(0.0, 3.0), rng.uniform(0.0, 3.0), rng.uniform(-kPi, kPi)});
    }
    other.index();
    bool exact = true;
    for (int k = 0; k < 2; ++k)
      exact = exact && convex_polygon_distance(vehicle_footprint(agv, mine[k]),
                                               vehicle_footprint(agv, other.poses[k])) >= 0.15;
    ASSERT_EQ(world.dynamic_free(mine, 0, {&other}), exact);
    (exact ? free : touching) += 1;
  }
  EXPECT_GT(free, 100);
  EXPECT_GT(touching, 100);
}

TEST(SearchSpace, PlacedMotionIsTheMotionDrivenFromThePose) {
  const double dt = 0.02;
  const Pose from{3.0, -2.0, 2.5};
  const Motion motions[] = {{0.5, Gear::forward, 3, 40, 0.0, 1.2, false},
                            {-0.7, Gear::reverse, 0, 30, 0.8, 0.0, false},
                            {0.0, Gear::forward, 0, 20, 0.0, 0.6, true}};
  for (const Motion& m : motions) {
    Samples driven, local, placed;
    append_motion(from, Gear::reverse, m, dt, driven);
    append_motion(Pose{0.0, 0.0, 0.0}, Gear::reverse, m, dt, local);
    append_placed(from, local, placed);
    ASSERT_EQ(placed.poses.size(), driven.poses.size());
    EXPECT_EQ(placed.gears, driven.gears);
    for (std::size_t i = 0; i < driven.poses.size(); ++i) {
      EXPECT_NEAR(placed.poses[i].x, driven.poses[i].x, 1e-12);
      EXPECT_NEAR(placed.poses[i].y, driven.poses[i].y, 1e-12);
      EXPECT_NEAR(wrap_angle(placed.poses[i].heading - driven.poses[i].heading), 0.0, 1e-12);
    }
  }
}

}  // namespace
}  // namespace fleetbed::search
