#pragma once
// What the CHOMP gradient tests (chomp_gradient_*_test.cpp) share besides the
// finite-difference tester of finite_difference.h: a small world, random fleets and
// trajectories, and the obstacle-type functional gradient built by hand.

#include "plan/chomp_problem.h"
#include "plan/chomp_terms.h"
#include "planner_test_support.h"

#include <gtest/gtest.h>
#include <Eigen/Core>

#include <random>
#include <string>

namespace fleetbed::test {

inline World test_world() {
  World w;
  w.obstacles.push_back(Obstacle::circle({0.0, 0.0}, 1.0));
  w.obstacles.push_back(Obstacle::box({3.0, 1.0}, {2.0, 1.0}, 0.4));
  w.obstacles.push_back(Obstacle::polygon({{-3.0, 2.0}, {-1.5, 2.5}, {-2.5, 4.0}}));
  return w;
}

inline Scenario random_scenario(int vehicles, unsigned seed, bool agv) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  Scenario s;
  s.world = test_world();
  for (int r = 0; r < vehicles; ++r) {
    const Vec2 a(u(rng), u(rng));
    const Vec2 b(u(rng), u(rng));
    s.vehicles.push_back(
        make_vehicle("v" + std::to_string(r), a, b, agv ? agv_model() : point_model()));
  }
  s.planner.waypoints = 8;
  s.planner.dt = 0.7;
  s.planner.obstacle_range = 3.0;
  s.planner.obstacle_epsilon = 2.0;
  s.planner.interference_range = 4.0;
  s.planner.interference_epsilon = 4.0;
  s.planner.interference_side_bias = 0.0;
  return s;
}

inline ChompProblem problem_of(const Scenario& s) {
  ChompProblem p;
  const auto error = build_problem(s, p);
  EXPECT_FALSE(error.has_value()) << *error;
  return p;
}

// Straight lines with every waypoint moved by up to 0.4 m: non-degenerate and moving.
inline Waypoints random_waypoints(const ChompProblem& p, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  ChompProblem line = p;
  line.params.initial = InitialTrajectory::line;
  Waypoints xi = initial_waypoints(line);
  for (Eigen::Index i = 0; i < xi.size(); ++i) xi.data()[i] += u(rng);
  return xi;
}

inline Waypoints directions_of(const ChompProblem& p, const Waypoints& xi) {
  Waypoints d;
  waypoint_directions(p, xi, d);
  return d;
}

inline constexpr int kFleetSizes[] = {1, 2, 5};
inline constexpr DistanceMode kModes[] = {DistanceMode::center, DistanceMode::surface};
inline constexpr CostFunction kCosts[] = {CostFunction::cubic, CostFunction::chomp};

inline std::string label(int vehicles, DistanceMode m, CostFunction c) {
  return std::to_string(vehicles) + " vehicles, " + enum_name(m) + ", " + enum_name(c);
}

// |v| (P g - c kappa) by hand: P from the velocity, kappa = P a / |v|^2.
inline Vec2 hand_functional_gradient(const WaypointMotion& m, double c, const Vec2& g) {
  const double speed = m.velocity.norm();
  const Eigen::Matrix2d projection =
      Eigen::Matrix2d::Identity() - m.velocity * m.velocity.transpose() / (speed * speed);
  const Vec2 kappa = projection * m.acceleration / (speed * speed);
  return speed * (projection * g - c * kappa);
}

}  // namespace fleetbed::test
