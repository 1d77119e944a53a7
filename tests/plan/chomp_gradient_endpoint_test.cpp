// Gradients of what endpoint headings add to the CHOMP smoothness and curvature terms
// (virtual waypoints, the tangent arc at the ends) against central finite differences
// (finite_difference.h), and the end term against the plan measure.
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

// AGVs whose start and goal headings are random (not along the trip), so that the
// endpoint-heading parts of the smoothness and curvature terms are active.
Scenario random_heading_scenario(int vehicles, unsigned seed) {
  Scenario s = random_scenario(vehicles, seed, true);
  std::mt19937 rng(seed + 1000u);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (VehicleSpec& v : s.vehicles) {
    v.start.heading = angle(rng);
    v.goal.heading = angle(rng);
  }
  return s;
}

TEST(ChompGradient, SmoothnessWithEndpointHeadingsIsExactAndItsHessianIsTheMetric) {
  for (int vehicles : kFleetSizes) {
    const Scenario s = random_heading_scenario(vehicles, 90u + static_cast<unsigned>(vehicles));
    const ChompProblem p = problem_of(s);
    for (int r = 0; r < vehicles; ++r) ASSERT_TRUE(p.endpoint_headings[static_cast<size_t>(r)]);
    const Waypoints xi = random_waypoints(p, 31);
    Waypoints g;
    smoothness_term(p, xi, g);
    Waypoints scratch;
    check_gradient(
        xi, [&](const Waypoints& x) { return smoothness_term(p, x, scratch); }, g,
        "smoothness with endpoint headings, " + std::to_string(vehicles) + " vehicles");
    // The gradient is affine, A xi + b, with A the block the covariant step factorises:
    // (2, -1) s plus endpoint_metric_extra in the first and last rows.
    Waypoints g0;
    smoothness_term(p, Waypoints::Zero(2, xi.cols()), g0);
    const int n = p.waypoints;
    const double sc = p.metric_scale;
    for (int r = 0; r < vehicles; ++r)
      for (int k = 1; k <= n; ++k) {
        Vec2 a_xi = 2.0 * sc * xi.col(p.column(r, k));
        if (k > 1) a_xi -= sc * xi.col(p.column(r, k - 1));
        if (k < n) a_xi -= sc * xi.col(p.column(r, k + 1));
        if (k == 1) a_xi += endpoint_metric_extra(p) * xi.col(p.column(r, k));
        if (k == n) a_xi += endpoint_metric_extra(p) * xi.col(p.column(r, k));
        EXPECT_LT((g.col(p.column(r, k)) - g0.col(p.column(r, k)) - a_xi).norm(), 1e-9)
            << "vehicle " << r << ", k " << k;
      }
  }
}

TEST(ChompGradient, CurvatureTermWithEndpointHeadingsIsExact) {
  for (bool goal_arc : {false, true})
    for (int vehicles : kFleetSizes) {
      Scenario s = random_heading_scenario(vehicles, 100u + static_cast<unsigned>(vehicles));
      s.planner.goal_heading_arc = goal_arc;
      const ChompProblem p = problem_of(s);
      const Waypoints xi = random_waypoints(p, 37);
      Waypoints g;
      const double with_ends = curvature_term(p, xi, g);
      ChompProblem without = p;
      std::fill(without.endpoint_headings.begin(), without.endpoint_headings.end(), false);
      Waypoints unused;
      EXPECT_GT(with_ends, curvature_term(without, xi, unused))
          << "random headings turn tighter than R_min at an end";
      check_gradient(
          xi, [&](const Waypoints& x) { return curvature_term(p, x, unused); }, g,
          "curvature with endpoint headings, goal arc " + std::to_string(goal_arc) + ", " +
              std::to_string(vehicles) + " vehicles",
          1e-5, 1e-6, 1e-7);
    }
}

