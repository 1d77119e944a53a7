// The gradients of the CHOMP objective against central finite differences, through the
// one shared tester in finite_difference.h, for 1, 2 and 5 vehicles on random
// non-degenerate trajectories (fixed seed). This file: smoothness and obstacle terms;
// chomp_gradient_interference_test.cpp: interference, curvature and speed;
// chomp_gradient_endpoint_test.cpp: the endpoint-heading parts.
//
// What is compared with what:
// - smoothness, interference `unit`, curvature: these gradients are exact gradients of
//   the recorded cost, so the term's gradient is checked against FD of the term's cost.
// - obstacle term and interference `obstacle`: the CHOMP functional gradient
//   |v| (P grad c - c kappa) (thesis eq. 3.10, 3.19) is NOT the gradient of the sum of the
//   costs over the waypoints. We check its two parts separately:
//   (a) the workspace gradient grad c(d(x)) of every shape, distance mode and cost against
//       FD of c(d(x)) (obstacle_workspace_cost, footprint_obstacle_cost,
//       pair_interference_cost);
//   (b) the composition: the term's gradient at each waypoint equals
//       |v| (P g - c kappa) built by hand here from the FD workspace gradient g, the
//       finite-difference velocity and acceleration (and, for `obstacle`, the frame rule);
//   (c) in ChompCostsTest the projection and the curvature vector on hand-made cases, and
//       here that on a fine smooth curve the functional gradient times dt matches FD of
//       the arc-length-weighted cost functional sum (c_t + c_{t+1})/2 |q_{t+1} - q_t| that
//       the paper derives it from (agreement up to the discretisation error).
// Footprint headings are an input of the terms and held fixed (J = I), so FD runs with
#include "chomp_gradient_support.h"
#include "finite_difference.h"
#include "planner_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace fleetbed {
namespace {

using test::central_difference;
using test::check_gradient;
using test::directions_of;
using test::hand_functional_gradient;
using test::kCosts;
using test::kFleetSizes;
using test::kModes;
using test::label;
using test::problem_of;
using test::random_scenario;
using test::random_waypoints;

TEST(ChompGradient, SmoothnessIsExactForBothScalings) {
  for (int vehicles : kFleetSizes)
    for (MetricScaling scaling : {MetricScaling::per_vehicle, MetricScaling::total_waypoints}) {
      Scenario s = random_scenario(vehicles, 11u + static_cast<unsigned>(vehicles), false);
      s.planner.metric = scaling;
      const ChompProblem p = problem_of(s);
      const Waypoints xi = random_waypoints(p, 5);
      Waypoints g;
      smoothness_term(p, xi, g);
      Waypoints scratch;
      check_gradient(
          xi, [&](const Waypoints& x) { return smoothness_term(p, x, scratch); }, g,
          "smoothness, " + std::to_string(vehicles) + " vehicles");
    }
}

TEST(ChompGradient, ObstacleWorkspaceGradientOfEveryShapeModeAndCost) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (DistanceMode mode : kModes)
    for (CostFunction cost : kCosts) {
      Scenario s = random_scenario(1, 1, false);
      s.planner.distance = mode;
      s.planner.obstacle_cost = cost;
      for (size_t shape = 0; shape < 3; ++shape) {
        Scenario one = s;
        one.world.obstacles = {s.world.obstacles[shape]};
        const ChompProblem p = problem_of(one);
        int active = 0;
        for (int trial = 0; trial < 40; ++trial) {
          const Vec2 x =
              one.world.obstacles[0].center + 0.6 * Vec2(u(rng), u(rng));  // around the shape
          const double radius = 0.3;
          const WorkspaceCost c = obstacle_workspace_cost(p, x, radius);
          if (c.value > 0.0) ++active;
          check_gradient(
              x, [&](const Vec2& y) { return obstacle_workspace_cost(p, y, radius).value; },
              c.gradient,
              std::string("obstacle workspace, shape ") + std::to_string(shape) + ", " +
                  enum_name(mode) + ", " + enum_name(cost));
        }
        EXPECT_GE(active, 8) << "too few sample points inside the cost's reach";
      }
    }
}

