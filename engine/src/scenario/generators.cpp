// Seeded scenario generators (docs/batch.md lists their keys). Every generator draws from
// one SeededRandom, rounds what it places (mm, 0.01 deg) so that the written file reads
// back as the same scenario, and checks the result with validate_scenario().
#include "fleetbed/scenario/generators.h"

#include "fleetbed/scenario/scenario_loader.h"

#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>

namespace fleetbed {

double SeededRandom::uniform01() {
  // 53 random bits fill a double's mantissa exactly: k * 2^-53, k in [0, 2^53).
  return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0);
}

std::uint64_t SeededRandom::below(std::uint64_t n) {
  if (n <= 1) return 0;
  // Reject the draws of the incomplete last block of n values so every residue is equally likely.
  const std::uint64_t limit = UINT64_MAX - (UINT64_MAX % n);
  std::uint64_t draw = next();
  while (draw >= limit) draw = next();
  return draw % n;
}

namespace {

/// Rounds a length to the millimetre, so the YAML text is short and exact.
double round_mm(double metres) { return std::round(metres * 1000.0) / 1000.0; }

/// Rounds a heading to 0.01 degree, in [-180, 180) as wrap_angle() and the loader keep
/// it, and returns it in radians.
double round_heading(double radians) {
  double deg = std::round(rad_to_deg(wrap_angle(radians)) * 100.0) / 100.0;
  if (deg >= 180.0) deg -= 360.0;
  return deg_to_rad(deg);
}

Pose rounded_pose(double x, double y, double heading) { return Pose{round_mm(x), round_mm(y), round_heading(heading)}; }

/// One numeric generator parameter: its key, storage, allowed range and meaning.
struct NumericKey {
  const char* key;
  double* value;
  double min;
  double max;
  bool integer;
  const char* doc;
};

/// The setting every generator shares (the vehicle model) and the numeric keys of one.
struct GeneratorSetup {
  std::string model;
  std::vector<NumericKey> keys;
};

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// Applies the request's settings to `setup`; returns an error message or an empty string.
std::string apply_settings(const std::string& kind, const GeneratorRequest& request, GeneratorSetup& setup) {
  for (const auto& [key, text] : request.settings) {
    if (key == "model") {
      if (!named_vehicle_model(text)) return "generator " + kind + ": unknown vehicle model '" + text + "'";
      setup.model = text;
      continue;
    }
    NumericKey* found = nullptr;
    for (NumericKey& k : setup.keys)
      if (key == k.key) found = &k;
    if (!found) {
      std::string known = "model";
      for (const NumericKey& k : setup.keys) known += std::string(", ") + k.key;
      return "generator " + kind + ": unknown key '" + key + "' (known: " + known + ")";
    }
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v))
      return "generator " + kind + ": " + key + ": '" + text + "' is not a finite number";
    if (found->integer && v != std::floor(v)) return "generator " + kind + ": " + key + ": must be a whole number";
    if (v < found->min || v > found->max)
      return "generator " + kind + ": " + key + ": must be between " + format_number(found->min) + " and " +
             format_number(found->max);
    *found->value = v;
  }
  return {};
}

/// A fresh scenario with `count` vehicles of the chosen model named agv1, agv2, ...
Scenario empty_scenario(const std::string& kind, const GeneratorRequest& request, int count, const std::string& model_name) {
  Scenario s;
  s.name = kind + "-n" + std::to_string(count) + "-s" + std::to_string(request.seed);
  s.source = "<generator " + kind + ">";
  const VehicleModel model = *named_vehicle_model(model_name);
  for (int i = 0; i < count; ++i) s.vehicles.push_back(VehicleSpec{"agv" + std::to_string(i + 1), Pose{}, Pose{}, model});
  return s;
}

/// The vehicle's footprint grown by `margin` on every side.
std::vector<Vec2> grown_footprint(const VehicleModel& m, const Pose& p, double margin) {
  return rectangle_corners(p.position(), p.heading, m.length + 2.0 * margin, m.width + 2.0 * margin);
}

