// Gradients of the CHOMP interference, curvature and speed terms against central finite
// differences (finite_difference.h); chomp_gradient_obstacle_test.cpp says what is
// compared with what. Interference `unit`, curvature and speed are exact gradients of
// their recorded cost; interference `obstacle` is a CHOMP functional gradient, checked as
// its workspace gradient (pair_interference_cost) and its composition in each frame.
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

TEST(ChompGradient, PairInterferenceWorkspaceGradient) {
  for (DistanceMode mode : kModes)
    for (CostFunction cost : kCosts) {
      Scenario s = random_scenario(2, 31, true);
      s.planner.distance = mode;
      s.planner.interference_cost = cost;
      s.planner.safety_margin = 0.05;
      const ChompProblem p = problem_of(s);
      std::mt19937 rng(12);
      std::uniform_real_distribution<double> u(-2.0, 2.0);
      for (int trial = 0; trial < 30; ++trial) {
        const Vec2 a(u(rng), u(rng));
        const Vec2 b(u(rng), u(rng));
        const Vec2 da = Vec2(u(rng), u(rng)).normalized();
        const Vec2 db = Vec2(u(rng), u(rng)).normalized();
        const WorkspaceCost c = pair_interference_cost(p, 0, a, da, 1, b, db);
        check_gradient(
            a, [&](const Vec2& y) { return pair_interference_cost(p, 0, y, da, 1, b, db).value; },
            c.gradient,
            std::string("pair cost wrt r, ") + enum_name(mode) + ", " + enum_name(cost));
        check_gradient(
            b, [&](const Vec2& y) { return pair_interference_cost(p, 0, a, da, 1, y, db).value; },
            Vec2(-c.gradient),
            std::string("pair cost wrt s, ") + enum_name(mode) + ", " + enum_name(cost));
      }
    }
}

TEST(ChompGradient, InterferenceUnitIsExact) {
  for (int vehicles : kFleetSizes)
    for (DistanceMode mode : kModes)
      for (CostFunction cost : kCosts) {
        Scenario s = random_scenario(vehicles, 40u + static_cast<unsigned>(vehicles),
                                     mode == DistanceMode::surface);
        s.planner.distance = mode;
        s.planner.interference = InterferenceMethod::unit;
        s.planner.interference_cost = cost;
        const ChompProblem p = problem_of(s);
        const Waypoints xi = random_waypoints(p, 13);
        const Waypoints dirs = directions_of(p, xi);
        InterferenceScratch scratch;
        Waypoints g;
        const double c = interference_term(p, xi, dirs, scratch, g);
        if (vehicles > 1) {
          EXPECT_GT(c, 0.0) << "the random fleet should interfere";
        }
        Waypoints unused;
        check_gradient(
            xi, [&](const Waypoints& x) { return interference_term(p, x, dirs, scratch, unused); },
            g, "interference unit, " + label(vehicles, mode, cost));
      }
}

TEST(ChompGradient, InterferenceObstacleComposesInBothFrames) {
  for (int vehicles : kFleetSizes)
    for (DistanceMode mode : kModes)
      for (InterferenceFrame frame : {InterferenceFrame::first_listed, InterferenceFrame::own}) {
        Scenario s = random_scenario(vehicles, 50u + static_cast<unsigned>(vehicles),
                                     mode == DistanceMode::surface);
        s.planner.distance = mode;
        s.planner.interference = InterferenceMethod::obstacle;
        s.planner.interference_frame = frame;
        const ChompProblem p = problem_of(s);
        const Waypoints xi = random_waypoints(p, 17);
        const Waypoints dirs = directions_of(p, xi);
        InterferenceScratch scratch;
        Waypoints g;
        interference_term(p, xi, dirs, scratch, g);
        // Brute force over all pairs, not through the grid.
        Waypoints expected = Waypoints::Zero(2, xi.cols());
        for (int k = 1; k <= p.waypoints; ++k)
          for (int r = 0; r < p.vehicles; ++r)
            for (int q = r + 1; q < p.vehicles; ++q) {
              const int cr = p.column(r, k);
              const int cq = p.column(q, k);
              const Vec2 dr = dirs.col(cr);
              const Vec2 dq = dirs.col(cq);
              const Vec2 pq = xi.col(cq);
              const auto f = [&](const Vec2& y) {
                return pair_interference_cost(p, r, y, dr, q, pq, dq).value;
              };
              const Vec2 pr = xi.col(cr);
              const double c = f(pr);
              const Vec2 w = central_difference(pr, f);
              const WaypointMotion mr = waypoint_motion(
                  p.point(xi, r, k - 1), pr, p.point(xi, r, k + 1), p.dt, p.params.velocity);
              const WaypointMotion mq = waypoint_motion(
                  p.point(xi, q, k - 1), pq, p.point(xi, q, k + 1), p.dt, p.params.velocity);
              if (frame == InterferenceFrame::first_listed) {
                const Vec2 gr = hand_functional_gradient(mr, c, w);
                expected.col(cr) += gr;
                expected.col(cq) -= gr;  // the thesis demo: the same vector, minus, on s
              } else {
                expected.col(cr) += hand_functional_gradient(mr, c, w);
                expected.col(cq) += hand_functional_gradient(mq, c, -w);
              }
            }
        test::expect_gradient_near(g, expected, 1e-5, 1e-7,
                                   std::string("interference obstacle, ") + enum_name(frame) +
                                       ", " + label(vehicles, mode, CostFunction::cubic));
      }
}

