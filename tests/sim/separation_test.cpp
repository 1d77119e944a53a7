// The separation and clearance meters (sim/src/measurement.h) against the definitions:
// after every step, the smallest footprint distance over all pairs (of vehicles; of a
// vehicle and an obstacle) and all steps so far, by brute force.
#include "measurement.h"

#include "fleetbed/core/geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace fleetbed::sim {
namespace {

double brute_force_minimum(const Scenario& scenario, const std::vector<Pose>& poses) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poses.size(); ++i)
    for (size_t j = i + 1; j < poses.size(); ++j) {
      const VehicleModel& a = scenario.vehicles[i].model;
      const VehicleModel& b = scenario.vehicles[j].model;
      best = std::min(
          best, convex_polygon_distance(
                    rectangle_corners(poses[i].position(), poses[i].heading, a.length, a.width),
                    rectangle_corners(poses[j].position(), poses[j].heading, b.length, b.width)));
    }
  return best;
}

// Vehicles of two sizes wander on smooth random curves through a small yard, so that pairs
// approach, pass and leave, and each moves far more than the list's skin: the candidate
// list is rebuilt many times along the way.
TEST(SeparationMeter, MatchesTheBruteForceMinimumEveryStep) {
  for (unsigned seed : {1u, 2u, 3u}) {
    Scenario scenario;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int n = 14;
    std::vector<Pose> poses(n);
    std::vector<double> speed(n), turn(n);
    for (int i = 0; i < n; ++i) {
      VehicleSpec v;
      v.name = "v" + std::to_string(i);
      if (i % 3 == 0) v.model = *named_vehicle_model("straddle_carrier");
      scenario.vehicles.push_back(v);
      poses[static_cast<size_t>(i)] = {12.0 * u(rng), 12.0 * u(rng), kPi * u(rng)};
      speed[static_cast<size_t>(i)] = 1.0 + 0.5 * u(rng);
    }
    SeparationMeter meter(scenario);
    double expected = std::numeric_limits<double>::infinity();
    const double dt = 0.05;
    for (int step = 0; step < 400; ++step) {
      meter.add(poses);
      expected = std::min(expected, brute_force_minimum(scenario, poses));
      ASSERT_NEAR(meter.minimum(), expected, 1e-4) << "seed " << seed << " step " << step;
      ASSERT_LE(expected, meter.minimum() + 1e-12) << "never above the true minimum";
      for (size_t i = 0; i < poses.size(); ++i) {
        turn[i] = std::clamp(turn[i] + 0.3 * u(rng), -0.8, 0.8);
        Pose& p = poses[i];
        p.heading = wrap_angle(p.heading + turn[i] * dt);
        p.x += speed[i] * std::cos(p.heading) * dt;
        p.y += speed[i] * std::sin(p.heading) * dt;
        // A soft yard: steer back towards the middle when far out.
        if (std::hypot(p.x, p.y) > 15.0)
          p.heading = wrap_angle(std::atan2(-p.y, -p.x) + 0.3 * u(rng));
      }
    }
    EXPECT_GT(meter.rebuilds(), 20) << "the vehicles travel about 20 m each, far beyond the skin";
  }
}

TEST(SeparationMeter, OneVehicleHasNoSeparation) {
  Scenario scenario;
  scenario.vehicles.push_back(VehicleSpec{});
  SeparationMeter meter(scenario);
  meter.add({Pose{0.0, 0.0, 0.0}});
  EXPECT_TRUE(std::isinf(meter.minimum()));
}

