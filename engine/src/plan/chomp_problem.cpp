#include "plan/chomp_problem.h"

#include "fleetbed/plan/chomp.h"
#include "plan/banded_solver.h"
#include "plan/chomp_route.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleetbed {

namespace {

// m, shortest distance of a virtual waypoint from its endpoint (a trip of zero length).
constexpr double kMinimumHeadingStep = 0.05;

// The initial route turns on circles this much wider than the tolerated radius, so that
// CHOMP starts from a path the car can follow with some room to spare.
constexpr double kRouteTurnRadiusFactor = 1.25;

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }
bool finite_pose(const Pose& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.heading);
}

// Why the planner settings cannot be used, or nullopt.
std::optional<std::string> check_params(const PlannerParams& p) {
  if (p.waypoints < 1) return "planner.waypoints must be at least 1";
  if (p.waypoints > 1000000) return "planner.waypoints must be at most 1000000";
  if (p.max_iterations < 0) return "planner.max_iterations must not be negative";
  const std::pair<const char*, double> positive[] = {
      {"eta", p.eta},
      {"obstacle_range", p.obstacle_range},
      {"obstacle_epsilon", p.obstacle_epsilon},
      {"interference_range", p.interference_range},
      {"interference_epsilon", p.interference_epsilon},
      {"curvature_margin", p.curvature_margin}};
  for (const auto& [key, value] : positive)
    if (!std::isfinite(value) || !(value > 0.0))
      return std::string("planner.") + key + " must be a positive finite number";
  const std::pair<const char*, double> non_negative[] = {
      {"dt", p.dt},
      {"smoothness_weight", p.smoothness_weight},
      {"interference_weight", p.interference_weight},
      {"curvature_weight", p.curvature_weight},
      {"obstacle_gain", p.obstacle_gain},
      {"interference_gain", p.interference_gain},
      {"safety_margin", p.safety_margin},
      {"grad_tolerance", p.grad_tolerance},
      {"grid_cell", p.grid_cell},
      {"min_speed", p.min_speed},
      {"interference_side_bias", p.interference_side_bias},
      {"max_step", p.max_step},
      {"speed_weight", p.speed_weight},
      {"cruise_speed_fraction", p.cruise_speed_fraction}};
  for (const auto& [key, value] : non_negative)
    if (!std::isfinite(value) || value < 0.0)
      return std::string("planner.") + key + " must be a finite number >= 0";
  if (p.dt == 0.0 && !(p.cruise_speed_fraction > 0.0))
    return "planner.cruise_speed_fraction must be positive when planner.dt is 0";
  return std::nullopt;
}

std::optional<std::string> check_world(const World& world) {
  for (size_t i = 0; i < world.obstacles.size(); ++i) {
    const Obstacle& o = world.obstacles[i];
    const std::string name = "world.obstacles[" + std::to_string(i) + "]";
    if (!finite(o.center)) return name + " has a non-finite centre";
    if (o.kind == ShapeKind::circle && (!std::isfinite(o.radius) || o.radius < 0.0))
      return name + " needs a finite radius >= 0";
    if (o.kind != ShapeKind::circle && o.vertices.size() < 3)
      return name + " needs at least 3 vertices";
    for (const Vec2& v : o.vertices)
      if (!finite(v)) return name + " has a non-finite vertex";
  }
  return std::nullopt;
}

std::optional<std::string> check_vehicle(const VehicleSpec& v, size_t i, const PlannerParams& p) {
  const std::string name = "vehicles[" + std::to_string(i) + "] (" + v.name + ")";
  if (!finite_pose(v.start) || !finite_pose(v.goal))
    return name + " has a non-finite start or goal";
  const VehicleModel& m = v.model;
  const double values[] = {m.length, m.width, m.wheelbase, m.max_steer, m.max_speed};
  for (double value : values)
    if (!std::isfinite(value) || !(value > 0.0))
      return name + " needs a model with positive finite sizes, lock and speed";
  if (!m.point && !valid_steering_lock(m.max_steer))
    return name + " needs a steering lock below 90 deg";
  if (p.dt == 0.0 && !(m.max_speed > 0.0)) return name + " needs a positive max_speed to choose dt";
  return std::nullopt;
}