/// True if the footprints of the vehicles' goals are at least `gap` apart.
bool goals_apart(const Scenario& s, double gap) {
  for (size_t i = 0; i < s.vehicles.size(); ++i)
    for (size_t j = 0; j < i; ++j) {
      const auto a = grown_footprint(s.vehicles[i].model, s.vehicles[i].goal, 0.5 * gap);
      const auto b = grown_footprint(s.vehicles[j].model, s.vehicles[j].goal, 0.5 * gap);
      if (convex_polygon_distance(a, b) <= 0.0) return false;
    }
  return true;
}

/// Validity of a finished placement: validate_scenario() and goals apart.
bool placement_valid(const Scenario& s, double goal_gap) { return !validate_scenario(s) && goals_apart(s, goal_gap); }

constexpr int kPlacementAttempts = 200;

// --- antipodal -------------------------------------------------------------------------

struct AntipodalParams {
  double radius = 0.0, spacing = 3.0, angle_jitter_deg = 3.0, radius_jitter = 0.3, heading_jitter_deg = 5.0;
  double margin = 3.0, walls = 1.0;
  std::vector<NumericKey> keys() {
    return {
      {"radius", &radius, 0.0, 1e4, false, "m, circle radius; 0 = max(6, N * spacing / (2 pi))"},
      {"spacing", &spacing, 0.5, 100.0, false, "m of arc between neighbours when the radius is automatic"},
      {"angle_jitter_deg", &angle_jitter_deg, 0.0, 45.0, false, "deg, each start moves along the circle by up to +/- this"},
      {"radius_jitter", &radius_jitter, 0.0, 10.0, false, "m, each start moves radially by up to +/- this"},
      {"heading_jitter_deg", &heading_jitter_deg, 0.0, 45.0, false, "deg, start heading off the centre by up to +/- this"},
      {"margin", &margin, 0.5, 100.0, false, "m between the circle and the walls"},
      {"walls", &walls, 0.0, 1.0, true, "1: walls around the world, 0: none"},
    };
  }
};

GeneratorResult antipodal(const GeneratorRequest& request, int count) {
  AntipodalParams p;
  GeneratorSetup setup{"agv", p.keys()};
  if (auto error = apply_settings("antipodal", request, setup); !error.empty()) return {std::nullopt, error};
  const double spacing = p.spacing, angle_jitter_deg = p.angle_jitter_deg, radius_jitter = p.radius_jitter, heading_jitter_deg = p.heading_jitter_deg, margin = p.margin, walls = p.walls;
  const double radius = p.radius > 0.0 ? p.radius : std::max(6.0, count * spacing / (2.0 * kPi));
  SeededRandom rng(request.seed);
  Scenario s = empty_scenario("antipodal", request, count, setup.model);
  const double extent = radius + radius_jitter + s.vehicles.front().model.bounding_radius() + margin;
  if (walls != 0.0) s.world.bounds = Bounds{Vec2(-extent, -extent), Vec2(extent, extent)};
  // The whole ring turns by a random phase; each vehicle then jitters around its slot.
  const double phase = rng.uniform(0.0, 2.0 * kPi / count);
  for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
    for (int i = 0; i < count; ++i) {
      const double angle = phase + 2.0 * kPi * i / count + deg_to_rad(rng.uniform(-angle_jitter_deg, angle_jitter_deg));
      const double r = radius + rng.uniform(-radius_jitter, radius_jitter);
      const double toward_centre = angle + kPi;
      const double heading = toward_centre + deg_to_rad(rng.uniform(-heading_jitter_deg, heading_jitter_deg));
      VehicleSpec& v = s.vehicles[i];
      v.start = rounded_pose(r * std::cos(angle), r * std::sin(angle), heading);
      v.goal = rounded_pose(-v.start.x, -v.start.y, toward_centre);
    }
    if (placement_valid(s, 0.2)) return {s, {}};
  }
  return {std::nullopt, "generator antipodal: no valid placement found; give a larger radius"};
}

// --- intersection ------------------------------------------------------------------------

