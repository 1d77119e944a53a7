// Planner benchmarks (bench/README.md, planner section): time per CHOMP iteration against
// waypoints and fleet size, the banded metric solve against the dense-inverse baseline,
// and the grid pair search against all pairs, each baseline in the same run.
#include "fleetbed/core/uniform_grid.h"
#include "fleetbed/plan/chomp.h"
#include "plan/banded_solver.h"
#include "plan/chomp_problem.h"
#include "plan/chomp_terms.h"

#include <benchmark/benchmark.h>
#include <Eigen/Dense>

#include <cmath>
#include <random>

namespace fleetbed {
namespace {

VehicleSpec agv(const std::string& name, const Vec2& start, const Vec2& goal) {
  VehicleSpec v;
  v.name = name;
  v.start = {start.x(), start.y(), std::atan2(goal.y() - start.y(), goal.x() - start.x())};
  v.goal = {goal.x(), goal.y(), v.start.heading};
  v.model = *named_vehicle_model("agv");
  return v;
}

// `vehicles` AGVs at constant density (one per 4 m x 4 m cell of a square), each bound
// 8 m away in a random direction, with two box obstacles (a fixed number: the obstacle
// term checks every obstacle per waypoint, so more obstacles would measure that instead).
Scenario fleet(int vehicles, int waypoints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * kPi);
  Scenario s;
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(vehicles))));
  for (int r = 0; r < vehicles; ++r) {
    const Vec2 start(4.0 * (r % side) + jitter(rng), 4.0 * (r / side) + jitter(rng));
    const double a = angle(rng);
    s.vehicles.push_back(
        agv("v" + std::to_string(r), start, start + 8.0 * Vec2(std::cos(a), std::sin(a))));
  }
  for (int i = 0; i < 2; ++i)
    s.world.obstacles.push_back(
        Obstacle::box({4.0 * side * (i + 0.5) / 2.0, 2.0}, {1.0, 1.0}, 0.2));
  s.planner = *planner_preset("default");
  s.planner.waypoints = waypoints;
  s.planner.grad_tolerance = 0.0;
  s.planner.initial = InitialTrajectory::line;  // time the iterations, not the route set-up
  return s;
}

constexpr int kIterations = 20;

void run_iterations(benchmark::State& state, const Scenario& s) {
  Scenario scenario = s;
  scenario.planner.max_iterations = kIterations;
  for (auto _ : state) {
    PlanResult plan = plan_chomp(scenario);
    benchmark::DoNotOptimize(plan.trajectories.data());
  }
  state.counters["s_per_iteration"] =
      benchmark::Counter(static_cast<double>(kIterations) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Time per iteration against waypoints per vehicle (4 vehicles).
void BM_IterationVsWaypoints(benchmark::State& state) {
  run_iterations(state, fleet(4, static_cast<int>(state.range(0))));
}
BENCHMARK(BM_IterationVsWaypoints)
    ->Arg(20)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Unit(benchmark::kMicrosecond);

// Time per iteration against vehicles at constant density (40 waypoints each).
void BM_IterationVsVehicles(benchmark::State& state) {
  run_iterations(state, fleet(static_cast<int>(state.range(0)), 40));
}
BENCHMARK(BM_IterationVsVehicles)->RangeMultiplier(2)->Range(2, 128)->Unit(benchmark::kMicrosecond);

// The covariant step of one vehicle: A^-1 g for both axes, banded (what the planner does).
void BM_MetricSolveBanded(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  TridiagonalLdlt solver;
  solver.factorize(n, 2.0 * metric_scale(0.5, n), -metric_scale(0.5, n));
  const Eigen::Matrix2Xd g = Eigen::Matrix2Xd::Random(2, n);
  Eigen::Matrix2Xd x(2, n);
  for (auto _ : state) {
    x = g;
    solver.solve_xy_in_place(x.data());
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_MetricSolveBanded)
    ->Arg(20)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Unit(benchmark::kNanosecond);

// The baseline: a precomputed dense inverse applied to the gradient, as the thesis demo
// and MoveIt's CHOMP do (here per vehicle and axis, n x n; the demo used the whole
// stacked 2N x 2N matrix, which is slower still).
void BM_MetricSolveDenseInverse(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    a(i, i) = 2.0 * metric_scale(0.5, n);
    if (i > 0) a(i, i - 1) = a(i - 1, i) = -metric_scale(0.5, n);
  }
  const Eigen::MatrixXd inverse = a.inverse();
  const Eigen::Matrix2Xd g = Eigen::Matrix2Xd::Random(2, n);
  Eigen::Matrix2Xd x(2, n);
  for (auto _ : state) {
    x.noalias() = g * inverse;  // inverse is symmetric: (A^-1 g^T)^T
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_MetricSolveDenseInverse)
    ->Arg(20)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Unit(benchmark::kNanosecond);

// Points at constant density (one per 4 m x 4 m cell), interference reach 3 m.
std::vector<Vec2> dense_points(int count) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double side = 4.0 * std::sqrt(static_cast<double>(count));
  std::vector<Vec2> points;
  for (int i = 0; i < count; ++i) points.emplace_back(side * u(rng), side * u(rng));
  return points;
}

void BM_PairSearchGrid(benchmark::State& state) {
  const std::vector<Vec2> points = dense_points(static_cast<int>(state.range(0)));
  ClosePairFinder grid;
  std::vector<IndexPair> pairs;
  for (auto _ : state) {
    pairs.clear();
    grid.find_pairs(points, 3.0, 0.0, pairs);
    benchmark::DoNotOptimize(pairs.data());
  }
  state.counters["pairs"] = static_cast<double>(pairs.size());
}
BENCHMARK(BM_PairSearchGrid)->RangeMultiplier(4)->Range(2, 2048)->Unit(benchmark::kMicrosecond);

void BM_PairSearchAllPairs(benchmark::State& state) {
  const std::vector<Vec2> points = dense_points(static_cast<int>(state.range(0)));
  std::vector<IndexPair> pairs;
  for (auto _ : state) {
    pairs.clear();
    find_pairs_all(points, 3.0, pairs);
    benchmark::DoNotOptimize(pairs.data());
  }
  state.counters["pairs"] = static_cast<double>(pairs.size());
}
BENCHMARK(BM_PairSearchAllPairs)->RangeMultiplier(4)->Range(2, 2048)->Unit(benchmark::kMicrosecond);

// The whole interference term (grid search + pair gradients) against fleet size.
void BM_InterferenceTerm(benchmark::State& state) {
  const Scenario s = fleet(static_cast<int>(state.range(0)), 40);
  ChompProblem problem;
  if (build_problem(s, problem)) {
    state.SkipWithError("bad problem");
    return;
  }
  problem.params.initial = InitialTrajectory::line;
  const Waypoints xi = initial_waypoints(problem);
  Waypoints directions;
  waypoint_directions(problem, xi, directions);
  InterferenceScratch scratch;
  Waypoints gradient;
  for (auto _ : state)
    benchmark::DoNotOptimize(interference_term(problem, xi, directions, scratch, gradient));
  state.counters["close_pairs"] = static_cast<double>(scratch.pair_count);
}
BENCHMARK(BM_InterferenceTerm)->RangeMultiplier(2)->Range(2, 128)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace fleetbed

BENCHMARK_MAIN();
