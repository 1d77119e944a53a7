// Every gradient of the CHOMP objective against central finite differences, through the
// one shared tester in finite_difference.h, for 1, 2 and 5 vehicles on random
// non-degenerate trajectories (fixed seed).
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
// them fixed too.
#include "plan/chomp_problem.h"
#include "plan/chomp_terms.h"
#include "finite_difference.h"
#include "planner_test_support.h"

#include <gtest/gtest.h>

#include <random>

namespace fleetbed {
namespace {

using test::check_gradient;
using test::central_difference;

World test_world() {
  World w;
  w.obstacles.push_back(Obstacle::circle({0.0, 0.0}, 1.0));
  w.obstacles.push_back(Obstacle::box({3.0, 1.0}, {2.0, 1.0}, 0.4));
  w.obstacles.push_back(Obstacle::polygon({{-3.0, 2.0}, {-1.5, 2.5}, {-2.5, 4.0}}));
  return w;
}

Scenario random_scenario(int vehicles, unsigned seed, bool agv) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  Scenario s;
  s.world = test_world();
  for (int r = 0; r < vehicles; ++r) {
    const Vec2 a(u(rng), u(rng));
    const Vec2 b(u(rng), u(rng));
    s.vehicles.push_back(test::make_vehicle("v" + std::to_string(r), a, b, agv ? test::agv_model() : test::point_model()));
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

ChompProblem problem_of(const Scenario& s) {
  ChompProblem p;
  const auto error = build_problem(s, p);
  EXPECT_FALSE(error.has_value()) << *error;
  return p;
}

// Straight lines with every waypoint moved by up to 0.4 m: non-degenerate and moving.
Waypoints random_waypoints(const ChompProblem& p, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  ChompProblem line = p;
  line.params.initial = InitialTrajectory::line;
  Waypoints xi = initial_waypoints(line);
  for (Eigen::Index i = 0; i < xi.size(); ++i) xi.data()[i] += u(rng);
  return xi;
}

Waypoints directions_of(const ChompProblem& p, const Waypoints& xi) {
  Waypoints d;
  waypoint_directions(p, xi, d);
  return d;
}

const int kFleetSizes[] = {1, 2, 5};
const DistanceMode kModes[] = {DistanceMode::center, DistanceMode::surface};
const CostFunction kCosts[] = {CostFunction::cubic, CostFunction::chomp};

std::string label(int vehicles, DistanceMode m, CostFunction c) {
  return std::to_string(vehicles) + " vehicles, " + enum_name(m) + ", " + enum_name(c);
}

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
      check_gradient(xi, [&](const Waypoints& x) { return smoothness_term(p, x, scratch); }, g,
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
          const Vec2 x = one.world.obstacles[0].center + 0.6 * Vec2(u(rng), u(rng));  // around the shape
          const double radius = 0.3;
          const WorkspaceCost c = obstacle_workspace_cost(p, x, radius);
          if (c.value > 0.0) ++active;
          check_gradient(x, [&](const Vec2& y) { return obstacle_workspace_cost(p, y, radius).value; }, c.gradient,
                         std::string("obstacle workspace, shape ") + std::to_string(shape) + ", " + enum_name(mode) +
                             ", " + enum_name(cost));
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
      check_gradient(x, [&](const Vec2& y) { return footprint_obstacle_cost(p, 0, y, dir).value; }, c.gradient,
                     std::string("footprint obstacle, ") + enum_name(cost));
    }
  }
}

// |v| (P g - c kappa) by hand: P from the velocity, kappa = P a / |v|^2.
Vec2 hand_functional_gradient(const WaypointMotion& m, double c, const Vec2& g) {
  const double speed = m.velocity.norm();
  const Eigen::Matrix2d projection = Eigen::Matrix2d::Identity() - m.velocity * m.velocity.transpose() / (speed * speed);
  const Vec2 kappa = projection * m.acceleration / (speed * speed);
  return speed * (projection * g - c * kappa);
}

TEST(ChompGradient, ObstacleTermComposesWorkspaceGradient) {
  for (int vehicles : kFleetSizes)
    for (DistanceMode mode : kModes)
      for (CostFunction cost : kCosts)
        for (VelocityScheme scheme : {VelocityScheme::forward, VelocityScheme::central}) {
          Scenario s = random_scenario(vehicles, 20u + static_cast<unsigned>(vehicles), mode == DistanceMode::surface);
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
              const auto f = [&](const Vec2& y) { return footprint_obstacle_cost(p, r, y, dir).value; };
              const Vec2 q = xi.col(col);
              const WaypointMotion m = waypoint_motion(p.point(xi, r, k - 1), q, p.point(xi, r, k + 1), p.dt, scheme);
              expected.col(col) = hand_functional_gradient(m, f(q), central_difference(q, f));
            }
          test::expect_gradient_near(g, expected, 1e-5, 1e-7, "obstacle term, " + label(vehicles, mode, cost));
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
      sum += 0.5 * (obstacle_workspace_cost(p, a, 0.0).value + obstacle_workspace_cost(p, b, 0.0).value) * (b - a).norm();
    }
    return sum;
  };
  const Waypoints numeric = central_difference(xi, functional, 1e-7);
  // Interior waypoints (the two ends see the pinned start and goal).
  const Waypoints analytic = g * p.dt;
  const double scale = numeric.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 1e-4);
  double worst = 0.0;
  for (int k = 5; k <= p.waypoints - 5; ++k) worst = std::max(worst, (analytic.col(k - 1) - numeric.col(k - 1)).norm());
  EXPECT_LT(worst, 0.03 * scale) << "functional gradient x dt vs FD of the arc-length functional";
}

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
        check_gradient(a, [&](const Vec2& y) { return pair_interference_cost(p, 0, y, da, 1, b, db).value; }, c.gradient,
                       std::string("pair cost wrt r, ") + enum_name(mode) + ", " + enum_name(cost));
        check_gradient(b, [&](const Vec2& y) { return pair_interference_cost(p, 0, a, da, 1, y, db).value; },
                       Vec2(-c.gradient), std::string("pair cost wrt s, ") + enum_name(mode) + ", " + enum_name(cost));
      }
    }
}

