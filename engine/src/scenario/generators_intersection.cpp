// The `intersection` generator: a four-way crossing of two roads with one lane each way
// (right-hand traffic); vehicles queue on the approaches and go straight, left or right
// (docs/batch.md).
#include "scenario/generator_registry.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace fleetbed::detail {
namespace {

/// The parameters of `intersection`, with their defaults.
struct IntersectionParams {
  double road_width = 8.0;       ///< m
  double arm_length = 0.0;       ///< m from the centre to the walls; 0 = automatic
  double start_distance = 9.0;   ///< m from the centre to the first start of an approach
  double goal_distance = 10.0;   ///< m from the centre to the first goal of an exit arm
  double spacing = 3.5;          ///< m between queued vehicles (and goals)
  double position_jitter = 0.5;  ///< m back along the lane
  double turn_left = 0.25;       ///< probability
  double turn_right = 0.25;      ///< probability
};

template <class V>
void visit_fields(IntersectionParams& p, V&& v) {
  v("road_width", p.road_width, "m, width of each road (one lane each way, right-hand traffic)");
  v("arm_length", p.arm_length,
    "m from the centre to the end of each arm (the walls); 0 = max(20, what the queues need)");
  v("start_distance", p.start_distance, "m from the centre to the first vehicle of an approach");
  v("goal_distance", p.goal_distance, "m from the centre to the first goal of an exit arm");
  v("spacing", p.spacing, "m between vehicles queued on one approach (and their goals)");
  v("position_jitter", p.position_jitter, "m, each start moves back along its lane by up to this");
  v("turn_left", p.turn_left, "probability that a vehicle turns left");
  v("turn_right", p.turn_right, "probability that a vehicle turns right (the rest go straight)");
}

std::optional<std::string> out_of_range(const IntersectionParams& p) {
  return RangeCheck()
      .between("road_width", p.road_width, 3.0, 100.0)
      .between("arm_length", p.arm_length, 0.0, 1000.0)
      .between("start_distance", p.start_distance, 0.0, 1000.0)
      .between("goal_distance", p.goal_distance, 0.0, 1000.0)
      .between("spacing", p.spacing, 1.0, 100.0)
      .between("position_jitter", p.position_jitter, 0.0, 10.0)
      .between("turn_left", p.turn_left, 0.0, 1.0)
      .between("turn_right", p.turn_right, 0.0, 1.0)
      .error;
}

GeneratorResult intersection(const GeneratorRequest& request, int count) {
  IntersectionParams p;
  std::string model = "agv";
  if (auto error = apply_settings("intersection", request, model, p)) return {std::nullopt, *error};
  if (p.turn_left + p.turn_right > 1.0)
    return {std::nullopt, "generator intersection: turn_left + turn_right must not exceed 1"};
  const double half_road = 0.5 * p.road_width;
  const int queue = (count + 3) / 4;  // vehicles per approach, the last one possibly short
  const double far_start = p.start_distance + (queue - 1) * p.spacing + p.position_jitter + 1.0;
  // Worst case: the vehicles of the three other approaches all leave on one arm.
  const double far_goal = p.goal_distance + (std::min(count, 3 * queue) - 1) * p.spacing + 1.0;
  const double arm_needed = std::max(far_start, far_goal);
  const double arm_length =
      p.arm_length > 0.0 ? p.arm_length : std::max(20.0, std::ceil(arm_needed));
  if (p.start_distance < half_road + 1.0 || p.goal_distance < half_road + 1.0)
    return {std::nullopt,
            "generator intersection: start_distance and goal_distance must clear the crossing "
            "(road_width / 2 + 1 m)"};
  if (arm_needed > arm_length)
    return {std::nullopt, "generator intersection: arm_length too short for " +
                              std::to_string(count) + " vehicles (needs " +
                              format_number(arm_needed) + " m)"};
  SeededRandom rng(request.seed);
  Scenario s = empty_scenario("intersection", request, count, model);
  s.world.bounds = Bounds{Vec2(-arm_length, -arm_length), Vec2(arm_length, arm_length)};
  // Four blocks fill the corners between the roads.
  const double block = arm_length - half_road;
  const double block_centre = half_road + 0.5 * block;
  for (int qx : {-1, 1})
    for (int qy : {-1, 1})
      s.world.obstacles.push_back(
          Obstacle::box(Vec2(qx * block_centre, qy * block_centre), Vec2(block, block), 0.0));
  const int rotation = static_cast<int>(rng.below(4));  // the arm the first vehicle comes from
  for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
    std::map<int, int> exits_used;  // arm -> goals already placed on it
    for (int i = 0; i < count; ++i) {
      const int approach = (i + rotation) % 4;     // 0 from the west, 1 south, 2 east, 3 north
      const double travel = approach * 0.5 * kPi;  // heading while approaching
      const Vec2 along(std::cos(travel), std::sin(travel));
      const Vec2 right(along.y(), -along.x());
      const double d = p.start_distance + (i / 4) * p.spacing + rng.uniform(0.0, p.position_jitter);
      const Vec2 start = -d * along + (0.5 * half_road) * right;
      const double draw = rng.uniform01();
      // +1 left, -1 right, 0 straight on
      const int turn = draw < p.turn_left ? 1 : (draw < p.turn_left + p.turn_right ? -1 : 0);
      const double exit_heading = travel + turn * 0.5 * kPi;
      const int exit_arm = (approach + 4 + turn) % 4;
      const Vec2 out(std::cos(exit_heading), std::sin(exit_heading));
      const Vec2 out_right(out.y(), -out.x());
      const Vec2 goal = (p.goal_distance + exits_used[exit_arm]++ * p.spacing) * out +
                        (0.5 * half_road) * out_right;
      s.vehicles[i].start = rounded_pose(start.x(), start.y(), travel);
      s.vehicles[i].goal = rounded_pose(goal.x(), goal.y(), exit_heading);
    }
    if (placement_valid(s, 0.2)) return {s, {}};
  }
  return {std::nullopt, "generator intersection: no valid placement found"};
}

}  // namespace

GeneratorEntry intersection_generator() {
  return {"intersection", 4,
          "a four-way crossing, one lane each way; vehicles go straight, left or right",
          describe_keys<IntersectionParams>, intersection};
}

}  // namespace fleetbed::detail