TEST(ChompGradient, MengerCurvatureGradientMatchesGeometryMeasure) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix<double, 2, 3> abc;
    for (int i = 0; i < 6; ++i) abc.data()[i] = u(rng);
    const MengerGradient m = menger_curvature_gradient(abc.col(0), abc.col(1), abc.col(2));
    ASSERT_TRUE(m.defined);
    EXPECT_NEAR(m.curvature, menger_curvature(abc.col(0), abc.col(1), abc.col(2)),
                1e-9 * (1.0 + std::abs(m.curvature)));
    Eigen::Matrix<double, 2, 3> analytic;
    analytic << m.d_a, m.d_b, m.d_c;
    check_gradient(
        abc,
        [](const Eigen::Matrix<double, 2, 3>& x) {
          return menger_curvature(x.col(0), x.col(1), x.col(2));
        },
        analytic, "Menger curvature", 1e-5, 1e-6, 1e-7);
  }
}

TEST(ChompGradient, CurvatureTermIsExact) {
  for (int vehicles : kFleetSizes) {
    Scenario s = random_scenario(vehicles, 60u + static_cast<unsigned>(vehicles), true);
    s.planner.curvature_margin = 0.5;
    const ChompProblem p = problem_of(s);
    Waypoints xi = random_waypoints(p, 23);
    Waypoints g;
    const double c = curvature_term(p, xi, g);
    EXPECT_GT(c, 0.0) << "random waypoints should turn tighter than the limit somewhere";
    Waypoints unused;
    check_gradient(
        xi, [&](const Waypoints& x) { return curvature_term(p, x, unused); }, g,
        "curvature, " + std::to_string(vehicles) + " vehicles", 1e-5, 1e-6, 1e-7);
  }
}

TEST(ChompGradient, SpeedTermIsExact) {
  for (int vehicles : kFleetSizes) {
    Scenario s = random_scenario(vehicles, 80u + static_cast<unsigned>(vehicles), true);
    for (VehicleSpec& v : s.vehicles) v.model.max_speed = 0.4;  // many steps are faster
    const ChompProblem p = problem_of(s);
    const Waypoints xi = random_waypoints(p, 29);
    Waypoints g;
    EXPECT_GT(speed_term(p, xi, g), 0.0);
    Waypoints unused;
    check_gradient(
        xi, [&](const Waypoints& x) { return speed_term(p, x, unused); }, g,
        "speed, " + std::to_string(vehicles) + " vehicles");
  }
}

TEST(ChompGradient, CurvatureTermIgnoresPointVehicles) {
  Scenario s = random_scenario(2, 70, false);
  const ChompProblem p = problem_of(s);
  Waypoints g;
  EXPECT_EQ(curvature_term(p, random_waypoints(p, 1), g), 0.0);
  EXPECT_TRUE(g.isZero(0.0));
}

TEST(ChompGradient, SideBiasPushesEachVehicleToItsRight) {
  // Head-on along x: r drives +x, s drives -x, and they meet at the middle index.
  Scenario s;
  s.vehicles.push_back(test::make_vehicle("r", {-5.0, 0.0}, {5.0, 0.0}, test::point_model()));
  s.vehicles.push_back(test::make_vehicle("s", {5.0, 0.0}, {-5.0, 0.0}, test::point_model()));
  s.planner.waypoints = 9;
  s.planner.dt = 1.0;
  s.planner.initial = InitialTrajectory::line;
  s.planner.interference = InterferenceMethod::unit;
  s.planner.interference_side_bias = 0.5;
  s.planner.interference_range = 4.0;
  const ChompProblem p = problem_of(s);
  const Waypoints xi = initial_waypoints(p);
  const Waypoints dirs = directions_of(p, xi);
  InterferenceScratch scratch;
  Waypoints g;
  interference_term(p, xi, dirs, scratch, g);
  // Descent moves along -g: r (heading +x) to -y, s (heading -x) to +y.
  const int k = 4;  // close but not coincident
  EXPECT_GT(g(1, p.column(0, k)), 0.0);
  EXPECT_LT(g(1, p.column(1, k)), 0.0);
}

}  // namespace
}  // namespace fleetbed