TEST(ChompGradient, InterferenceUnitIsExact) {
  for (int vehicles : kFleetSizes)
    for (DistanceMode mode : kModes)
      for (CostFunction cost : kCosts) {
        Scenario s = random_scenario(vehicles, 40u + static_cast<unsigned>(vehicles), mode == DistanceMode::surface);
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
        check_gradient(xi, [&](const Waypoints& x) { return interference_term(p, x, dirs, scratch, unused); }, g,
                       "interference unit, " + label(vehicles, mode, cost));
      }
}

TEST(ChompGradient, InterferenceObstacleComposesInBothFrames) {
  for (int vehicles : kFleetSizes)
    for (DistanceMode mode : kModes)
      for (InterferenceFrame frame : {InterferenceFrame::first_listed, InterferenceFrame::own}) {
        Scenario s = random_scenario(vehicles, 50u + static_cast<unsigned>(vehicles), mode == DistanceMode::surface);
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
              const auto f = [&](const Vec2& y) { return pair_interference_cost(p, r, y, dr, q, pq, dq).value; };
              const Vec2 pr = xi.col(cr);
              const double c = f(pr);
              const Vec2 w = central_difference(pr, f);
              const WaypointMotion mr = waypoint_motion(p.point(xi, r, k - 1), pr, p.point(xi, r, k + 1), p.dt, p.params.velocity);
              const WaypointMotion mq = waypoint_motion(p.point(xi, q, k - 1), pq, p.point(xi, q, k + 1), p.dt, p.params.velocity);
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
                                   std::string("interference obstacle, ") + enum_name(frame) + ", " +
                                       label(vehicles, mode, CostFunction::cubic));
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
    EXPECT_NEAR(m.curvature, menger_curvature(abc.col(0), abc.col(1), abc.col(2)), 1e-9 * (1.0 + std::abs(m.curvature)));
    Eigen::Matrix<double, 2, 3> analytic;
    analytic << m.d_a, m.d_b, m.d_c;
    check_gradient(abc, [](const Eigen::Matrix<double, 2, 3>& x) { return menger_curvature(x.col(0), x.col(1), x.col(2)); },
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
    check_gradient(xi, [&](const Waypoints& x) { return curvature_term(p, x, unused); }, g,
                   "curvature, " + std::to_string(vehicles) + " vehicles", 1e-5, 1e-6, 1e-7);
  }
}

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
    check_gradient(xi, [&](const Waypoints& x) { return smoothness_term(p, x, scratch); }, g,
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
        EXPECT_LT((g.col(p.column(r, k)) - g0.col(p.column(r, k)) - a_xi).norm(), 1e-9) << "vehicle " << r << ", k " << k;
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
      EXPECT_GT(with_ends, curvature_term(without, xi, unused)) << "random headings turn tighter than R_min at an end";
      check_gradient(xi, [&](const Waypoints& x) { return curvature_term(p, x, unused); }, g,
                     "curvature with endpoint headings, goal arc " + std::to_string(goal_arc) + ", " +
                         std::to_string(vehicles) + " vehicles", 1e-5, 1e-6, 1e-7);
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
    check_gradient(x, [&](const Eigen::Vector2d& p) { return tangent_arc_gradient(from, h, p).curvature; },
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
      const std::string what = std::to_string(vehicles) + " vehicles, goal arc " + std::to_string(goal_arc);
      for (double off : {0.05, 0.3, -0.6, 1.2}) {
        const Waypoints xi = line_with_end_angles(p, off, -0.7 * off);
        Waypoints g;
        Waypoints unused;
        const double added = curvature_term(p, xi, g) - curvature_term(without, xi, unused);
        double expected = 0.0;
        const auto hinge = [](double kappa, double limit) { return 0.5 * std::pow(std::max(0.0, std::abs(kappa) - limit), 2); };
        for (int r = 0; r < vehicles; ++r) {
          const size_t i = static_cast<size_t>(r);
          const std::vector<double> kappa = waypoint_curvatures(trajectory_of(p, xi, r));
          const double limit = p.curvature_limits[i];
          expected += hinge(kappa.front(), limit);
          expected += goal_arc ? hinge(kappa.back(), limit)
                               : hinge(menger_curvature(xi.col(p.column(r, p.waypoints)), p.goals[i], p.after_goal[i]), limit);
        }
        EXPECT_NEAR(added, expected, 1e-12 * (1.0 + expected)) << what << ", " << off << " rad off";
        if (std::abs(off) >= 0.3) {
          EXPECT_GT(added, 0.0) << what;
        }
        check_gradient(xi, [&](const Waypoints& x) { return curvature_term(p, x, unused); }, g,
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
  EXPECT_LT(std::abs(menger_curvature(p.before_start[0], p.starts[0], q1)), limit) << "the old end term accepted it";
  EXPECT_GT(std::abs(waypoint_curvatures(trajectory_of(p, tight, 0)).front()), 1.5 * kappa_max) << "the plan measure does not";
  Waypoints g;
  Waypoints g_without;
  EXPECT_GT(curvature_term(p, tight, g), curvature_term(without, tight, g_without)) << "the new end term does not either";
  EXPECT_GT((g - g_without).col(p.column(0, 1)).y(), 0.0) << "a step against its gradient turns q_1 back to the heading";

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
  EXPECT_GT(curvature_term(with_goal_arc, into_goal, g), curvature_term(without, into_goal, unused));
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

TEST(ChompGradient, SpeedTermIsExact) {
  for (int vehicles : kFleetSizes) {
    Scenario s = random_scenario(vehicles, 80u + static_cast<unsigned>(vehicles), true);
    for (VehicleSpec& v : s.vehicles) v.model.max_speed = 0.4;  // many steps are faster
    const ChompProblem p = problem_of(s);
    const Waypoints xi = random_waypoints(p, 29);
    Waypoints g;
    EXPECT_GT(speed_term(p, xi, g), 0.0);
    Waypoints unused;
    check_gradient(xi, [&](const Waypoints& x) { return speed_term(p, x, unused); }, g,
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