// The clearance meter (obstacles on a grid) against the definition: the smallest distance
// from any footprint to any obstacle, over all steps so far, by brute force over every
// pair, equal to the bit. A yard of 120 obstacles of the three kinds and of very different
// sizes (so that cells are smaller than some), 12 vehicles wandering through and out of it
// (so that queries leave the grid), overlaps included (negative distances).
TEST(ClearanceMeter, MatchesTheBruteForceMinimumEveryStep) {
  for (unsigned seed : {4u, 5u}) {
    Scenario scenario;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 120; ++k) {
      const Vec2 c(20.0 * u(rng), 20.0 * u(rng));
      const double size = k % 10 == 0 ? 6.0 : 0.6 + 0.4 * u(rng);
      if (k % 3 == 0)
        scenario.world.obstacles.push_back(Obstacle::circle(c, 0.5 * size));
      else if (k % 3 == 1)
        scenario.world.obstacles.push_back(Obstacle::box(c, Vec2(size, 0.5 * size), kPi * u(rng)));
      else
        scenario.world.obstacles.push_back(
            Obstacle::polygon({c, c + Vec2(size, 0.1), c + Vec2(0.3, size)}));
    }
    const int n = 12;
    std::vector<Pose> poses(n);
    std::vector<double> turn(n, 0.0);
    for (int i = 0; i < n; ++i) {
      VehicleSpec v;
      v.name = "v" + std::to_string(i);
      if (i % 4 == 0) v.model = *named_vehicle_model("straddle_carrier");
      scenario.vehicles.push_back(v);
      poses[static_cast<size_t>(i)] = {25.0 * u(rng), 25.0 * u(rng), kPi * u(rng)};
    }
    ClearanceMeter meter(scenario);
    double expected = std::numeric_limits<double>::infinity();
    for (int step = 0; step < 300; ++step) {
      meter.add(poses);
      for (size_t i = 0; i < poses.size(); ++i) {
        const VehicleModel& m = scenario.vehicles[i].model;
        const std::vector<Vec2> footprint =
            rectangle_corners(poses[i].position(), poses[i].heading, m.length, m.width);
        for (const Obstacle& o : scenario.world.obstacles)
          expected = std::min(expected, polygon_obstacle_distance(footprint, o));
      }
      ASSERT_EQ(meter.minimum(), expected) << "seed " << seed << " step " << step;
      for (size_t i = 0; i < poses.size(); ++i) {
        turn[i] = std::clamp(turn[i] + 0.3 * u(rng), -0.8, 0.8);
        Pose& p = poses[i];
        p.heading = wrap_angle(p.heading + turn[i] * 0.1);
        p.x += 0.25 * std::cos(p.heading);
        p.y += 0.25 * std::sin(p.heading);
        if (std::hypot(p.x, p.y) > 30.0)
          p.heading = wrap_angle(std::atan2(-p.y, -p.x) + 0.3 * u(rng));
      }
    }
    EXPECT_LT(expected, 0.0) << "the wanderers ran into something: overlaps were measured";
  }
}

// One vehicle at a time driven straight at an obstacle of the same yard from 12 m away, from
// every side: its clearance falls at every step, so every step's query must reach the
// obstacle it approaches (a grid query short on any side misses it).
TEST(ClearanceMeter, FollowsAVehicleApproachingFromEverySide) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scenario scenario;
  for (int k = 0; k < 120; ++k) {
    const Vec2 c(20.0 * u(rng), 20.0 * u(rng));
    const double size = k % 10 == 0 ? 6.0 : 0.6 + 0.4 * u(rng);
    if (k % 2 == 0)
      scenario.world.obstacles.push_back(Obstacle::circle(c, 0.5 * size));
    else
      scenario.world.obstacles.push_back(Obstacle::box(c, Vec2(size, 0.5 * size), kPi * u(rng)));
  }
  scenario.vehicles.push_back(VehicleSpec{});
  const VehicleModel& m = scenario.vehicles[0].model;
  int records = 0;
  for (int path = 0; path < 48; ++path) {
    const Obstacle& target = scenario.world.obstacles[static_cast<size_t>(path * 5 % 120)];
    const double angle = kPi * path / 24.0;  // 48 directions around the circle
    const Vec2 towards(-std::cos(angle), -std::sin(angle));
    Pose pose{target.center.x() - 12.0 * towards.x(), target.center.y() - 12.0 * towards.y(),
              kPi * u(rng)};
    ClearanceMeter meter(scenario);
    double expected = std::numeric_limits<double>::infinity();
    for (int step = 0; step < 110; ++step) {
      meter.add({pose});
      const std::vector<Vec2> footprint =
          rectangle_corners(pose.position(), pose.heading, m.length, m.width);
      double now = std::numeric_limits<double>::infinity();
      for (const Obstacle& o : scenario.world.obstacles)
        now = std::min(now, polygon_obstacle_distance(footprint, o));
      if (now < expected) ++records;
      expected = std::min(expected, now);
      ASSERT_EQ(meter.minimum(), expected) << "path " << path << " step " << step;
      pose.x += 0.1 * towards.x();
      pose.y += 0.1 * towards.y();
    }
  }
  EXPECT_GT(records, 48 * 40) << "the clearance fell at most steps";
}

TEST(ClearanceMeter, NoObstaclesNoClearance) {
  Scenario scenario;
  scenario.vehicles.push_back(VehicleSpec{});
  ClearanceMeter meter(scenario);
  meter.add({Pose{0.0, 0.0, 0.0}});
  EXPECT_TRUE(std::isinf(meter.minimum()));
}

}  // namespace
}  // namespace fleetbed::sim
