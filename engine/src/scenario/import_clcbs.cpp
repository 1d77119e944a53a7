#include "fleetbed/scenario/import_clcbs.h"

#include "scenario/scenario_checks.h"

#include "fleetbed/core/physics_limits.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fleetbed {

namespace {

/// The body centre lies this far ahead of the rear axle (half the wheelbase, see
/// VehicleModel).
double axle_to_centre() { return 0.5 * clcbs_vehicle_model().wheelbase; }

/// Thrown inside the importer only; turned into a ScenarioError at the API boundary.
struct ImportFailure {
  ScenarioError error;
};

[[noreturn]] void fail(const std::string& file, const YAML::Node& node, const std::string& key,
                       const std::string& message) {
  ScenarioError e;
  e.file = file;
  e.line = node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
  e.column = node.Mark().column >= 0 ? node.Mark().column + 1 : 0;
  e.key = key;
  e.message = message;
  throw ImportFailure{e};
}

double read_number(const std::string& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) fail(file, node, key, "expected a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(file, node, key, "expected a number, got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(value)) fail(file, node, key, "must be finite");
  return value;
}

/// A sequence of exactly `n` numbers.
std::vector<double> read_numbers(const std::string& file, const YAML::Node& node,
                                 const std::string& key, std::size_t n) {
  if (!node.IsSequence() || node.size() != n)
    fail(file, node, key, "expected a list of " + std::to_string(n) + " numbers");
  std::vector<double> values;
  for (std::size_t i = 0; i < n; ++i)
    values.push_back(read_number(file, node[i], key + "[" + std::to_string(i) + "]"));
  return values;
}

YAML::Node require(const std::string& file, const YAML::Node& map, const char* name,
                   const std::string& key) {
  if (!map[name]) fail(file, map, key.empty() ? name : key + "." + name, "missing");
  return map[name];
}

Pose read_pose(const std::string& file, const YAML::Node& node, const std::string& key,
               const Vec2& map_size) {
  const std::vector<double> v = read_numbers(file, node, key, 3);
  if (v[0] < 0.0 || v[0] > map_size.x() || v[1] < 0.0 || v[1] > map_size.y())
    fail(file, node, key, "rear axle outside the map");
  return clcbs_pose_to_fleetbed(v[0], v[1], v[2]);
}

/// The two poses a vehicle stands at.
enum class End { start, goal };
constexpr End kEnds[] = {End::start, End::goal};

/// The vehicle standing at its start or goal.
detail::StandingVehicle standing(const VehicleSpec& v, End end) {
  return {v.model, end == End::start ? v.start : v.goal};
}

/// "start of agent3", "goal of agent3".
std::string describe(const VehicleSpec& v, End end) {
  return std::string(end == End::start ? "start" : "goal") + " of " + v.name;
}

}  // namespace

VehicleModel clcbs_vehicle_model() { return *named_vehicle_model("clcbs"); }

Pose clcbs_pose_to_fleetbed(double x, double y, double yaw) {
  const double heading = wrap_angle(-yaw);
  return {x + axle_to_centre() * std::cos(heading), y + axle_to_centre() * std::sin(heading),
          heading};
}

Pose fleetbed_pose_to_clcbs(const Pose& pose) {
  return {pose.x - axle_to_centre() * std::cos(pose.heading),
          pose.y - axle_to_centre() * std::sin(pose.heading), wrap_angle(-pose.heading)};
}

Bounds clcbs_world_bounds(double width, double height) {
  // The footprint's farthest corners from the rear axle are the front ones.
  const VehicleModel m = clcbs_vehicle_model();
  const double reach = std::hypot(0.5 * m.length + axle_to_centre(), 0.5 * m.width);
  return {Vec2(-reach, -reach), Vec2(width + reach, height + reach)};
}