TEST(ChompGradient, TangentArcGradientIsTheEndMeasureAndExact) {
  // Ahead of the heading the end term's curvature is the plan measure's tangent arc; behind
  // it never less than the measure; its gradient is checked against FD on both sides (not
  // across the 90 deg seam, where the gradient jumps).
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  int ahead = 0;
  int behind = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vec2 from(u(rng), u(rng));
    const double heading = angle(rng);
    const Vec2 h(std::cos(heading), std::sin(heading));
    const Vec2 to(u(rng), u(rng));
    const Vec2 chord = to - from;
    if (chord.norm() < 0.1 || std::abs(h.dot(chord)) < 0.05 * chord.norm()) continue;
    const TangentArcGradient arc = tangent_arc_gradient(from, h, to);
    ASSERT_TRUE(arc.defined);
    const double measure = std::abs(tangent_arc_curvature(from, heading, to));
    if (h.dot(chord) > 0.0) {
      ++ahead;
      EXPECT_NEAR(arc.curvature, measure, 1e-12 * (1.0 + measure)) << "trial " << trial;
    } else {
      ++behind;
      EXPECT_GE(arc.curvature, measure - 1e-12) << "trial " << trial;
    }
    const Eigen::Vector2d x = to;
    check_gradient(
        x, [&](const Eigen::Vector2d& p) { return tangent_arc_gradient(from, h, p).curvature; },
        Eigen::Vector2d(arc.d_to), "tangent arc, trial " + std::to_string(trial), 1e-5, 1e-6, 1e-7);
  }
  EXPECT_GT(ahead, 50);
  EXPECT_GT(behind, 50);
  // Straight behind the measure says 2/d, the term 4/d: a waypoint there is pulled forward.
  const TangentArcGradient back = tangent_arc_gradient({0.0, 0.0}, {1.0, 0.0}, {-0.5, 1e-3});
  EXPECT_NEAR(back.curvature, 8.0, 1e-4);
  EXPECT_GT(back.d_to.x(), 0.0) << "descent moves the waypoint towards the front";
}

// Waypoints k = 1 ... n of every vehicle on the straight line between its ends, except the
// first and the last, which leave the start and reach the goal off their headings by the
// given angles (rad), one nominal step away.
Waypoints line_with_end_angles(const ChompProblem& p, double start_off, double goal_off) {
  ChompProblem line = p;
  line.params.initial = InitialTrajectory::line;
  Waypoints xi = initial_waypoints(line);
  const int n = p.waypoints;
  for (int r = 0; r < p.vehicles; ++r) {
    const size_t i = static_cast<size_t>(r);
    const double step = (p.starts[i] - p.before_start[i]).norm();
    const double hs = p.start_headings[i] + start_off;
    const double hg = p.goal_headings[i] + goal_off;
    xi.col(p.column(r, 1)) = p.starts[i] + step * Vec2(std::cos(hs), std::sin(hs));
    xi.col(p.column(r, n)) = p.goals[i] - step * Vec2(std::cos(hg), std::sin(hg));
  }
  return xi;
}

Trajectory trajectory_of(const ChompProblem& p, const Waypoints& xi, int r) {
  Trajectory tr;
  for (int k = 0; k <= p.waypoints + 1; ++k) tr.points.push_back(p.point(xi, r, k));
  const size_t i = static_cast<size_t>(r);
  tr.end_headings = EndHeadings{p.start_headings[i], p.goal_headings[i]};
  return tr;
}

TEST(ChompGradient, EndTermIsThePlanMeasureAtTheEnds) {
  // What endpoint headings add to F_curv is exactly 1/2 max(0, |kappa| - limit)^2 of the
  // curvatures the plan measure reports at waypoint 0 (always) and n + 1 (with
  // goal_heading_arc; without it the goal keeps the Menger curvature through the virtual
  // waypoint past the goal).
  for (bool goal_arc : {true, false})
    for (int vehicles : kFleetSizes) {
      Scenario s = random_heading_scenario(vehicles, 120u + static_cast<unsigned>(vehicles));
      s.planner.goal_heading_arc = goal_arc;
      const ChompProblem p = problem_of(s);
      ChompProblem without = p;
      std::fill(without.endpoint_headings.begin(), without.endpoint_headings.end(), false);
      const std::string what =
          std::to_string(vehicles) + " vehicles, goal arc " + std::to_string(goal_arc);
      for (double off : {0.05, 0.3, -0.6, 1.2}) {
        const Waypoints xi = line_with_end_angles(p, off, -0.7 * off);
        Waypoints g;
        Waypoints unused;
        const double added = curvature_term(p, xi, g) - curvature_term(without, xi, unused);
        double expected = 0.0;
        const auto hinge = [](double kappa, double limit) {
          return 0.5 * std::pow(std::max(0.0, std::abs(kappa) - limit), 2);
        };
        for (int r = 0; r < vehicles; ++r) {
          const size_t i = static_cast<size_t>(r);
          const std::vector<double> kappa = waypoint_curvatures(trajectory_of(p, xi, r));
          const double limit = p.curvature_limits[i];
          expected += hinge(kappa.front(), limit);
          expected += goal_arc ? hinge(kappa.back(), limit)
                               : hinge(menger_curvature(xi.col(p.column(r, p.waypoints)),
                                                        p.goals[i], p.after_goal[i]),
                                       limit);
        }
        EXPECT_NEAR(added, expected, 1e-12 * (1.0 + expected)) << what << ", " << off << " rad off";
        if (std::abs(off) >= 0.3) {
          EXPECT_GT(added, 0.0) << what;
        }
        check_gradient(
            xi, [&](const Waypoints& x) { return curvature_term(p, x, unused); }, g,
            "curvature at the ends, " + what, 1e-5, 1e-6, 1e-7);
      }
    }
}

