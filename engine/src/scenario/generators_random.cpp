// The `random` generator: a walled yard with random obstacles and random start and goal
// poses that a car can leave and reach forward (departure.h, docs/batch.md).
#include "scenario/generator_registry.h"

#include <algorithm>
#include <cmath>

namespace fleetbed::detail {
namespace {

/// The parameters of `random`, with their defaults.
struct RandomParams {
  double width = 30.0;        ///< m, yard along x
  double height = 20.0;       ///< m, yard along y
  int obstacles = 6;          ///< number of obstacles
  double obstacle_min = 1.0;  ///< m, smallest diameter or side
  double obstacle_max = 3.0;  ///< m, largest diameter or side
  double clearance = 0.5;     ///< m around every start and goal
  double min_trip = 6.0;      ///< m, least start-to-goal distance
};

template <class V>
void visit_fields(RandomParams& p, V&& v) {
  v("width", p.width, "m, yard size along x (walls around it)");
  v("height", p.height, "m, yard size along y");
  v("obstacles", p.obstacles, "number of obstacles (circles and boxes, half each on average)");
  v("obstacle_min", p.obstacle_min, "m, smallest obstacle diameter or box side");
  v("obstacle_max", p.obstacle_max, "m, largest obstacle diameter or box side");
  v("clearance", p.clearance,
    "m, least gap of a start or goal to obstacles, walls and other starts or goals");
  v("min_trip", p.min_trip, "m, least straight distance from a vehicle's start to its goal");
}

std::optional<std::string> out_of_range(const RandomParams& p) {
  return RangeCheck()
      .between("width", p.width, 4.0, 1e4)
      .between("height", p.height, 4.0, 1e4)
      .between("obstacles", p.obstacles, 0.0, 1000.0)
      .between("obstacle_min", p.obstacle_min, 0.1, 100.0)
      .between("obstacle_max", p.obstacle_max, 0.1, 100.0)
      .between("clearance", p.clearance, 0.0, 100.0)
      .between("min_trip", p.min_trip, 0.0, 1e4)
      .error;
}

GeneratorResult random_yard(const GeneratorRequest& request, int count) {
  RandomParams p;
  std::string model_name = "agv";
  if (auto error = apply_settings("random", request, model_name, p)) return {std::nullopt, *error};
  if (p.obstacle_max < p.obstacle_min)
    return {std::nullopt, "generator random: obstacle_max must not be below obstacle_min"};
  SeededRandom rng(request.seed);
  Scenario s = empty_scenario("random", request, count, model_name);
  const Vec2 half(0.5 * p.width, 0.5 * p.height);
  s.world.bounds = Bounds{-half, half};
  const VehicleModel& model = s.vehicles.front().model;
  const double inset = model.bounding_radius() + p.clearance;
  if (inset * 2.0 >= std::min(p.width, p.height))
    return {std::nullopt, "generator random: the yard is too small for the vehicle"};

  LeaveableEnds ends(s.world, model);
  // A pose whose grown body clears the obstacles and the poses placed before it, and that
  // can be left (a start) or reached (a goal) forward clear of the obstacles and walls.
  auto free_pose = [&](const std::vector<Pose>& placed, TripEnd end) -> std::optional<Pose> {
    for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
      const Pose pose =
          rounded_pose(rng.uniform(-half.x() + inset, half.x() - inset),
                       rng.uniform(-half.y() + inset, half.y() - inset), rng.uniform(-kPi, kPi));
      const auto grown = body_rectangle(model, pose, p.clearance);
      bool clear = true;
      for (const Obstacle& o : s.world.obstacles)
        clear = clear && polygon_obstacle_distance(grown, o) > 0.0;
      for (const Pose& q : placed)
        clear =
            clear && convex_polygon_distance(grown, body_rectangle(model, q, p.clearance)) > 0.0;
      if (clear && ends.clear_of_world(pose, end)) return pose;
    }
    return std::nullopt;
  };

  for (int layout = 0; layout < 20; ++layout) {
    s.world.obstacles.clear();
    for (int k = 0; k < p.obstacles; ++k) {
      const double size_a = round_mm(rng.uniform(p.obstacle_min, p.obstacle_max));
      const double size_b = round_mm(rng.uniform(p.obstacle_min, p.obstacle_max));
      const Vec2 centre(round_mm(rng.uniform(-half.x(), half.x())),
                        round_mm(rng.uniform(-half.y(), half.y())));
      const double angle = round_heading(rng.uniform(-kPi, kPi));
      if (rng.chance(0.5))
        s.world.obstacles.push_back(Obstacle::circle(centre, 0.5 * size_a));
      else
        s.world.obstacles.push_back(Obstacle::box(centre, Vec2(size_a, size_b), angle));
    }
    std::vector<Pose> starts, goals;
    ends.clear();
    bool placed_all = true;
    for (int i = 0; i < count && placed_all; ++i) {
      bool found = false;
      for (int attempt = 0; attempt < kPlacementAttempts && !found; ++attempt) {
        auto start = free_pose(starts, TripEnd::start);
        auto goal = free_pose(goals, TripEnd::goal);
        if (!start || !goal) break;
        if ((start->position() - goal->position()).norm() < p.min_trip) continue;
        if (!ends.add_vehicle(i, *start, *goal, p.clearance)) continue;
        starts.push_back(*start);
        goals.push_back(*goal);
        found = true;
      }
      placed_all = found;
    }
    if (!placed_all) continue;
    for (int i = 0; i < count; ++i) {
      s.vehicles[i].start = starts[i];
      s.vehicles[i].goal = goals[i];
    }
    if (placement_valid(s, p.clearance)) return {s, {}};
  }
  return {std::nullopt,
          "generator random: no valid placement found; use fewer vehicles or obstacles or a "
          "larger yard"};
}

}  // namespace

GeneratorEntry random_generator() {
  return {"random", 4, "a walled yard with random obstacles and random start and goal poses",
          describe_keys<RandomParams>, random_yard};
}

}  // namespace fleetbed::detail
