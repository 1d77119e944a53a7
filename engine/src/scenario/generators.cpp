// Seeded scenario generators (docs/batch.md lists their keys): the public entry points
// over the registry, the portable random numbers and what the generator files share.
// Each generator lives in its own file (generators_antipodal.cpp, ...), draws from one
// SeededRandom, rounds what it places (mm, 0.01 deg) so that the written file reads back
// as the same scenario, and checks the result with validate_scenario().
#include "fleetbed/scenario/generators.h"

#include "fleetbed/scenario/departure.h"
#include "fleetbed/scenario/scenario_loader.h"
#include "scenario/generator_registry.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace fleetbed {

double SeededRandom::uniform01() {
  // 53 random bits fill a double's mantissa exactly: k * 2^-53, k in [0, 2^53).
  return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0);
}

std::uint64_t SeededRandom::below(std::uint64_t n) {
  if (n <= 1) return 0;
  // Reject the draws of the incomplete last block of n values so every residue is
  // equally likely.
  const std::uint64_t limit = UINT64_MAX - (UINT64_MAX % n);
  std::uint64_t draw = next();
  while (draw >= limit) draw = next();
  return draw % n;
}

namespace detail {

const std::vector<GeneratorEntry>& generator_registry() {
  static const std::vector<GeneratorEntry> entries{
      antipodal_generator(),
      intersection_generator(),
      random_generator(),
      terminal_generator(),
  };
  return entries;
}

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

RangeCheck& RangeCheck::between(const char* key, double value, double lo, double hi) {
  if (!error && (value < lo || value > hi))
    error =
        std::string(key) + ": must be between " + format_number(lo) + " and " + format_number(hi);
  return *this;
}

double round_mm(double metres) { return std::round(metres * 1000.0) / 1000.0; }

double round_heading(double radians) {
  double deg = std::round(rad_to_deg(wrap_angle(radians)) * 100.0) / 100.0;
  if (deg >= 180.0) deg -= 360.0;
  return deg_to_rad(deg);
}

Pose rounded_pose(double x, double y, double heading) {
  return Pose{round_mm(x), round_mm(y), round_heading(heading)};
}

Scenario empty_scenario(const std::string& kind, const GeneratorRequest& request, int count,
                        const std::string& model_name) {
  Scenario s;
  s.name = kind + "-n" + std::to_string(count) + "-s" + std::to_string(request.seed);
  s.source = "<generator " + kind + ">";
  const VehicleModel model = *named_vehicle_model(model_name);
  for (int i = 0; i < count; ++i)
    s.vehicles.push_back(VehicleSpec{"agv" + std::to_string(i + 1), Pose{}, Pose{}, model});
  return s;
}

namespace {

/// True if the vehicles' bodies at their goals, grown by `gap / 2`, are apart.
bool goals_apart(const Scenario& s, double gap) {
  for (size_t i = 0; i < s.vehicles.size(); ++i)
    for (size_t j = 0; j < i; ++j) {
      const auto a = body_rectangle(s.vehicles[i].model, s.vehicles[i].goal, 0.5 * gap);
      const auto b = body_rectangle(s.vehicles[j].model, s.vehicles[j].goal, 0.5 * gap);
      if (convex_polygon_distance(a, b) <= 0.0) return false;
    }
  return true;
}

/// The registry entry of `kind`, or nullptr.
const GeneratorEntry* find_generator(const std::string& kind) {
  for (const GeneratorEntry& g : generator_registry())
    if (kind == g.name) return &g;
  return nullptr;
}

}  // namespace

bool LeaveableEnds::clear_of_world(const Pose& pose, TripEnd end) const {
  return departure_clear(model_, pose, end, distance_, world_, {});
}

bool LeaveableEnds::add(int vehicle, TripEnd end, const Pose& pose) {
  std::vector<std::vector<Vec2>> others;
  for (const PlacedEnd& e : ends_)
    if (e.vehicle != vehicle && e.end == end) others.push_back(e.footprint);
  unsigned turns = 0;
  for (unsigned k = 0; k < 3; ++k)
    if (leave_arc_clear(model_, pose, end, kArcTurns[k], distance_, world_, others))
      turns |= 1u << k;
  if (turns == 0) return false;
  const std::vector<std::vector<Vec2>> mine{vehicle_footprint(model_, pose)};
  const World open;  // the placed ends have cleared the world already
  std::vector<unsigned> kept;
  for (const PlacedEnd& e : ends_) {
    kept.push_back(e.turns);
    if (e.vehicle == vehicle || e.end != end) continue;
    for (unsigned k = 0; k < 3; ++k)
      if ((kept.back() >> k & 1u) &&
          !leave_arc_clear(model_, e.pose, e.end, kArcTurns[k], distance_, open, mine))
        kept.back() &= ~(1u << k);
    if (kept.back() == 0) return false;
  }
  for (std::size_t n = 0; n < ends_.size(); ++n) ends_[n].turns = kept[n];
  ends_.push_back({vehicle, end, pose, mine.front(), turns});
  return true;
}

bool LeaveableEnds::add_vehicle(int vehicle, const Pose& start, const Pose& goal, double goal_gap) {
  const auto grown_goal = body_rectangle(model_, goal, 0.5 * goal_gap);
  for (const PlacedEnd& e : ends_)
    if (e.end == TripEnd::goal && e.vehicle != vehicle &&
        convex_polygon_distance(grown_goal, body_rectangle(model_, e.pose, 0.5 * goal_gap)) <= 0.0)
      return false;
  const std::vector<PlacedEnd> before = ends_;
  if (add(vehicle, TripEnd::start, start) && add(vehicle, TripEnd::goal, goal)) return true;
  ends_ = before;
  return false;
}

bool placement_valid(const Scenario& s, double goal_gap) {
  return !validate_scenario(s) && goals_apart(s, goal_gap) && !unleaveable_end(s);
}

}  // namespace detail