// Distance from an obstacle's centre that holds all of it.
double obstacle_reach(const Obstacle& o) {
  if (o.kind == ShapeKind::circle) return o.radius;
  double reach = 0.0;
  for (const Vec2& v : o.vertices) reach = std::max(reach, (v - o.center).norm());
  return reach;
}

// Area the route grid covers: the world's bounds, or a box around everything.
Bounds route_area(const Scenario& scenario, double pad) {
  if (scenario.world.bounds) return *scenario.world.bounds;
  Bounds b{scenario.vehicles[0].start.position(), scenario.vehicles[0].start.position()};
  const auto grow = [&](const Vec2& p, double r) {
    b.min = b.min.cwiseMin(p - Vec2(r, r));
    b.max = b.max.cwiseMax(p + Vec2(r, r));
  };
  for (const VehicleSpec& v : scenario.vehicles) {
    grow(v.start.position(), pad);
    grow(v.goal.position(), pad);
  }
  for (const Obstacle& o : scenario.world.obstacles) {
    grow(o.center, o.radius + pad);
    for (const Vec2& v : o.vertices) grow(v, pad);
  }
  return b;
}

Vec2 unit_heading(double heading) { return Vec2(std::cos(heading), std::sin(heading)); }

// The keepouts that make vehicle r's route leave along its start heading and arrive along
// its goal heading (none for point vehicles or with endpoint_headings off).
std::vector<HeadingKeepout> heading_keepouts(const ChompProblem& problem, int r) {
  const size_t i = static_cast<size_t>(r);
  if (!problem.endpoint_headings[i]) return {};
  const double radius = kRouteTurnRadiusFactor / problem.curvature_limits[i];
  return {HeadingKeepout{problem.starts[i], unit_heading(problem.start_headings[i]), radius, false},
          HeadingKeepout{problem.goals[i], unit_heading(problem.goal_headings[i]), radius, true}};
}

// One initial polyline per vehicle (the straight line where clear or nothing is found).
// With endpoint headings a route first tries to respect the start and goal headings and
// falls back to the plain route when the keepouts leave no way through.
void plan_routes(const Scenario& scenario, ChompProblem& problem) {
  const PlannerParams& p = scenario.planner;
  problem.routes.clear();
  bool straight_enough = scenario.world.obstacles.empty();
  if (straight_enough) {
    // The grid keeps a pointer to its obstacles: they must outlive it (a temporary `{}`
    // would dangle as soon as the constructor returns).
    const std::vector<Obstacle> no_obstacles;
    for (int r = 0; r < problem.vehicles; ++r) {
      const ClearanceGrid empty_grid(
          no_obstacles,
          Bounds{problem.starts[static_cast<size_t>(r)], problem.starts[static_cast<size_t>(r)]},
          0.25);
      const std::vector<HeadingKeepout> keepouts = heading_keepouts(problem, r);
      if (!keepouts.empty() &&
          !empty_grid.segment_clear(problem.starts[static_cast<size_t>(r)],
                                    problem.goals[static_cast<size_t>(r)], 0.0, keepouts))
        straight_enough = false;
    }
  }
  if (straight_enough) {
    for (const VehicleSpec& v : scenario.vehicles)
      problem.routes.push_back({v.start.position(), v.goal.position()});
    return;
  }
  // Without walls the grid must hold a turn round on both sides of every start and goal.
  double pad = 3.0;
  for (int r = 0; r < problem.vehicles; ++r)
    for (const HeadingKeepout& k : heading_keepouts(problem, r))
      pad = std::max(pad, 2.0 * k.radius + 2.0);
  const ClearanceGrid grid(scenario.world.obstacles, route_area(scenario, pad), 0.25);
  // Routes that turn round near the walls must keep clear of them too.
  std::optional<ClearanceGrid> walled;
  for (int r = 0; r < problem.vehicles; ++r)
    if (problem.endpoint_headings[static_cast<size_t>(r)] && scenario.world.bounds && !walled)
      walled = ClearanceGrid::walled(scenario.world.obstacles, *scenario.world.bounds, 0.25);
  const ClearanceGrid& headed_grid = walled ? *walled : grid;
  for (int r = 0; r < problem.vehicles; ++r) {
    const VehicleSpec& v = scenario.vehicles[static_cast<size_t>(r)];
    const double half_width =
        v.model.point || p.distance == DistanceMode::center ? 0.0 : 0.5 * v.model.width;
    const double clearance = half_width + p.safety_margin + 0.1;
    std::vector<Vec2> route;
    const std::vector<HeadingKeepout> keepouts = heading_keepouts(problem, r);
    if (!keepouts.empty()) {
      route = headed_grid.route(v.start.position(), v.goal.position(), clearance, keepouts);
      route = headed_grid.round_corners(route, keepouts.front().radius, clearance, keepouts);
    }
    if (route.size() < 2) route = grid.route(v.start.position(), v.goal.position(), clearance);
    if (route.size() < 2) route = {v.start.position(), v.goal.position()};
    problem.routes.push_back(std::move(route));
  }
}

}  // namespace

