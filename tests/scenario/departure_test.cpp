// Tests of the departure and arrival arcs (engine/src/scenario/departure.cpp) against
// geometry computed by hand for the agv (length 1.2 m, width 0.7 m, wheelbase 0.8 m, lock
// 35 deg): R = R_min = 0.8 / tan 35 deg = 1.142518 m; the rear axle 0.4 m behind the body
// centre; a quarter turn is pi R / 2 = 1.79466 m of rear-axle travel. A car at the origin
// heading +x has its front corners at (0.6, +-0.35), its rear corners at (-0.6, +-0.35);
// turning left its rear axle circles c = (-0.4, R).
#include "fleetbed/scenario/departure.h"

#include "fleetbed/scenario/scenario_loader.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fleetbed {
namespace {

const VehicleModel kAgv = *named_vehicle_model("agv");
const double kR = 0.8 / std::tan(deg_to_rad(35.0));
const Pose kOrigin{0.0, 0.0, 0.0};

/// A world whose only walls that matter are at x = lo and x = hi.
World walls_at(double lo, double hi) {
  World w;
  w.bounds = Bounds{Vec2(lo, -20.0), Vec2(hi, 20.0)};
  return w;
}

bool clear(ArcTurn turn, TripEnd end, const World& world,
           const std::vector<std::vector<Vec2>>& keep_out = {}) {
  return leave_arc_clear(kAgv, kOrigin, end, turn, departure_distance(kAgv), world, keep_out);
}

TEST(Departure, DistanceIsAQuarterTurnAtFullLock) {
  EXPECT_NEAR(kR, 1.142518, 1e-6);
  EXPECT_NEAR(departure_distance(kAgv), 0.5 * kPi * kR, 1e-12);
  EXPECT_EQ(departure_distance(*named_vehicle_model("point")), 0.0);
}

TEST(Departure, ArcPosesFollowTheRearAxleCircle) {
  const double d = departure_distance(kAgv);
  // Leaving left: the rear axle goes from (-0.4, 0) a quarter round c = (-0.4, R) to
  // (-0.4 + R, R), heading +y; the body centre is 0.4 m further along +y.
  auto left = arc_poses(kAgv, kOrigin, TripEnd::start, ArcTurn::left, d, 50);
  ASSERT_EQ(left.size(), 51u);
  EXPECT_NEAR(left.front().x, 0.0, 1e-12);
  EXPECT_NEAR(left.back().x, -0.4 + kR, 1e-12);
  EXPECT_NEAR(left.back().y, kR + 0.4, 1e-12);
  EXPECT_NEAR(left.back().heading, 0.5 * kPi, 1e-12);
  // Every body centre lies on the circle of radius hypot(R, 0.4) about c.
  for (const Pose& p : left)
    EXPECT_NEAR(std::hypot(p.x + 0.4, p.y - kR), std::hypot(kR, 0.4), 1e-12);
  const auto right = arc_poses(kAgv, kOrigin, TripEnd::start, ArcTurn::right, d, 50);
  EXPECT_NEAR(right.back().x, -0.4 + kR, 1e-12);
  EXPECT_NEAR(right.back().y, -kR - 0.4, 1e-12);
  EXPECT_NEAR(right.back().heading, -0.5 * kPi, 1e-12);
  const auto straight = arc_poses(kAgv, kOrigin, TripEnd::start, ArcTurn::straight, d, 4);
  EXPECT_NEAR(straight.back().x, d, 1e-12);
  EXPECT_NEAR(straight.back().y, 0.0, 1e-12);
  // Arriving left at the origin: the car came heading -y from rear axle (-0.4 - R, R),
  // body centre (-0.4 - R, R - 0.4), and the last pose is the goal itself.
  const auto arrive = arc_poses(kAgv, kOrigin, TripEnd::goal, ArcTurn::left, d, 50);
  EXPECT_NEAR(arrive.front().x, -0.4 - kR, 1e-12);
  EXPECT_NEAR(arrive.front().y, kR - 0.4, 1e-12);
  EXPECT_NEAR(arrive.front().heading, -0.5 * kPi, 1e-12);
  EXPECT_NEAR(arrive.back().x, 0.0, 1e-12);
  EXPECT_NEAR(arrive.back().y, 0.0, 1e-12);
}

// The issue's trap: a car 0.5 m in front of a wall, facing it (the wall at x = 1.1).
// Straight it hits the wall after 0.5 m. On a left turn its front-right corner
// (0.6, -0.35) circles c = (-0.4, R) at rho = hypot(1.0, R + 0.35) = 1.79655 m and passes
// the point of largest x, c.x + rho = 1.39655, after atan(R + 0.35) = 56.2 deg of turning,
// inside the quarter turn; the other corners reach less far (front-left: rho = 1.27625,
// x <= 0.876). The right turn is the mirror image.
TEST(Departure, ACarFacingAWallAtHalfAMetreCannotLeave) {
  const World wall = walls_at(-20.0, 1.1);
  EXPECT_FALSE(clear(ArcTurn::straight, TripEnd::start, wall));
  EXPECT_FALSE(clear(ArcTurn::left, TripEnd::start, wall));
  EXPECT_FALSE(clear(ArcTurn::right, TripEnd::start, wall));
  EXPECT_FALSE(departure_clear(kAgv, kOrigin, TripEnd::start, departure_distance(kAgv), wall, {}));
}

TEST(Departure, AnArcLeavesOnlyWhenItsSweepClearsTheWall) {
  const double reach = -0.4 + std::hypot(1.0, kR + 0.35);
  EXPECT_NEAR(reach, 1.39655, 1e-5);
  for (double wall_x : {1.38, reach - 2.0 * kSweepTolerance}) {
    EXPECT_FALSE(clear(ArcTurn::left, TripEnd::start, walls_at(-20.0, wall_x))) << wall_x;
    EXPECT_FALSE(clear(ArcTurn::right, TripEnd::start, walls_at(-20.0, wall_x))) << wall_x;
  }
  for (double wall_x : {1.42, reach + 2.0 * kSweepTolerance}) {
    EXPECT_TRUE(clear(ArcTurn::left, TripEnd::start, walls_at(-20.0, wall_x))) << wall_x;
    EXPECT_TRUE(clear(ArcTurn::right, TripEnd::start, walls_at(-20.0, wall_x))) << wall_x;
    // Straight on the front reaches 0.6 + pi R / 2 = 2.39466: still blocked.
    EXPECT_FALSE(clear(ArcTurn::straight, TripEnd::start, walls_at(-20.0, wall_x))) << wall_x;
  }
  EXPECT_TRUE(clear(ArcTurn::straight, TripEnd::start, walls_at(-20.0, 2.42)));
  EXPECT_FALSE(clear(ArcTurn::straight, TripEnd::start, walls_at(-20.0, 2.37)));
}

// Arriving at a goal with a wall behind it. Straight, the rear was pi R / 2 further back:
// x = -0.6 - 1.79466 = -2.39466. Arriving on a left turn, the rear-right corner
// (-0.6, -0.35) circles c at rho = hypot(0.2, R + 0.35) = 1.50585 m, from the angle -97.6
// deg backwards through -180 deg (82.4 deg, inside the quarter turn): least x = c.x - rho
// = -1.90585; the front-right corner reaches x = -0.4 + 1.79655 cos(146.2 deg) = -1.893.
TEST(Departure, AGoalIsReachedOnlyWhenTheSweepBehindItIsClear) {
  const double reach = -0.4 - std::hypot(0.2, kR + 0.35);
  EXPECT_NEAR(reach, -1.90585, 1e-5);
  for (ArcTurn turn : {ArcTurn::left, ArcTurn::right}) {
    EXPECT_FALSE(clear(turn, TripEnd::goal, walls_at(-1.88, 20.0)));
    EXPECT_TRUE(clear(turn, TripEnd::goal, walls_at(-1.93, 20.0)));
    // Leaving the same pose forward never comes near a wall behind it.
    EXPECT_TRUE(clear(turn, TripEnd::start, walls_at(-0.62, 20.0)));
  }
  EXPECT_FALSE(clear(ArcTurn::straight, TripEnd::goal, walls_at(-1.93, 20.0)));
  EXPECT_FALSE(clear(ArcTurn::straight, TripEnd::goal, walls_at(-2.37, 20.0)));
  EXPECT_TRUE(clear(ArcTurn::straight, TripEnd::goal, walls_at(-2.42, 20.0)));
}

// Obstacles and other vehicles' footprints block like walls. A car parked ahead with its
// rear g metres in front of our front: straight on we reach 1.79466 m further.
TEST(Departure, ObstaclesAndParkedCarsBlock) {
  const World open;
  auto parked_ahead = [](double gap) {
    return std::vector<std::vector<Vec2>>{vehicle_footprint(kAgv, Pose{0.6 + gap + 0.6, 0.0, 0.0})};
  };
  EXPECT_FALSE(clear(ArcTurn::straight, TripEnd::start, open, parked_ahead(1.77)));
  EXPECT_TRUE(clear(ArcTurn::straight, TripEnd::start, open, parked_ahead(1.82)));
  // A left turn gets away from a car 0.85 m ahead (its rear at x = 1.45, beyond the
  // sweep's largest x, 1.39655) but not from one 0.3 m ahead (its rear at x = 0.9): the
  // front-right corner is still below y = 0.35 until x = -0.4 + rho cos(26.2 deg) = 1.212.
  EXPECT_FALSE(clear(ArcTurn::left, TripEnd::start, open, parked_ahead(0.3)));
  EXPECT_TRUE(clear(ArcTurn::left, TripEnd::start, open, parked_ahead(0.85)));
  // Every point of the left sweep lies within rho = 1.79655 m of c, and the front-right
  // corner gets there at (1.39655, R). A disc of radius 0.5 centred on the line y = R is
  // clear when its centre is more than rho + 0.5 from c and hit when less; the straight
  // and right sweeps stay below y = 0.35, away from it.
  World disc;
  disc.obstacles.push_back(Obstacle::circle(Vec2(1.39655 + 0.5 + 0.03, kR), 0.5));
  EXPECT_TRUE(clear(ArcTurn::left, TripEnd::start, disc));
  disc.obstacles[0] = Obstacle::circle(Vec2(1.39655 + 0.5 - 0.03, kR), 0.5);
  EXPECT_FALSE(clear(ArcTurn::left, TripEnd::start, disc));
  EXPECT_TRUE(clear(ArcTurn::straight, TripEnd::start, disc));
  EXPECT_TRUE(clear(ArcTurn::right, TripEnd::start, disc));
}

TEST(Departure, UnleaveableEndNamesTheVehicleAndTheEnd) {
  // The trap of generated yards: the start 0.5 m in front of a box, facing it; the box
  // spans y = -3 .. 3, so the arcs (largest x 1.397 at y = +-1.14) hit it too.
  const char* yaml = R"(
name: trap
world:
  bounds: [-15, -10, 15, 10]
  obstacles:
    - {box: {center: [1.6, 0], size: [1, 6]}}
vehicles:
  - {name: a, start: [0, 0, 0], goal: [-8, 0, 180], model: agv}
  - {name: b, start: [-8, 6, 0], goal: [5, 6, 0], model: agv}
)";
  ScenarioLoad load = load_scenario_text(yaml, "trap.yaml");
  ASSERT_TRUE(load.ok()) << load.error->to_string();
  auto problem = unleaveable_end(*load.scenario);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("vehicle 'a' start cannot be left"), std::string::npos) << *problem;
  // Turned round, it leaves straight, away from the box. A goal facing away from the box
  // with its rear 0.5 m from it (centre x = 2.1 + 0.5 + 0.6) is the same trap in reverse:
  // straight, left or right, the last quarter turn into it comes through the box.
  load.scenario->vehicles[0].start = Pose{0.0, 0.0, kPi};
  EXPECT_FALSE(unleaveable_end(*load.scenario)) << *unleaveable_end(*load.scenario);
  load.scenario->vehicles[1].goal = Pose{3.2, 0.0, 0.0};
  problem = unleaveable_end(*load.scenario);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("vehicle 'b' goal cannot be reached"), std::string::npos) << *problem;
  // Another vehicle's start 0.3 m ahead of a start blocks it as an obstacle would (the
  // box behind it closes the other way) ...
  load.scenario->vehicles[1].goal = Pose{5.0, 6.0, 0.0};
  load.scenario->vehicles[1].start = Pose{-1.5, 0.0, 0.0};
  problem = unleaveable_end(*load.scenario);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("vehicle 'a' start cannot be left"), std::string::npos) << *problem;
  EXPECT_NE(problem->find("other vehicles' starts"), std::string::npos) << *problem;
  // ... but its goal there does not: 'a' leaves before 'b' arrives (starts are checked
  // against starts, goals against goals).
  load.scenario->vehicles[1].start = Pose{-8.0, 6.0, 0.0};
  load.scenario->vehicles[1].goal = Pose{-1.5, 0.0, 0.0};
  EXPECT_FALSE(unleaveable_end(*load.scenario)) << *unleaveable_end(*load.scenario);
}

TEST(Departure, ThePointModelOnlyNeedsItsFootprintClear) {
  const VehicleModel point = *named_vehicle_model("point");
  const World wall = walls_at(-20.0, 0.05);
  EXPECT_TRUE(departure_clear(point, kOrigin, TripEnd::start, departure_distance(point), wall, {}));
  EXPECT_FALSE(departure_clear(point, Pose{0.06, 0.0, 0.0}, TripEnd::start, 0.0, wall, {}));
}

}  // namespace
}  // namespace fleetbed
