// The `terminal` generator: a container yard whose AGVs drive between quay positions and
// the lanes beside the stacks (docs/batch.md).
#include "scenario/generator_registry.h"

#include <cmath>
#include <utility>

namespace fleetbed::detail {
namespace {

/// The parameters of `terminal`, with their defaults.
struct TerminalParams {
  int rows = 3;               ///< rows of stacks
  int columns = 3;            ///< stacks per row
  double stack_length = 8.0;  ///< m along x
  double stack_width = 2.6;   ///< m along y
  double lane_width = 3.4;    ///< m, east-west lane above each row
  double cross_lane = 3.5;    ///< m, north-south lanes
  double apron = 6.0;         ///< m, quay apron depth
  double quay_spacing = 3.0;  ///< m between quay positions
  double import_share = 0.5;  ///< probability of quay -> stack
};

template <class V>
void visit_fields(TerminalParams& p, V&& v) {
  v("rows", p.rows, "rows of container stacks (east-west), a lane above each");
  v("columns", p.columns, "stacks per row");
  v("stack_length", p.stack_length, "m, stack size along x");
  v("stack_width", p.stack_width, "m, stack size along y");
  v("lane_width", p.lane_width, "m, east-west lane between two rows");
  v("cross_lane", p.cross_lane, "m, north-south lane between stacks and at both ends of a row");
  v("apron", p.apron, "m, depth of the quay apron below the lowest row");
  v("quay_spacing", p.quay_spacing, "m between neighbouring quay positions");
  v("import_share", p.import_share,
    "probability that an AGV drives quay -> stack (else stack -> quay)");
}

std::optional<std::string> out_of_range(const TerminalParams& p) {
  return RangeCheck()
      .between("rows", p.rows, 1.0, 100.0)
      .between("columns", p.columns, 1.0, 100.0)
      .between("stack_length", p.stack_length, 2.0, 100.0)
      .between("stack_width", p.stack_width, 1.0, 100.0)
      .between("lane_width", p.lane_width, 2.0, 100.0)
      .between("cross_lane", p.cross_lane, 2.0, 100.0)
      .between("apron", p.apron, 3.0, 100.0)
      .between("quay_spacing", p.quay_spacing, 1.5, 100.0)
      .between("import_share", p.import_share, 0.0, 1.0)
      .error;
}

GeneratorResult terminal(const GeneratorRequest& request, int count) {
  TerminalParams p;
  std::string model = "agv";
  if (auto error = apply_settings("terminal", request, model, p)) return {std::nullopt, *error};
  SeededRandom rng(request.seed);
  Scenario s = empty_scenario("terminal", request, count, model);
  const double pitch_x = p.stack_length + p.cross_lane, pitch_y = p.stack_width + p.lane_width;
  const double half_width = 0.5 * (p.columns * p.stack_length + (p.columns + 1) * p.cross_lane);
  const double top = p.apron + p.rows * pitch_y;
  // The quay edge is y = 0.
  s.world.bounds = Bounds{Vec2(-half_width, 0.0), Vec2(half_width, top)};
  std::vector<double> column_x;
  for (int c = 0; c < p.columns; ++c) column_x.push_back((c - 0.5 * (p.columns - 1)) * pitch_x);
  for (int r = 0; r < p.rows; ++r)
    for (double x : column_x)
      s.world.obstacles.push_back(
          Obstacle::box(Vec2(x, p.apron + r * pitch_y + 0.5 * p.stack_width),
                        Vec2(p.stack_length, p.stack_width), 0.0));

  // Quay positions along the apron; stack positions in the lane above each row, beside a
  // stack.
  std::vector<Vec2> quay, stacks;
  for (double x = -half_width + p.quay_spacing; x <= half_width - p.quay_spacing + 1e-9;
       x += p.quay_spacing)
    quay.emplace_back(x, 0.5 * p.apron);
  const double beside = 0.25 * p.stack_length;
  for (int r = 0; r < p.rows; ++r)
    for (double x : column_x)
      for (double dx : {-beside, beside})
        stacks.emplace_back(x + dx, p.apron + r * pitch_y + p.stack_width + 0.5 * p.lane_width);
  if (count > static_cast<int>(quay.size()) || count > static_cast<int>(stacks.size()))
    return {std::nullopt, "generator terminal: " + std::to_string(count) + " AGVs need " +
                              std::to_string(count) + " quay and stack positions; the layout has " +
                              std::to_string(quay.size()) + " and " +
                              std::to_string(stacks.size())};
  // Draws distinct positions without replacement (partial Fisher-Yates shuffle).
  auto take = [&](std::vector<Vec2>& pool, int used) {
    const std::size_t k = used + rng.below(pool.size() - used);
    std::swap(pool[used], pool[k]);
    return pool[used];
  };
  for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
    for (int i = 0; i < count; ++i) {
      const Vec2 q = take(quay, i), st = take(stacks, i);
      const double quay_heading = rng.chance(0.5) ? 0.0 : kPi;
      const double stack_heading = rng.chance(0.5) ? 0.0 : kPi;
      const bool import = rng.chance(p.import_share);
      const Pose at_quay = rounded_pose(q.x(), q.y(), quay_heading);
      const Pose at_stack = rounded_pose(st.x(), st.y(), stack_heading);
      s.vehicles[i].start = import ? at_quay : at_stack;
      s.vehicles[i].goal = import ? at_stack : at_quay;
    }
    if (placement_valid(s, 0.2)) return {s, {}};
  }
  return {std::nullopt, "generator terminal: no valid placement found"};
}

}  // namespace

GeneratorEntry terminal_generator() {
  return {"terminal", 4, "a container yard: AGVs drive between the quay and the stacks' lanes",
          describe_keys<TerminalParams>, terminal};
}

}  // namespace fleetbed::detail