std::optional<std::string> build_problem(const Scenario& scenario, ChompProblem& problem) {
  const PlannerParams& p = scenario.planner;
  // Phase 1: validate every number the run will use.
  if (auto error = check_params(p)) return error;
  if (scenario.vehicles.empty()) return std::string("the scenario has no vehicles");
  if (auto error = check_world(scenario.world)) return error;
  for (size_t i = 0; i < scenario.vehicles.size(); ++i)
    if (auto error = check_vehicle(scenario.vehicles[i], i, p)) return error;
  const double total =
      static_cast<double>(p.waypoints) * static_cast<double>(scenario.vehicles.size());
  if (total > 2.0e7)
    return std::string("too many waypoints in total (vehicles x planner.waypoints > 2e7)");
  const double dt = planning_time_step(scenario);
  if (!std::isfinite(dt) || !(dt > 0.0))
    return std::string("the time step between waypoints is not a positive number");

  // Phase 2: constants of the run.
  problem = ChompProblem{};
  problem.params = p;
  problem.vehicles = static_cast<int>(scenario.vehicles.size());
  problem.waypoints = p.waypoints;
  problem.dt = dt;
  const int scaled_count =
      p.metric == MetricScaling::total_waypoints ? problem.vehicles * p.waypoints : p.waypoints;
  problem.metric_scale = metric_scale(dt, scaled_count);
  if (!std::isfinite(problem.metric_scale) || !(problem.metric_scale > 0.0))
    return std::string("the smoothness metric is not finite for this time step");
  double widest = 0.0;
  for (const VehicleSpec& v : scenario.vehicles) {
    problem.starts.push_back(v.start.position());
    problem.goals.push_back(v.goal.position());
    problem.start_headings.push_back(v.start.heading);
    problem.goal_headings.push_back(v.goal.heading);
    problem.footprints.push_back(make_footprint(v.model, p.distance));
    widest = std::max(widest, problem.footprints.back().reach());
    problem.speed_limits.push_back(v.model.max_speed);
    problem.curvature_limits.push_back(v.model.point
                                           ? std::numeric_limits<double>::infinity()
                                           : p.curvature_margin * v.model.max_curvature());
    problem.endpoint_headings.push_back(p.endpoint_headings &&
                                        std::isfinite(problem.curvature_limits.back()) &&
                                        problem.curvature_limits.back() > 0.0);
  }
  problem.obstacles = scenario.world.obstacles;
  if (p.walls && p.distance == DistanceMode::surface && scenario.world.bounds) {
    // Each wall as a slab just outside its edge, longer than the edge by the slab's depth.
    const Bounds& b = *scenario.world.bounds;
    const double depth = 1.0;
    const Vec2 c = 0.5 * (b.min + b.max);
    const double w = b.width() + 2.0 * depth;
    const double h = b.height() + 2.0 * depth;
    problem.obstacles.push_back(Obstacle::box({c.x(), b.min.y() - 0.5 * depth}, {w, depth}, 0.0));
    problem.obstacles.push_back(Obstacle::box({c.x(), b.max.y() + 0.5 * depth}, {w, depth}, 0.0));
    problem.obstacles.push_back(Obstacle::box({b.min.x() - 0.5 * depth, c.y()}, {depth, h}, 0.0));
    problem.obstacles.push_back(Obstacle::box({b.max.x() + 0.5 * depth, c.y()}, {depth, h}, 0.0));
  }
  for (const Obstacle& o : problem.obstacles) problem.obstacle_reach.push_back(obstacle_reach(o));
  problem.obstacle_cost = {p.obstacle_cost, p.obstacle_gain, p.obstacle_range, p.obstacle_epsilon};
  problem.interference_cost = {p.interference_cost, p.interference_gain, p.interference_range,
                               p.interference_epsilon};
  const double margin = p.distance == DistanceMode::surface ? p.safety_margin : 0.0;
  problem.pair_cutoff = problem.interference_cost.reach() + 2.0 * widest + margin;
  problem.grid_cell = p.grid_cell > 0.0 ? p.grid_cell : problem.pair_cutoff;

  // Phase 3: initial routes around obstacles, and a horizon long enough to drive them.
  if (p.initial == InitialTrajectory::route) {
    plan_routes(scenario, problem);
    if (p.dt == 0.0) {
      double horizon = 0.0;
      for (size_t r = 0; r < scenario.vehicles.size(); ++r)
        horizon =
            std::max(horizon, polyline_length(problem.routes[r]) /
                                  (p.cruise_speed_fraction * scenario.vehicles[r].model.max_speed));
      problem.dt = std::max(problem.dt, horizon / (p.waypoints + 1));
      const int count =
          p.metric == MetricScaling::total_waypoints ? problem.vehicles * p.waypoints : p.waypoints;
      problem.metric_scale = metric_scale(problem.dt, count);
    }
  }
  // Phase 4: the virtual waypoints one nominal step before the start and after the goal.
  for (int r = 0; r < problem.vehicles; ++r) {
    const size_t i = static_cast<size_t>(r);
    const double trip = i < problem.routes.size() ? polyline_length(problem.routes[i])
                                                  : (problem.goals[i] - problem.starts[i]).norm();
    const double step = std::max(trip / (p.waypoints + 1), kMinimumHeadingStep);
    problem.before_start.push_back(problem.starts[i] -
                                   step * unit_heading(problem.start_headings[i]));
    problem.after_goal.push_back(problem.goals[i] + step * unit_heading(problem.goal_headings[i]));
  }
  return std::nullopt;
}