struct IntersectionParams {
  double road_width = 8.0, arm_length = 0.0, start_distance = 9.0, goal_distance = 10.0, spacing = 3.5;
  double position_jitter = 0.5, turn_left = 0.25, turn_right = 0.25;
  std::vector<NumericKey> keys() {
    return {
      {"road_width", &road_width, 3.0, 100.0, false, "m, width of each road (one lane each way, right-hand traffic)"},
      {"arm_length", &arm_length, 0.0, 1000.0, false, "m from the centre to the end of each arm (the walls); 0 = max(20, what the queues need)"},
      {"start_distance", &start_distance, 0.0, 1000.0, false, "m from the centre to the first vehicle of an approach"},
      {"goal_distance", &goal_distance, 0.0, 1000.0, false, "m from the centre to the first goal of an exit arm"},
      {"spacing", &spacing, 1.0, 100.0, false, "m between vehicles queued on one approach (and their goals)"},
      {"position_jitter", &position_jitter, 0.0, 10.0, false, "m, each start moves back along its lane by up to this"},
      {"turn_left", &turn_left, 0.0, 1.0, false, "probability that a vehicle turns left"},
      {"turn_right", &turn_right, 0.0, 1.0, false, "probability that a vehicle turns right (the rest go straight)"},
    };
  }
};

GeneratorResult intersection(const GeneratorRequest& request, int count) {
  IntersectionParams p;
  GeneratorSetup setup{"agv", p.keys()};
  if (auto error = apply_settings("intersection", request, setup); !error.empty()) return {std::nullopt, error};
  const double road_width = p.road_width, start_distance = p.start_distance, goal_distance = p.goal_distance, spacing = p.spacing, position_jitter = p.position_jitter, turn_left = p.turn_left, turn_right = p.turn_right;
  if (turn_left + turn_right > 1.0) return {std::nullopt, "generator intersection: turn_left + turn_right must not exceed 1"};
  const double half_road = 0.5 * road_width;
  const int queue = (count + 3) / 4;  // vehicles per approach, the last one possibly short
  const double far_start = start_distance + (queue - 1) * spacing + position_jitter + 1.0;
  // Worst case: the vehicles of the three other approaches all leave on one arm.
  const double far_goal = goal_distance + (std::min(count, 3 * queue) - 1) * spacing + 1.0;
  const double arm_needed = std::max(far_start, far_goal);
  const double arm_length = p.arm_length > 0.0 ? p.arm_length : std::max(20.0, std::ceil(arm_needed));
  if (start_distance < half_road + 1.0 || goal_distance < half_road + 1.0)
    return {std::nullopt, "generator intersection: start_distance and goal_distance must clear the crossing (road_width / 2 + 1 m)"};
  if (arm_needed > arm_length)
    return {std::nullopt, "generator intersection: arm_length too short for " + std::to_string(count) +
                              " vehicles (needs " + format_number(arm_needed) + " m)"};
  SeededRandom rng(request.seed);
  Scenario s = empty_scenario("intersection", request, count, setup.model);
  s.world.bounds = Bounds{Vec2(-arm_length, -arm_length), Vec2(arm_length, arm_length)};
  // Four blocks fill the corners between the roads.
  const double block = arm_length - half_road;
  const double block_centre = half_road + 0.5 * block;
  for (int qx : {-1, 1})
    for (int qy : {-1, 1})
      s.world.obstacles.push_back(Obstacle::box(Vec2(qx * block_centre, qy * block_centre), Vec2(block, block), 0.0));
  const int rotation = static_cast<int>(rng.below(4));  // which arm the first vehicle comes from
  for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
    std::map<int, int> exits_used;  // arm -> goals already placed on it
    for (int i = 0; i < count; ++i) {
      const int approach = (i + rotation) % 4;  // 0 from the west, 1 south, 2 east, 3 north
      const double travel = approach * 0.5 * kPi;  // heading while approaching
      const Vec2 along(std::cos(travel), std::sin(travel));
      const Vec2 right(along.y(), -along.x());
      const double d = start_distance + (i / 4) * spacing + rng.uniform(0.0, position_jitter);
      const Vec2 start = -d * along + (0.5 * half_road) * right;
      const double draw = rng.uniform01();
      const int turn = draw < turn_left ? 1 : (draw < turn_left + turn_right ? -1 : 0);  // +1 left, -1 right
      const double exit_heading = travel + turn * 0.5 * kPi;
      const int exit_arm = (approach + 4 + turn) % 4;
      const Vec2 out(std::cos(exit_heading), std::sin(exit_heading));
      const Vec2 out_right(out.y(), -out.x());
      const Vec2 goal = (goal_distance + exits_used[exit_arm]++ * spacing) * out + (0.5 * half_road) * out_right;
      s.vehicles[i].start = rounded_pose(start.x(), start.y(), travel);
      s.vehicles[i].goal = rounded_pose(goal.x(), goal.y(), exit_heading);
    }
    if (placement_valid(s, 0.2)) return {s, {}};
  }
  return {std::nullopt, "generator intersection: no valid placement found"};
}

