// plan_chomp() as a whole: properties that must hold for every preset and method
// (STYLE.md item 10): endpoints pinned, bit-identical output for the same input, the
// history, statuses for bad input and divergence.
#include "planner_test_support.h"

#include <gtest/gtest.h>

#include <cstring>
#include <iostream>
#include <limits>

namespace fleetbed {
namespace {

Scenario crossing_with_obstacle(const std::string& preset) {
  Scenario s = test::two_agvs_crossing();
  s.world.obstacles.push_back(Obstacle::box({0.5, 0.5}, {1.0, 1.0}, 0.3));
  s.vehicles.push_back(test::make_vehicle("agv3", {-5.0, -5.0}, {5.0, 5.5}, test::agv_model()));
  s.planner = *planner_preset(preset);
  s.planner.max_iterations = 150;
  return s;
}

std::vector<Scenario> variants() {
  std::vector<Scenario> out;
  for (const char* preset : {"default", "thesis2015"})
    for (InterferenceMethod m : {InterferenceMethod::unit, InterferenceMethod::obstacle})
      for (InterferenceFrame f : {InterferenceFrame::first_listed, InterferenceFrame::own}) {
        Scenario s = crossing_with_obstacle(preset);
        s.planner.interference = m;
        s.planner.interference_frame = f;
        out.push_back(s);
      }
  return out;
}

TEST(Chomp, StartAndGoalStayPinned) {
  for (const Scenario& s : variants()) {
    const PlanResult plan = plan_chomp(s);
    ASSERT_EQ(plan.trajectories.size(), s.vehicles.size());
    for (size_t r = 0; r < s.vehicles.size(); ++r) {
      const Trajectory& tr = plan.trajectories[r];
      EXPECT_EQ(tr.vehicle, s.vehicles[r].name);
      ASSERT_EQ(tr.points.size(), static_cast<size_t>(s.planner.waypoints) + 2);
      EXPECT_EQ(tr.points.front(), s.vehicles[r].start.position());
      EXPECT_EQ(tr.points.back(), s.vehicles[r].goal.position());
      EXPECT_GT(tr.dt, 0.0);
    }
  }
}

TEST(Chomp, SameInputGivesBitIdenticalPlan) {
  for (const Scenario& s : variants()) {
    const PlanResult a = plan_chomp(s);
    const PlanResult b = plan_chomp(s);
    ASSERT_EQ(a.iterations, b.iterations);
    ASSERT_EQ(a.trajectories.size(), b.trajectories.size());
    for (size_t r = 0; r < a.trajectories.size(); ++r) {
      ASSERT_EQ(a.trajectories[r].points.size(), b.trajectories[r].points.size());
      EXPECT_EQ(std::memcmp(a.trajectories[r].points.data(), b.trajectories[r].points.data(),
                            a.trajectories[r].points.size() * sizeof(Vec2)),
                0);
    }
    ASSERT_EQ(a.history.size(), b.history.size());
    EXPECT_EQ(std::memcmp(&a.history.back().grad_norm, &b.history.back().grad_norm, sizeof(double)),
              0);
  }
}

TEST(Chomp, RecordsEveryIteration) {
  Scenario s = crossing_with_obstacle("default");
  s.planner.grad_tolerance = 0.0;
  s.planner.max_iterations = 37;
  const PlanResult plan = plan_chomp(s);
  EXPECT_EQ(plan.status, PlannerStatus::max_iterations);
  EXPECT_EQ(plan.iterations, 37);
  ASSERT_EQ(plan.history.size(), 38u);  // each update's starting point plus the final one
  for (size_t i = 0; i < plan.history.size(); ++i) {
    const IterationRecord& r = plan.history[i];
    EXPECT_EQ(r.iteration, static_cast<int>(i));
    EXPECT_NEAR(r.cost_total,
                r.cost_obstacle + s.planner.smoothness_weight * r.cost_smooth +
                    s.planner.interference_weight * r.cost_interference +
                    s.planner.curvature_weight * r.cost_curvature +
                    s.planner.speed_weight * r.cost_speed,
                1e-9 * (1.0 + std::abs(r.cost_total)));
    EXPECT_GE(r.cost_smooth, 0.0);
  }
  EXPECT_EQ(plan.final_grad_norm, plan.history.back().grad_norm);
}

TEST(Chomp, ConvergesAtOnceOnAnUnobstructedLine) {
  Scenario s;
  s.vehicles.push_back(test::make_vehicle("a", {0, 0}, {10, 0}, test::agv_model()));
  s.planner = *planner_preset("default");
  const PlanResult plan = plan_chomp(s);
  EXPECT_EQ(plan.status, PlannerStatus::converged);
  EXPECT_EQ(plan.iterations, 0);
  EXPECT_LT(plan.final_grad_norm, 1e-9);
}

TEST(Chomp, ThesisStartInitialisationPullsWaypointsOut) {
  Scenario s;
  s.vehicles.push_back(test::make_vehicle("a", {0, 0}, {10, 0}, test::point_model()));
  s.planner = *planner_preset("thesis2015");
  const PlanResult plan = plan_chomp(s);
  EXPECT_EQ(plan.status, PlannerStatus::converged);
  EXPECT_GT(plan.iterations, 10);
  EXPECT_GT(plan.trajectories[0].points[10].x(), 1.0);
  EXPECT_LT(plan.history.back().grad_norm, plan.history.front().grad_norm);
}

TEST(Chomp, BadInputIsInvalidInputNotACrash) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::pair<std::string, Scenario>> bad;
  const Scenario good = crossing_with_obstacle("default");
  auto add = [&](const std::string& what, auto change) {
    Scenario s = good;
    change(s);
    bad.emplace_back(what, s);
  };
  add("no vehicles", [](Scenario& s) { s.vehicles.clear(); });
  add("zero waypoints", [](Scenario& s) { s.planner.waypoints = 0; });
  add("negative waypoints", [](Scenario& s) { s.planner.waypoints = -3; });
  add("eta zero", [](Scenario& s) { s.planner.eta = 0.0; });
  add("eta negative", [](Scenario& s) { s.planner.eta = -1.0; });
  add("eta nan", [&](Scenario& s) { s.planner.eta = nan; });
  add("dt infinite", [&](Scenario& s) { s.planner.dt = inf; });
  add("dt negative", [](Scenario& s) { s.planner.dt = -0.1; });
  add("start nan", [&](Scenario& s) { s.vehicles[0].start.x = nan; });
  add("goal infinite", [&](Scenario& s) { s.vehicles[1].goal.y = inf; });
  add("obstacle centre nan", [&](Scenario& s) { s.world.obstacles[0].center.x() = nan; });
  add("obstacle vertex infinite", [&](Scenario& s) { s.world.obstacles[0].vertices[1].y() = inf; });
  add("negative range", [](Scenario& s) { s.planner.obstacle_range = -1.0; });
  add("negative weight", [](Scenario& s) { s.planner.smoothness_weight = -1.0; });
  add("nan tolerance", [&](Scenario& s) { s.planner.grad_tolerance = nan; });
  add("negative iterations", [](Scenario& s) { s.planner.max_iterations = -1; });
  add("zero speed with auto dt", [](Scenario& s) {
    s.planner.dt = 0.0;
    s.vehicles[0].model.max_speed = 0.0;
  });
  add("zero wheelbase", [](Scenario& s) { s.vehicles[0].model.wheelbase = 0.0; });
  add("too many waypoints", [](Scenario& s) { s.planner.waypoints = 100000000; });
  for (const auto& [what, s] : bad) {
    const PlanResult plan = plan_chomp(s);
    EXPECT_EQ(plan.status, PlannerStatus::invalid_input) << what;
    EXPECT_FALSE(plan.message.empty()) << what;
    EXPECT_TRUE(plan.trajectories.empty()) << what;
  }
}

TEST(Chomp, DivergenceStopsWithTheLastFiniteTrajectory) {
  Scenario s = crossing_with_obstacle("thesis2015");
  s.planner.eta = 1e-300;  // steps of ~1e300 m
  s.planner.grad_tolerance = 0.0;
  const PlanResult plan = plan_chomp(s);
  EXPECT_EQ(plan.status, PlannerStatus::diverged);
  EXPECT_FALSE(plan.message.empty());
  ASSERT_EQ(plan.trajectories.size(), s.vehicles.size());
  for (const Trajectory& tr : plan.trajectories)
    for (const Vec2& p : tr.points) EXPECT_TRUE(p.allFinite() && p.cwiseAbs().maxCoeff() < 1e12);
}

TEST(Chomp, OneVehicleAndPointModelsWork) {
  Scenario s;
  s.world.obstacles.push_back(Obstacle::polygon({{1, -1}, {3, -0.5}, {2, 1.5}}));
  s.vehicles.push_back(test::make_vehicle("p", {-3, 0}, {6, 0.2}, test::point_model()));
  for (const char* preset : {"default", "thesis2015"}) {
    s.planner = *planner_preset(preset);
    const PlanResult plan = plan_chomp(s);
    EXPECT_NE(plan.status, PlannerStatus::invalid_input) << plan.message;
    EXPECT_NE(plan.status, PlannerStatus::diverged) << plan.message;
  }
}

TEST(Chomp, WallsRepelThePlanWhenAsked) {
  // A car driving along a wall 0.8 m from it, past a post that pushes it towards the wall.
  Scenario s;
  s.world.bounds = Bounds{Vec2(-10, -3), Vec2(10, 3)};
  s.world.obstacles.push_back(Obstacle::circle({0.0, 0.6}, 0.8));
  s.vehicles.push_back(test::make_vehicle("agv", {-8.0, 2.2}, {8.0, 2.2}, test::agv_model()));
  s.planner = *planner_preset("default");
  ASSERT_TRUE(s.planner.walls);
  const auto closest_to_wall = [&](const PlanResult& plan) {
    double best = std::numeric_limits<double>::infinity();
    for (const Vec2& p : plan.trajectories.at(0).points) best = std::min(best, 3.0 - p.y());
    return best;
  };
  const double with_walls = closest_to_wall(plan_chomp(s));
  s.planner.walls = false;
  const double without = closest_to_wall(plan_chomp(s));
  std::cout << "closest waypoint to the wall: " << with_walls << " m with walls, " << without
            << " m without\n";
  EXPECT_GT(with_walls, without + 0.1);
  EXPECT_GT(with_walls, 0.5 * test::agv_model().width);
}

}  // namespace
}  // namespace fleetbed