std::vector<std::string> footprint_conflicts(const Scenario& scenario) {
  using detail::standing_contact;
  std::vector<std::string> issues;
  const auto& vehicles = scenario.vehicles;
  for (const VehicleSpec& v : vehicles) {
    for (std::size_t k = 0; k < scenario.world.obstacles.size(); ++k) {
      const Obstacle& o = scenario.world.obstacles[k];
      for (const End end : kEnds) {
        if (const auto c = standing_contact(standing(v, end), o)) {
          std::ostringstream s;
          s << describe(v, end) << " " << physics::contact_verb(c->gap) << " obstacle " << k
            << " at (" << o.center.x() << ", " << o.center.y() << ")"
            << physics::contact_detail(c->gap, c->contact);
          issues.push_back(s.str());
        }
      }
    }
  }
  if (const auto& bounds = scenario.world.bounds) {
    for (const VehicleSpec& v : vehicles)
      for (const End end : kEnds)
        if (const auto c = standing_contact(standing(v, end), *bounds))
          issues.push_back(describe(v, end) + " " + physics::contact_verb(c->gap) +
                           " the world's bounds" + physics::contact_detail(c->gap, c->contact));
  }
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    for (std::size_t j = i + 1; j < vehicles.size(); ++j) {
      const VehicleSpec& a = vehicles[i];
      const VehicleSpec& b = vehicles[j];
      for (const End end : kEnds)
        if (const auto c = standing_contact(standing(a, end), standing(b, end)))
          issues.push_back(describe(a, end) + " " + physics::contact_verb(c->gap) + " the " +
                           describe(b, end) + physics::contact_detail(c->gap, c->contact));
    }
  }
  return issues;
}

ClcbsImportResult import_clcbs_text(const std::string& text, const std::string& file) {
  ClcbsImportResult result;
  try {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      ScenarioError error;
      error.file = file;
      error.line = e.mark.line + 1;
      error.column = e.mark.column + 1;
      error.message = e.msg;
      throw ImportFailure{error};
    }
    if (!root.IsMap()) fail(file, root, "", "a CL-CBS instance is a map with 'agents' and 'map'");
    const YAML::Node map = require(file, root, "map", "");
    const std::vector<double> size =
        read_numbers(file, require(file, map, "dimensions", "map"), "map.dimensions", 2);
    if (size[0] <= 0.0 || size[1] <= 0.0)
      fail(file, map["dimensions"], "map.dimensions", "must be positive");
    const Vec2 map_size(size[0], size[1]);

    ClcbsImport import;
    Scenario& s = import.scenario;
    s.name = std::filesystem::path(file).stem().string();
    s.source = file;
    s.world.bounds = clcbs_world_bounds(size[0], size[1]);
    if (const YAML::Node obstacles = map["obstacles"]; obstacles && !obstacles.IsNull()) {
      if (!obstacles.IsSequence()) fail(file, obstacles, "map.obstacles", "expected a list");
      for (std::size_t k = 0; k < obstacles.size(); ++k) {
        const std::vector<double> c =
            read_numbers(file, obstacles[k], "map.obstacles[" + std::to_string(k) + "]", 2);
        s.world.obstacles.push_back(Obstacle::circle(Vec2(c[0], c[1]), kClcbsObstacleRadius));
      }
    }

    const YAML::Node agents = require(file, root, "agents", "");
    if (!agents.IsSequence() || agents.size() == 0)
      fail(file, agents, "agents", "expected a non-empty list");
    const VehicleModel model = clcbs_vehicle_model();
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const std::string key = "agents[" + std::to_string(i) + "]";
      const YAML::Node agent = agents[i];
      if (!agent.IsMap()) fail(file, agent, key, "expected a map with name, start and goal");
      VehicleSpec v;
      v.name = agent["name"] ? agent["name"].as<std::string>() : "agent" + std::to_string(i);
      v.start = read_pose(file, require(file, agent, "start", key), key + ".start", map_size);
      v.goal = read_pose(file, require(file, agent, "goal", key), key + ".goal", map_size);
      v.model = model;
      s.vehicles.push_back(v);
    }
    import.infeasible = footprint_conflicts(s);
    result.import = std::move(import);
  } catch (const ImportFailure& f) {
    result.error = f.error;
  } catch (const YAML::Exception& e) {
    ScenarioError error;
    error.file = file;
    error.line = e.mark.line + 1;
    error.column = e.mark.column + 1;
    error.message = e.msg;
    result.error = error;
  }
  return result;
}

ClcbsImportResult import_clcbs_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ClcbsImportResult result;
    result.error = ScenarioError{path, 0, 0, "", "cannot read the file"};
    return result;
  }
  std::stringstream text;
  text << in.rdbuf();
  return import_clcbs_text(text.str(), path);
}

}  // namespace fleetbed