// --- random ------------------------------------------------------------------------------

struct RandomParams {
  double width = 30.0, height = 20.0, obstacles = 6.0, obstacle_min = 1.0, obstacle_max = 3.0;
  double clearance = 0.5, min_trip = 6.0;
  std::vector<NumericKey> keys() {
    return {
      {"width", &width, 4.0, 1e4, false, "m, yard size along x (walls around it)"},
      {"height", &height, 4.0, 1e4, false, "m, yard size along y"},
      {"obstacles", &obstacles, 0.0, 1000.0, true, "number of obstacles (circles and boxes, half each on average)"},
      {"obstacle_min", &obstacle_min, 0.1, 100.0, false, "m, smallest obstacle diameter or box side"},
      {"obstacle_max", &obstacle_max, 0.1, 100.0, false, "m, largest obstacle diameter or box side"},
      {"clearance", &clearance, 0.0, 100.0, false, "m, least gap of a start or goal to obstacles, walls and other starts or goals"},
      {"min_trip", &min_trip, 0.0, 1e4, false, "m, least straight distance from a vehicle's start to its goal"},
    };
  }
};

GeneratorResult random_yard(const GeneratorRequest& request, int count) {
  RandomParams p;
  GeneratorSetup setup{"agv", p.keys()};
  if (auto error = apply_settings("random", request, setup); !error.empty()) return {std::nullopt, error};
  const double width = p.width, height = p.height, obstacles = p.obstacles, obstacle_min = p.obstacle_min, obstacle_max = p.obstacle_max, clearance = p.clearance, min_trip = p.min_trip;
  if (obstacle_max < obstacle_min) return {std::nullopt, "generator random: obstacle_max must not be below obstacle_min"};
  SeededRandom rng(request.seed);
  Scenario s = empty_scenario("random", request, count, setup.model);
  const Vec2 half(0.5 * width, 0.5 * height);
  s.world.bounds = Bounds{-half, half};
  const VehicleModel& model = s.vehicles.front().model;
  const double inset = model.bounding_radius() + clearance;
  if (inset * 2.0 >= std::min(width, height)) return {std::nullopt, "generator random: the yard is too small for the vehicle"};

  // A pose whose grown footprint clears the obstacles and the poses placed before it.
  auto free_pose = [&](const std::vector<Pose>& placed) -> std::optional<Pose> {
    for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
      const Pose p = rounded_pose(rng.uniform(-half.x() + inset, half.x() - inset), rng.uniform(-half.y() + inset, half.y() - inset),
                                  rng.uniform(-kPi, kPi));
      const auto grown = grown_footprint(model, p, clearance);
      bool clear = true;
      for (const Obstacle& o : s.world.obstacles) clear = clear && polygon_obstacle_distance(grown, o) > 0.0;
      for (const Pose& q : placed)
        clear = clear && convex_polygon_distance(grown, grown_footprint(model, q, clearance)) > 0.0;
      if (clear) return p;
    }
    return std::nullopt;
  };

  for (int layout = 0; layout < 20; ++layout) {
    s.world.obstacles.clear();
    for (int k = 0; k < static_cast<int>(obstacles); ++k) {
      const double size_a = round_mm(rng.uniform(obstacle_min, obstacle_max));
      const double size_b = round_mm(rng.uniform(obstacle_min, obstacle_max));
      const Vec2 centre(round_mm(rng.uniform(-half.x(), half.x())), round_mm(rng.uniform(-half.y(), half.y())));
      const double angle = round_heading(rng.uniform(-kPi, kPi));
      if (rng.chance(0.5)) s.world.obstacles.push_back(Obstacle::circle(centre, 0.5 * size_a));
      else s.world.obstacles.push_back(Obstacle::box(centre, Vec2(size_a, size_b), angle));
    }
    std::vector<Pose> starts, goals;
    bool placed_all = true;
    for (int i = 0; i < count && placed_all; ++i) {
      bool found = false;
      for (int attempt = 0; attempt < kPlacementAttempts && !found; ++attempt) {
        auto start = free_pose(starts);
        auto goal = free_pose(goals);
        if (!start || !goal) break;
        if ((start->position() - goal->position()).norm() < min_trip) continue;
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
    if (placement_valid(s, clearance)) return {s, {}};
  }
  return {std::nullopt, "generator random: no valid placement found; use fewer vehicles or obstacles or a larger yard"};
}

// --- terminal ----------------------------------------------------------------------------

struct TerminalParams {
  double rows = 3.0, columns = 3.0, stack_length = 8.0, stack_width = 2.6, lane_width = 3.4, cross_lane = 3.5;
  double apron = 6.0, quay_spacing = 3.0, import_share = 0.5;
  std::vector<NumericKey> keys() {
    return {
      {"rows", &rows, 1.0, 100.0, true, "rows of container stacks (east-west), a lane above each"},
      {"columns", &columns, 1.0, 100.0, true, "stacks per row"},
      {"stack_length", &stack_length, 2.0, 100.0, false, "m, stack size along x"},
      {"stack_width", &stack_width, 1.0, 100.0, false, "m, stack size along y"},
      {"lane_width", &lane_width, 2.0, 100.0, false, "m, east-west lane between two rows"},
      {"cross_lane", &cross_lane, 2.0, 100.0, false, "m, north-south lane between stacks and at both ends of a row"},
      {"apron", &apron, 3.0, 100.0, false, "m, depth of the quay apron below the lowest row"},
      {"quay_spacing", &quay_spacing, 1.5, 100.0, false, "m between neighbouring quay positions"},
      {"import_share", &import_share, 0.0, 1.0, false, "probability that an AGV drives quay -> stack (else stack -> quay)"},
    };
  }
};

GeneratorResult terminal(const GeneratorRequest& request, int count) {
  TerminalParams p;
  GeneratorSetup setup{"agv", p.keys()};
  if (auto error = apply_settings("terminal", request, setup); !error.empty()) return {std::nullopt, error};
  const double rows = p.rows, columns = p.columns, stack_length = p.stack_length, stack_width = p.stack_width, lane_width = p.lane_width, cross_lane = p.cross_lane, apron = p.apron, quay_spacing = p.quay_spacing, import_share = p.import_share;
  const int n_rows = static_cast<int>(rows), n_columns = static_cast<int>(columns);
  SeededRandom rng(request.seed);
  Scenario s = empty_scenario("terminal", request, count, setup.model);
  const double pitch_x = stack_length + cross_lane, pitch_y = stack_width + lane_width;
  const double half_width = 0.5 * (n_columns * stack_length + (n_columns + 1) * cross_lane);
  const double top = apron + n_rows * pitch_y;
  s.world.bounds = Bounds{Vec2(-half_width, 0.0), Vec2(half_width, top)};  // the quay edge is y = 0
  std::vector<double> column_x;
  for (int c = 0; c < n_columns; ++c) column_x.push_back((c - 0.5 * (n_columns - 1)) * pitch_x);
  for (int r = 0; r < n_rows; ++r)
    for (double x : column_x)
      s.world.obstacles.push_back(Obstacle::box(Vec2(x, apron + r * pitch_y + 0.5 * stack_width), Vec2(stack_length, stack_width), 0.0));

  // Quay positions along the apron; stack positions in the lane above each row, beside a stack.
  std::vector<Vec2> quay, stacks;
  for (double x = -half_width + quay_spacing; x <= half_width - quay_spacing + 1e-9; x += quay_spacing) quay.emplace_back(x, 0.5 * apron);
  const double beside = 0.25 * stack_length;
  for (int r = 0; r < n_rows; ++r)
    for (double x : column_x)
      for (double dx : {-beside, beside}) stacks.emplace_back(x + dx, apron + r * pitch_y + stack_width + 0.5 * lane_width);
  if (count > static_cast<int>(quay.size()) || count > static_cast<int>(stacks.size()))
    return {std::nullopt, "generator terminal: " + std::to_string(count) + " AGVs need " + std::to_string(count) +
                              " quay and stack positions; the layout has " + std::to_string(quay.size()) + " and " +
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
      const bool import = rng.chance(import_share);
      const Pose at_quay = rounded_pose(q.x(), q.y(), quay_heading), at_stack = rounded_pose(st.x(), st.y(), stack_heading);
      s.vehicles[i].start = import ? at_quay : at_stack;
      s.vehicles[i].goal = import ? at_stack : at_quay;
    }
    if (placement_valid(s, 0.2)) return {s, {}};
  }
  return {std::nullopt, "generator terminal: no valid placement found"};
}