TEST(ChompGradient, FootprintObstacleCostWithHeldHeading) {
  for (CostFunction cost : kCosts) {
    Scenario s = random_scenario(2, 4, true);
    s.planner.distance = DistanceMode::surface;
    s.planner.obstacle_cost = cost;
    s.planner.safety_margin = 0.1;
    const ChompProblem p = problem_of(s);
    ASSERT_EQ(p.footprints[0].offsets.size(), 2u);
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> u(-4.0, 4.0);
    for (int trial = 0; trial < 30; ++trial) {
      const Vec2 x(u(rng), u(rng));
      const Vec2 dir = Vec2(u(rng), u(rng)).normalized();
      const WorkspaceCost c = footprint_obstacle_cost(p, 0, x, dir);
      check_gradient(
          x, [&](const Vec2& y) { return footprint_obstacle_cost(p, 0, y, dir).value; }, c.gradient,
          std::string("footprint obstacle, ") + enum_name(cost));
    }
  }
}

TEST(ChompGradient, ObstacleTermComposesWorkspaceGradient) {
  for (int vehicles : kFleetSizes)
    for (DistanceMode mode : kModes)
      for (CostFunction cost : kCosts)
        for (VelocityScheme scheme : {VelocityScheme::forward, VelocityScheme::central}) {
          Scenario s = random_scenario(vehicles, 20u + static_cast<unsigned>(vehicles),
                                       mode == DistanceMode::surface);
          s.planner.distance = mode;
          s.planner.obstacle_cost = cost;
          s.planner.velocity = scheme;
          const ChompProblem p = problem_of(s);
          const Waypoints xi = random_waypoints(p, 9);
          const Waypoints dirs = directions_of(p, xi);
          Waypoints g;
          obstacle_term(p, xi, dirs, g);
          Waypoints expected = Waypoints::Zero(2, xi.cols());
          for (int r = 0; r < p.vehicles; ++r)
            for (int k = 1; k <= p.waypoints; ++k) {
              const int col = p.column(r, k);
              const Vec2 dir = dirs.col(col);
              const auto f = [&](const Vec2& y) {
                return footprint_obstacle_cost(p, r, y, dir).value;
              };
              const Vec2 q = xi.col(col);
              const WaypointMotion m =
                  waypoint_motion(p.point(xi, r, k - 1), q, p.point(xi, r, k + 1), p.dt, scheme);
              expected.col(col) = hand_functional_gradient(m, f(q), central_difference(q, f));
            }
          test::expect_gradient_near(g, expected, 1e-5, 1e-7,
                                     "obstacle term, " + label(vehicles, mode, cost));
        }
}

TEST(ChompGradient, ObstacleFunctionalGradientMatchesArcLengthFunctionalOnAFineCurve) {
  Scenario s;
  s.world.obstacles.push_back(Obstacle::circle({0.0, 1.2}, 0.5));
  s.vehicles.push_back(test::make_vehicle("v", {-3.0, 0.0}, {3.0, 0.0}, test::point_model()));
  s.planner.waypoints = 400;
  s.planner.dt = 0.01;
  s.planner.distance = DistanceMode::surface;
  s.planner.obstacle_cost = CostFunction::chomp;
  s.planner.obstacle_epsilon = 2.0;
  s.planner.velocity = VelocityScheme::central;
  const ChompProblem p = problem_of(s);
  Waypoints xi(2, p.waypoints);
  for (int k = 1; k <= p.waypoints; ++k) {
    const double x = -3.0 + 6.0 * k / (p.waypoints + 1.0);
    xi.col(k - 1) = Vec2(x, 0.4 * std::sin(1.3 * x) + 0.1 * x);
  }
  const Waypoints dirs = directions_of(p, xi);
  Waypoints g;
  obstacle_term(p, xi, dirs, g);
  // The functional the gradient belongs to, discretised by the trapezoid rule.
  const auto functional = [&](const Waypoints& x) {
    double sum = 0.0;
    for (int k = 0; k <= p.waypoints; ++k) {
      const Vec2 a = p.point(x, 0, k);
      const Vec2 b = p.point(x, 0, k + 1);
      sum += 0.5 *
             (obstacle_workspace_cost(p, a, 0.0).value + obstacle_workspace_cost(p, b, 0.0).value) *
             (b - a).norm();
    }
    return sum;
  };
  const Waypoints numeric = central_difference(xi, functional, 1e-7);
  // Interior waypoints (the two ends see the pinned start and goal).
  const Waypoints analytic = g * p.dt;
  const double scale = numeric.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 1e-4);
  double worst = 0.0;
  for (int k = 5; k <= p.waypoints - 5; ++k)
    worst = std::max(worst, (analytic.col(k - 1) - numeric.col(k - 1)).norm());
  EXPECT_LT(worst, 0.03 * scale) << "functional gradient x dt vs FD of the arc-length functional";
}

}  // namespace
}  // namespace fleetbed