TEST(ChompGradient, EndTermRejectsATurnTheVirtualWaypointMengerAccepted) {
  // An AGV (R_min 1.14 m) at the origin facing +x, steps of 0.5 m. A first step 20 deg off
  // the heading: the Menger curvature through the virtual waypoint behind the start (the
  // end term until 2026-12-15) is 2 sin(10 deg) / 0.5 = 0.69 1/m, under the limit 0.9 kappa_max,
  // but the car has to drive the arc tangent to its heading, 2 sin(20 deg) / 0.5 = 1.37 1/m,
  // 1.56 times kappa_max. The end term now sees that arc; at 8 deg (0.56 1/m) it stays quiet.
  Scenario s;
  s.vehicles.push_back(test::make_vehicle("agv", {0.0, 0.0}, {10.0, 0.0}, test::agv_model()));
  s.planner = *planner_preset("default");
  s.planner.waypoints = 19;
  const ChompProblem p = problem_of(s);
  ASSERT_TRUE(p.endpoint_headings[0]);
  ASSERT_NEAR((p.starts[0] - p.before_start[0]).norm(), 0.5, 1e-12);
  const double kappa_max = test::agv_model().max_curvature();
  const double limit = p.curvature_limits[0];
  ChompProblem without = p;
  without.endpoint_headings[0] = false;
  Waypoints unused;
  const double degree = kPi / 180.0;

  const Waypoints tight = line_with_end_angles(p, 20.0 * degree, 0.0);
  const Vec2 q1 = tight.col(p.column(0, 1));
  EXPECT_LT(std::abs(menger_curvature(p.before_start[0], p.starts[0], q1)), limit)
      << "the old end term accepted it";
  EXPECT_GT(std::abs(waypoint_curvatures(trajectory_of(p, tight, 0)).front()), 1.5 * kappa_max)
      << "the plan measure does not";
  Waypoints g;
  Waypoints g_without;
  EXPECT_GT(curvature_term(p, tight, g), curvature_term(without, tight, g_without))
      << "the new end term does not either";
  EXPECT_GT((g - g_without).col(p.column(0, 1)).y(), 0.0)
      << "a step against its gradient turns q_1 back to the heading";

  const Waypoints gentle = line_with_end_angles(p, 8.0 * degree, 0.0);
  EXPECT_LT(std::abs(waypoint_curvatures(trajectory_of(p, gentle, 0)).front()), limit);
  EXPECT_EQ(curvature_term(p, gentle, g), curvature_term(without, gentle, unused));

  // The same turn into the goal heading: without goal_heading_arc (the default) the goal
  // keeps the virtual-waypoint Menger and accepts it; with the key the goal arc does not.
  const Waypoints into_goal = line_with_end_angles(p, 0.0, 20.0 * degree);
  EXPECT_GT(std::abs(waypoint_curvatures(trajectory_of(p, into_goal, 0)).back()), 1.5 * kappa_max);
  EXPECT_EQ(curvature_term(p, into_goal, g), curvature_term(without, into_goal, unused));
  ChompProblem with_goal_arc = p;
  with_goal_arc.params.goal_heading_arc = true;
  EXPECT_GT(curvature_term(with_goal_arc, into_goal, g),
            curvature_term(without, into_goal, unused));
}

TEST(ChompGradient, EndpointHeadingsNeedACarLikeVehicleAndTheKey) {
  Scenario s = random_heading_scenario(2, 110);
  s.vehicles[1].model = test::point_model();
  ChompProblem p = problem_of(s);
  EXPECT_TRUE(p.endpoint_headings[0]);
  EXPECT_FALSE(p.endpoint_headings[1]) << "a point vehicle has no turning radius";
  s.planner.endpoint_headings = false;
  p = problem_of(s);
  EXPECT_FALSE(p.endpoint_headings[0]);
  EXPECT_FALSE(p.endpoint_headings[1]);
}

}  // namespace
}  // namespace fleetbed