/// The documented keys of a generator's parameter struct, with its defaults.
template <class Params>
std::vector<GeneratorKey> describe() {
  Params p;
  std::vector<GeneratorKey> out;
  for (const NumericKey& k : p.keys()) out.push_back({k.key, format_number(*k.value), k.doc});
  return out;
}

struct GeneratorEntry {
  const char* name;
  int default_vehicles;
  std::function<GeneratorResult(const GeneratorRequest&, int)> make;
  std::function<std::vector<GeneratorKey>()> keys;
};

const std::vector<GeneratorEntry>& registry() {
  static const std::vector<GeneratorEntry> entries{
      {"antipodal", 4, antipodal, describe<AntipodalParams>},
      {"intersection", 4, intersection, describe<IntersectionParams>},
      {"random", 4, random_yard, describe<RandomParams>},
      {"terminal", 4, terminal, describe<TerminalParams>},
  };
  return entries;
}

}  // namespace

GeneratorResult generate_scenario(const GeneratorRequest& request) {
  for (const GeneratorEntry& g : registry()) {
    if (request.kind != g.name) continue;
    const int count = request.vehicles < 0 ? g.default_vehicles : request.vehicles;
    if (count < 1 || count > 1000) return {std::nullopt, "generator " + request.kind + ": vehicles must be between 1 and 1000"};
    return g.make(request, count);
  }
  std::string known;
  for (const std::string& n : generator_names()) known += (known.empty() ? "" : ", ") + n;
  return {std::nullopt, "unknown generator '" + request.kind + "' (known: " + known + ")"};
}

