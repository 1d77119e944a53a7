#include "fleetbed/scenario/scenario_loader.h"

#include "scenario/scenario_checks.h"
#include "scenario/yaml_reader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <type_traits>

namespace fleetbed {

std::string ScenarioError::to_string() const {
  std::ostringstream out;
  out << file << ':' << line << ':' << column << ": " << (key.empty() ? "(file)" : key) << ": "
      << message;
  return out.str();
}

namespace {

using detail::LoadFailure;
using detail::Reader;

Obstacle read_obstacle(Reader& r, const YAML::Node& node, const std::string& key) {
  r.check_map(node, key, {"circle", "box", "polygon"});
  if (node.size() != 1) r.fail(node, key, "an obstacle is exactly one of circle, box or polygon");
  const auto kv = *node.begin();
  const std::string kind = kv.first.Scalar();
  const YAML::Node body = kv.second;
  const std::string path = key + "." + kind;
  Obstacle o;
  if (kind == "circle") {
    r.check_map(body, path, {"center", "radius"});
    if (!body["center"] || !body["radius"]) r.fail(body, path, "a circle needs center and radius");
    o = Obstacle::circle(r.point(body["center"], path + ".center"),
                         r.number(body["radius"], path + ".radius"));
    if (!(o.radius > 0.0)) r.fail(body["radius"], path + ".radius", "must be greater than 0");
  } else if (kind == "box") {
    r.check_map(body, path, {"center", "size", "angle_deg"});
    if (!body["center"] || !body["size"]) r.fail(body, path, "a box needs center and size");
    const Vec2 size = r.point(body["size"], path + ".size");
    if (!(size.x() > 0.0) || !(size.y() > 0.0))
      r.fail(body["size"], path + ".size", "both sides must be greater than 0");
    const double angle =
        body["angle_deg"] ? deg_to_rad(r.number(body["angle_deg"], path + ".angle_deg")) : 0.0;
    o = Obstacle::box(r.point(body["center"], path + ".center"), size, angle);
  } else {
    r.check_map(body, path, {"points"});
    const YAML::Node pts = body["points"];
    if (!pts || !pts.IsSequence())
      r.fail(body, path + ".points", "a polygon needs a list of points [[x, y], ...]");
    if (pts.size() > limits::kMaxPolygonPoints)
      r.fail(pts, path + ".points", detail::polygon_size_message());
    std::vector<Vec2> points;
    for (size_t i = 0; i < pts.size(); ++i)
      points.push_back(r.point(pts[i], path + ".points[" + std::to_string(i) + "]"));
    if (points.size() < 3) r.fail(pts, path + ".points", "a polygon needs at least 3 points");
    if (!is_convex_polygon(points))
      r.fail(pts, path + ".points",
             "the polygon must be convex, with no repeated or collinear points");
    o = Obstacle::polygon(std::move(points));
  }
  // Sizes Box2D cannot hold, coordinates beyond its float precision.
  if (auto issue = detail::check_obstacle(o, path))
    r.fail(r.mark_of(issue->key), issue->key, issue->message);
  return o;
}

VehicleModel read_model(Reader& r, const YAML::Node& node, const std::string& key) {
  if (node.IsScalar()) {
    auto named = named_vehicle_model(node.Scalar());
    if (!named) {
      std::string choices;
      for (const auto& n : named_vehicle_model_names())
        choices += (choices.empty() ? "" : ", ") + n;
      r.fail(node, key,
             "unknown vehicle model '" + node.Scalar() + "' (expected one of: " + choices + ")");
    }
    return *named;
  }
  if (!node.IsMap()) r.fail(node, key, "expected a model name or a map of model keys");
  // An inline model starts from a named one (`base`, default agv) and overrides its keys.
  VehicleModel m = *named_vehicle_model("agv");
  if (const YAML::Node base = node["base"]) {
    auto named = named_vehicle_model(r.string(base, key + ".base"));
    if (!named) r.fail(base, key + ".base", "unknown vehicle model '" + base.Scalar() + "'");
    m = *named;
  }
  m.name = "custom";
  r.fields(node, key, m, {"base", "name", "point"});
  if (const YAML::Node name = node["name"]) m.name = r.string(name, key + ".name");
  if (const YAML::Node point = node["point"]) m.point = r.boolean(point, key + ".point");
  if (auto issue = detail::check_vehicle_model(m, key))
    r.fail(r.mark_of(issue->key), issue->key, issue->message);
  return m;
}

void read_planner(Reader& r, const YAML::Node& node, const std::string& key,
                  PlannerParams& planner) {
  if (!node.IsMap()) r.fail(node, key, "expected a map of planner keys");
  // The preset is applied first so that the other keys override it.
  if (const YAML::Node preset = node["preset"]) {
    const std::string name = r.string(preset, key + ".preset");
    auto p = planner_preset(name);
    if (!p) {
      std::string choices;
      for (const auto& n : planner_preset_names()) choices += (choices.empty() ? "" : ", ") + n;
      r.fail(preset, key + ".preset",
             "unknown preset '" + name + "' (expected one of: " + choices + ")");
    }
    planner = *p;
  }
  r.fields(node, key, planner, {"preset"});
  // A method without its own cost takes the one its preset pairs with it.
  if (node["interference"] && !node["interference_cost"])
    select_interference_method(planner, planner.interference);
}

/// Reads a whole scenario document.
Scenario read_scenario(Reader& r, const YAML::Node& root, const std::string& file,
                       PlacementCheck placement) {
  Scenario s;
  s.source = file;
  r.remember("", root.Mark());
  if (!root.IsMap())
    r.fail(root, "", "a scenario file is a map with keys name, world, vehicles, ...");
  r.check_map(root, "",
              {"name", "world", "vehicles", "planner", "tracker", "sim", "render", "check"});
  if (const YAML::Node name = root["name"]) s.name = r.string(name, "name");

  if (const YAML::Node world = root["world"]) {
    r.check_map(world, "world", {"bounds", "obstacles"});
    if (const YAML::Node b = world["bounds"]) {
      const auto v = r.numbers(b, "world.bounds", 4, "bounds [xmin, ymin, xmax, ymax]");
      if (!(v[2] > v[0]) || !(v[3] > v[1]))
        r.fail(b, "world.bounds",
               "must be [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax");
      s.world.bounds = Bounds{{v[0], v[1]}, {v[2], v[3]}};
    }
    if (const YAML::Node obs = world["obstacles"]) {
      if (!obs.IsSequence()) r.fail(obs, "world.obstacles", "expected a list of obstacles");
      if (obs.size() > limits::kMaxObstacles)
        r.fail(obs, "world.obstacles", detail::obstacle_count_message());
      for (size_t i = 0; i < obs.size(); ++i) {
        const std::string key = "world.obstacles[" + std::to_string(i) + "]";
        r.remember(key, obs[i].Mark());
        s.world.obstacles.push_back(read_obstacle(r, obs[i], key));
      }
    }
  }

  const YAML::Node vehicles = root["vehicles"];
  if (!vehicles) r.fail(root, "vehicles", "missing: a scenario needs a list of vehicles");
  if (!vehicles.IsSequence() || vehicles.size() == 0)
    r.fail(vehicles, "vehicles", "expected a non-empty list of vehicles");
  if (vehicles.size() > limits::kMaxVehicles)
    r.fail(vehicles, "vehicles", detail::vehicle_count_message());
  for (size_t i = 0; i < vehicles.size(); ++i) {
    const YAML::Node v = vehicles[i];
    const std::string key = "vehicles[" + std::to_string(i) + "]";
    r.remember(key, v.Mark());
    r.check_map(v, key, {"name", "start", "goal", "model"});
    VehicleSpec spec;
    spec.name = v["name"] ? r.string(v["name"], key + ".name") : "vehicle" + std::to_string(i + 1);
    if (!v["start"])
      r.fail(v, key + ".start", "missing: every vehicle needs a start pose [x, y, heading_deg]");
    if (!v["goal"])
      r.fail(v, key + ".goal", "missing: every vehicle needs a goal pose [x, y, heading_deg]");
    spec.start = r.pose(v["start"], key + ".start");
    spec.goal = r.pose(v["goal"], key + ".goal");
    spec.model =
        v["model"] ? read_model(r, v["model"], key + ".model") : *named_vehicle_model("agv");
    s.vehicles.push_back(std::move(spec));
  }

  if (const YAML::Node planner = root["planner"]) read_planner(r, planner, "planner", s.planner);
  if (const YAML::Node tracker = root["tracker"]) r.fields(tracker, "tracker", s.tracker);
  if (const YAML::Node sim = root["sim"]) r.fields(sim, "sim", s.sim);
  if (const YAML::Node render = root["render"]) r.fields(render, "render", s.render);
  if (const YAML::Node check = root["check"]) r.fields(check, "check", s.check);

  if (auto issue = detail::check_settings(s))
    r.fail(r.mark_of(issue->key), issue->key, issue->message);
  if (auto issue = detail::check_geometry(s, placement))
    r.fail(r.mark_of(issue->key), issue->key, issue->message);
  if (auto issue = detail::check_run_length(s))
    r.fail(r.mark_of(issue->key), issue->key, issue->message);
  return s;
}

ScenarioLoad load_from(const std::string& text, const std::string& file,
                       PlacementCheck placement = PlacementCheck::on) {
  ScenarioLoad result;
  Reader reader(file);
  try {
    // A second document would be silently ignored: a scenario file holds one.
    const std::vector<YAML::Node> documents = YAML::LoadAll(text);
    for (size_t i = 1; i < documents.size(); ++i) {
      if (!documents[i] || documents[i].IsNull()) continue;
      reader.fail(
          documents[i], "(document " + std::to_string(i + 1) + ")",
          "a scenario file holds one YAML document; remove this one or the '---' before it");
    }
    const YAML::Node root = documents.empty() ? YAML::Node() : documents[0];
    if (!root || root.IsNull()) {
      result.error = ScenarioError{file, 1, 1, "", "the file is empty"};
      return result;
    }
    result.scenario = read_scenario(reader, root, file, placement);
  } catch (const LoadFailure& f) {
    result.error = f.error;
  } catch (const YAML::Exception& e) {
    result.error = ScenarioError{file, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                                 e.mark.column >= 0 ? e.mark.column + 1 : 0, "(syntax)", e.msg};
  }
  return result;
}

}  // namespace

ScenarioLoad load_scenario_text(const std::string& text, const std::string& file) {
  return load_from(text, file);
}

ScenarioLoad load_scenario_file(const std::string& path, PlacementCheck placement) {
  ScenarioLoad result;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    result.error = ScenarioError{path, 0, 0, "", "cannot open the file"};
    return result;
  }
  // Read at most one byte past the limit, in pieces: /dev/zero or a pipe never ends.
  std::string text;
  char piece[65536];
  while (text.size() <= limits::kMaxFileBytes && in.read(piece, sizeof piece).gcount() > 0)
    text.append(piece, static_cast<size_t>(in.gcount()));
  if (in.bad()) {
    result.error = ScenarioError{path, 0, 0, "", "cannot read the file"};
    return result;
  }
  if (text.size() > limits::kMaxFileBytes) {
    result.error =
        ScenarioError{path, 0, 0, "",
                      "the file is larger than " + std::to_string(limits::kMaxFileBytes >> 20) +
                          " MiB, the most a scenario file may hold"};
    return result;
  }
  return load_from(text, path, placement);
}