GeneratorResult generate_scenario(const GeneratorRequest& request) {
  const detail::GeneratorEntry* g = detail::find_generator(request.kind);
  if (!g) {
    std::string known;
    for (const std::string& n : generator_names()) known += (known.empty() ? "" : ", ") + n;
    return {std::nullopt, "unknown generator '" + request.kind + "' (known: " + known + ")"};
  }
  const int count = request.vehicles < 0 ? g->default_vehicles : request.vehicles;
  if (count < 1 || count > 1000)
    return {std::nullopt, "generator " + request.kind + ": vehicles must be between 1 and 1000"};
  return g->make(request, count);
}

std::string generator_file_comment(const GeneratorRequest& request, const Scenario& scenario) {
  std::string command = "fleetbed generate " + request.kind + " --seed " +
                        std::to_string(request.seed) + " --vehicles " +
                        std::to_string(scenario.vehicles.size());
  for (const auto& [key, value] : request.settings) command += " --set " + key + "=" + value;
  std::string text = "# generated by `" + command + "`\n";
  if (scenario.vehicles.empty()) return text;
  const VehicleModel& model = scenario.vehicles.front().model;
  if (model.point)
    return text + "# point vehicles turn on the spot: every start and goal footprint is clear\n";
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "# every start can be left and every goal reached driving forward, over %.3f m "
                "on an arc of\n# R_min = %.3f m (left or right) or straight, the footprint "
                "clear of the obstacles, the walls\n# and the other vehicles' starts (when "
                "leaving) or goals (when arriving);\n# see fleetbed/scenario/departure.h\n",
                departure_distance(model), model.min_turning_radius());
  return text + buf;
}

std::vector<std::string> generator_names() {
  std::vector<std::string> names;
  for (const detail::GeneratorEntry& g : detail::generator_registry()) names.push_back(g.name);
  return names;
}

int generator_default_vehicles(const std::string& kind) {
  const detail::GeneratorEntry* g = detail::find_generator(kind);
  return g ? g->default_vehicles : 0;
}

std::string generator_description(const std::string& kind) {
  const detail::GeneratorEntry* g = detail::find_generator(kind);
  return g ? g->description : "";
}

std::vector<GeneratorKey> generator_keys(const std::string& kind) {
  const detail::GeneratorEntry* g = detail::find_generator(kind);
  if (!g) return {};
  std::string models;
  for (const std::string& m : named_vehicle_model_names())
    models += (models.empty() ? "" : ", ") + m;
  std::vector<GeneratorKey> keys{
      {"model", "agv", "named vehicle model of every vehicle (" + models + ")"}};
  for (GeneratorKey& k : g->keys()) keys.push_back(std::move(k));
  return keys;
}

std::optional<std::string> parse_generator_spec(const std::string& spec,
                                                GeneratorRequest& request) {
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
    if (eq == std::string::npos || eq == 0)
      return "generator spec '" + spec + "': '" + item + "' is not key=value";
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    if (key == "vehicles") {
      char* end = nullptr;
      const long n = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || n < 1)
        return "generator spec '" + spec + "': vehicles must be a positive whole number";
      request.vehicles = static_cast<int>(n);
    } else {
      request.settings.emplace_back(key, value);
    }
    pos = comma + 1;
  }
  return std::nullopt;
}

}  // namespace fleetbed