std::vector<std::string> generator_names() {
  std::vector<std::string> names;
  for (const GeneratorEntry& g : registry()) names.push_back(g.name);
  return names;
}

int generator_default_vehicles(const std::string& kind) {
  for (const GeneratorEntry& g : registry())
    if (kind == g.name) return g.default_vehicles;
  return 0;
}

std::vector<GeneratorKey> generator_keys(const std::string& kind) {
  for (const GeneratorEntry& g : registry()) {
    if (kind != g.name) continue;
    std::string models;
    for (const std::string& m : named_vehicle_model_names()) models += (models.empty() ? "" : ", ") + m;
    std::vector<GeneratorKey> keys{{"model", "agv", "named vehicle model of every vehicle (" + models + ")"}};
    for (GeneratorKey& k : g.keys()) keys.push_back(std::move(k));
    return keys;
  }
  return {};
}

std::optional<std::string> parse_generator_spec(const std::string& spec, GeneratorRequest& request) {
  const auto colon = spec.find(':');
  request.kind = spec.substr(0, colon);
  request.settings.clear();
  if (request.kind.empty()) return "generator spec '" + spec + "': the kind is missing";
  if (colon == std::string::npos) return std::nullopt;
  std::size_t pos = colon + 1;
  while (pos <= spec.size()) {
    const auto comma = std::min(spec.find(',', pos), spec.size());
    const std::string item = spec.substr(pos, comma - pos);
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) return "generator spec '" + spec + "': '" + item + "' is not key=value";
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    if (key == "vehicles") {
      char* end = nullptr;
      const long n = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || n < 1) return "generator spec '" + spec + "': vehicles must be a positive whole number";
      request.vehicles = static_cast<int>(n);
    } else {
      request.settings.emplace_back(key, value);
    }
    pos = comma + 1;
  }
  return std::nullopt;
}

}  // namespace fleetbed