Waypoints initial_waypoints(const ChompProblem& problem) {
  const int n = problem.waypoints;
  Waypoints xi(2, problem.vehicles * n);
  for (int r = 0; r < problem.vehicles; ++r) {
    const Vec2& s = problem.starts[static_cast<size_t>(r)];
    const Vec2& g = problem.goals[static_cast<size_t>(r)];
    if (problem.params.initial == InitialTrajectory::route &&
        static_cast<size_t>(r) < problem.routes.size()) {
      const std::vector<Vec2> points =
          resample_polyline(problem.routes[static_cast<size_t>(r)], n + 2);
      for (int k = 1; k <= n; ++k) xi.col(problem.column(r, k)) = points[static_cast<size_t>(k)];
      continue;
    }
    for (int k = 1; k <= n; ++k) {
      const double f = problem.params.initial == InitialTrajectory::line
                           ? static_cast<double>(k) / (n + 1)
                           : 0.0;
      xi.col(problem.column(r, k)) = (1.0 - f) * s + f * g;
    }
  }
  return xi;
}

void waypoint_directions(const ChompProblem& problem, const Waypoints& xi, Waypoints& directions) {
  directions.resize(2, xi.cols());
  for (int r = 0; r < problem.vehicles; ++r) {
    const double h = problem.start_headings[static_cast<size_t>(r)];
    Vec2 previous(std::cos(h), std::sin(h));
    for (int k = 1; k <= problem.waypoints; ++k) {
      const Vec2 chord = problem.point(xi, r, k + 1) - problem.point(xi, r, k - 1);
      const double length = chord.norm();
      if (length > 1e-9) previous = chord / length;
      directions.col(problem.column(r, k)) = previous;
    }
  }
}

}  // namespace fleetbed