bool apply_planner_preset(Scenario& scenario, const std::string& preset) {
  auto p = planner_preset(preset);
  if (!p) return false;
  scenario.planner = *p;
  return true;
}

std::optional<ScenarioError> apply_override(Scenario& scenario, const std::string& assignment) {
  const std::string file = "--set " + assignment;
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    return ScenarioError{file, 1, 1, assignment, "expected key=value, e.g. planner.eta=50"};
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  const int value_column = static_cast<int>(eq) + 2;
  const size_t dot = key.find('.');
  const std::string section = key.substr(0, dot);
  const std::string field = dot == std::string::npos ? "" : key.substr(dot + 1);
  Scenario updated = scenario;
  Reader r(file);
  try {
    YAML::Node node = YAML::Load(value);
    if (section == "name" && field.empty()) {
      updated.name = r.string(node, "name");
    } else if (field.empty() || field.find('.') != std::string::npos ||
               (section != "planner" && section != "tracker" && section != "sim" &&
                section != "render" && section != "check")) {
      return ScenarioError{
          file, 1, 1, key,
          "unknown key (expected name or planner.KEY, tracker.KEY, sim.KEY, render.KEY, "
          "check.KEY)"};
    } else {
      YAML::Node map;
      map[field] = node;
      if (section == "planner") read_planner(r, map, "planner", updated.planner);
      if (section == "tracker") r.fields(map, "tracker", updated.tracker);
      if (section == "sim") r.fields(map, "sim", updated.sim);
      if (section == "render") r.fields(map, "render", updated.render);
      if (section == "check") r.fields(map, "check", updated.check);
    }
    if (auto issue = detail::check_settings(updated))
      return ScenarioError{file, 1, value_column, issue->key, issue->message};
    if (auto issue = detail::check_run_length(updated))
      return ScenarioError{file, 1, value_column, issue->key, issue->message};
  } catch (const LoadFailure& f) {
    ScenarioError e = f.error;
    e.line = 1;
    e.column = e.key == key ? value_column : 1;
    return e;
  } catch (const YAML::Exception& e) {
    return ScenarioError{file, 1, value_column, key, "cannot parse the value: " + e.msg};
  }
  scenario = std::move(updated);
  return std::nullopt;
}

std::optional<ScenarioError> validate_scenario(const Scenario& scenario, PlacementCheck placement) {
  auto issue = detail::check_settings(scenario);
  if (!issue) issue = detail::check_geometry(scenario, placement);
  if (!issue) issue = detail::check_run_length(scenario);
  if (!issue) return std::nullopt;
  return ScenarioError{scenario.source.empty() ? "<scenario>" : scenario.source, 0, 0, issue->key,
                       issue->message};
}

}  // namespace fleetbed
